# The Python package `dancecut` (docs/python.md): the compiled module dancecut._core (pybind11,
# Debian's pybind11-dev) and the pure-Python layer over it (python/dancecut/*.py), laid out in
# ${build}/python/dancecut so `PYTHONPATH=build/python python3 -c "import dancecut"` works from
# the build tree, and installed with `cmake --install build --component python [--prefix VENV]`.
#
# DANCECUT_BUILD_PYTHON: ON (fail when pybind11, the Python headers or numpy are missing), OFF, or
# AUTO (default: build it when all three are found).
set(DANCECUT_BUILD_PYTHON AUTO CACHE STRING "Build the Python package: ON, OFF or AUTO (when pybind11 and numpy are found)")
set_property(CACHE DANCECUT_BUILD_PYTHON PROPERTY STRINGS ON OFF AUTO)
set(DANCECUT_PYTHON_INSTALL_DIR "" CACHE PATH
    "Where `cmake --install --component python` puts the package (default: the site-packages of the prefix's Python)")

if(DANCECUT_BUILD_PYTHON STREQUAL "OFF")
  message(STATUS "DANCECUT_BUILD_PYTHON: OFF")
  return()
endif()
set(_dc_python_required "")
if(DANCECUT_BUILD_PYTHON STREQUAL "ON")
  set(_dc_python_required REQUIRED)
endif()

# The interpreter: the first of python3 on PATH and /usr/bin/python3 that imports numpy (a
# pyenv or conda python3 ahead of Debian's on PATH usually has no numpy; Debian's python3-numpy
# is for /usr/bin/python3). Python3_EXECUTABLE on the command line wins.
if(NOT Python3_EXECUTABLE)
  find_program(_dc_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate ${_dc_path_python3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE _dc_numpy_rc OUTPUT_QUIET ERROR_QUIET)
      if(_dc_numpy_rc EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python the dancecut package is built for")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy ${_dc_python_required})
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG ${_dc_python_required})
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "DANCECUT_BUILD_PYTHON: AUTO, not built (needs pybind11-dev, python3-dev and python3-numpy: scripts/setup.sh)")
  return()
endif()
message(STATUS "DANCECUT_BUILD_PYTHON: ON (Python ${Python3_VERSION} at ${Python3_EXECUTABLE}, pybind11 ${pybind11_VERSION})")

set(DANCECUT_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/dancecut)
# NO_EXTRAS: no link-time optimisation (the library is not built with it, and GCC 12 warns
# spuriously at the LTO link) and no strip (keep symbols for debugging).
pybind11_add_module(dancecut_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(dancecut_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${DANCECUT_PYTHON_PACKAGE_DIR})
target_link_libraries(dancecut_python PRIVATE dancecut::dancecut)
dancecut_set_warnings(dancecut_python)

# The pure-Python files, copied next to the module on every build (edits show up without a reconfigure).
set(_dc_python_files __init__.py _core.pyi py.typed library.py segmentation.py)
set(_dc_python_copies "")
foreach(f ${_dc_python_files})
  add_custom_command(OUTPUT ${DANCECUT_PYTHON_PACKAGE_DIR}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/dancecut/${f} ${DANCECUT_PYTHON_PACKAGE_DIR}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dancecut/${f} VERBATIM)
  list(APPEND _dc_python_copies ${DANCECUT_PYTHON_PACKAGE_DIR}/${f})
endforeach()
add_custom_target(dancecut_python_files ALL DEPENDS ${_dc_python_copies})
add_dependencies(dancecut_python dancecut_python_files)

# Install: into DANCECUT_PYTHON_INSTALL_DIR when set, else decided at install time from the prefix:
# a virtual environment's prefix (it has pyvenv.cfg) gets its own site-packages; the prefix of the
# Python it was built for (Debian: /usr/local -> /usr/local/lib/python3.11/dist-packages) gets that
# Python's; any other prefix gets PREFIX/lib/python3.X/site-packages (then add it to PYTHONPATH).
install(CODE "
  set(_dc_prefix \"\${CMAKE_INSTALL_PREFIX}\")
  set(_dc_dir \"${DANCECUT_PYTHON_INSTALL_DIR}\")
  if(_dc_dir STREQUAL \"\")
    set(_dc_python \"${Python3_EXECUTABLE}\")
    if(EXISTS \"\${_dc_prefix}/pyvenv.cfg\" AND EXISTS \"\${_dc_prefix}/bin/python3\")
      set(_dc_python \"\${_dc_prefix}/bin/python3\")
    endif()
    execute_process(COMMAND \"\${_dc_python}\" -c \"import sysconfig; print(sysconfig.get_path('platlib'))\"
                    OUTPUT_VARIABLE _dc_site OUTPUT_STRIP_TRAILING_WHITESPACE)
    string(FIND \"\${_dc_site}\" \"\${_dc_prefix}/\" _dc_at)
    if(_dc_at EQUAL 0)
      set(_dc_dir \"\${_dc_site}\")
    else()
      set(_dc_dir \"\${_dc_prefix}/lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages\")
      message(STATUS \"dancecut Python package: \${_dc_dir} is not on that Python's path: add it to PYTHONPATH\")
    endif()
  elseif(NOT IS_ABSOLUTE \"\${_dc_dir}\")
    set(_dc_dir \"\${_dc_prefix}/\${_dc_dir}\")
  endif()
  file(INSTALL \"$<TARGET_FILE:dancecut_python>\" DESTINATION \"\${_dc_dir}/dancecut\")
  foreach(f ${_dc_python_files})
    file(INSTALL \"${CMAKE_CURRENT_SOURCE_DIR}/dancecut/\${f}\" DESTINATION \"\${_dc_dir}/dancecut\")
  endforeach()
" COMPONENT python)

if(DANCECUT_BUILD_TESTS)
  # The documented install into a fresh virtual environment, and the package used from there.
  add_test(NAME python.venv_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/venv_install_test.sh ${PROJECT_BINARY_DIR} ${Python3_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.venv_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _dc_pytest_rc OUTPUT_QUIET ERROR_QUIET)
  if(_dc_pytest_rc EQUAL 0)
    # The pytest suite (python/tests) on the build tree's package; the CLI is handed over so the
    # tests compare the package with `dancecut segment --format json` and `dancecut index`.
    set(_dc_cli "")
    if(TARGET dancecut_cli)
      set(_dc_cli "DANCECUT_CLI=$<TARGET_FILE:dancecut_cli>")
    endif()
    add_test(NAME python.pytest
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.pytest PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DANCECUT_SOURCE_DIR=${PROJECT_SOURCE_DIR};${_dc_cli}"
      TIMEOUT 120)
  else()
    message(STATUS "python.pytest: not added (no pytest for ${Python3_EXECUTABLE}; Debian: python3-pytest)")
  endif()
endif()

# One GoogleTest executable per module folder under tests/unit/ (tests/unit/<module>/*_test.cpp),
# each test case registered with ctest. Tests that need ../shared/data skip with a message when it
# is absent (see tests/unit/test_support.h).
include(GoogleTest)

set(DANCECUT_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder of the shared dance data (tests that need it skip when it is absent)")
get_filename_component(DANCECUT_SHARED_DATA_DIR "${DANCECUT_SHARED_DATA_DIR}" ABSOLUTE)

# Environment of every test: under DANCECUT_SANITIZE, LeakSanitizer's suppressions.
set(DANCECUT_TEST_ENV "")
if(DANCECUT_SANITIZE)
  list(APPEND DANCECUT_TEST_ENV "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/cmake/sanitizer/lsan.supp:print_suppressions=0")
endif()

file(GLOB DANCECUT_TEST_MODULES LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(module_dir ${DANCECUT_TEST_MODULES})
  if(NOT IS_DIRECTORY ${module_dir})
    continue()
  endif()
  get_filename_component(module ${module_dir} NAME)
  file(GLOB module_tests CONFIGURE_DEPENDS ${module_dir}/*_test.cpp)
  if(NOT module_tests)
    continue()
  endif()
  set(target dancecut_${module}_tests)
  add_executable(${target} ${module_tests})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE dancecut::dancecut GTest::gtest GTest::gmock GTest::gtest_main
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(${target} PRIVATE
    DANCECUT_SHARED_DATA_DIR="${DANCECUT_SHARED_DATA_DIR}"
    DANCECUT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/unit/data"
    DANCECUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DANCECUT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  dancecut_set_warnings(${target})
  # A module may add to its test target (${target}) in tests/unit/<module>/module.cmake.
  include(${module_dir}/module.cmake OPTIONAL)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "${DANCECUT_TEST_ENV}")
endforeach()

# CLI tests: scripts under tests/cli/*.sh, each run with the built binary as $1.
if(DANCECUT_BUILD_CLI)
  file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.sh)
  foreach(script ${cli_tests})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:dancecut_cli>)
    set_tests_properties(cli.${name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "DANCECUT_SHARED_DATA_DIR=${DANCECUT_SHARED_DATA_DIR};DANCECUT_SOURCE_DIR=${PROJECT_SOURCE_DIR};DANCECUT_BINARY_DIR=${PROJECT_BINARY_DIR};${DANCECUT_TEST_ENV}"
      SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The analysis fuzz harness without libFuzzer: replays every input kept in tests/fuzz/regressions/
# (inputs that once found a crash, a hang or a huge allocation) and a few hundred random ones, each
# run under a time and memory limit (tests/fuzz/replay_test.sh).
add_executable(dancecut_analysis_fuzz_replay fuzz/analysis_fuzz.cpp fuzz/replay_main.cpp)
target_link_libraries(dancecut_analysis_fuzz_replay PRIVATE dancecut::dancecut)
dancecut_set_warnings(dancecut_analysis_fuzz_replay)
add_test(NAME fuzz.analysis_replay
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_test.sh $<TARGET_FILE:dancecut_analysis_fuzz_replay>
          ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions)
set_tests_properties(fuzz.analysis_replay PROPERTIES TIMEOUT 300 ENVIRONMENT "${DANCECUT_TEST_ENV}")

# Every public header compiles on its own (one generated translation unit per header, after ACL's
# tests/validate_includes): built with the tests, so a header missing an include breaks the build.
file(GLOB_RECURSE public_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/dancecut/*.h)
set(include_tus "")
foreach(header ${public_headers})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/include ${header})
  string(MAKE_C_IDENTIFIER ${rel} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/validate_includes/${id}.cpp)
  set(content "#include \"${rel}\"\n#include \"${rel}\"  // twice: include guards hold\n")
  if(EXISTS ${tu})
    file(READ ${tu} old)
  else()
    set(old "")
  endif()
  if(NOT old STREQUAL content)
    file(WRITE ${tu} "${content}")
  endif()
  list(APPEND include_tus ${tu})
endforeach()
add_library(dancecut_validate_includes OBJECT ${include_tus})
target_link_libraries(dancecut_validate_includes PRIVATE dancecut::dancecut)
dancecut_set_warnings(dancecut_validate_includes)

# An installed dancecut works from another project: install into a scratch prefix, then configure,
# build and run tests/install/ against it with find_package(dancecut).
add_test(NAME install.find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install-check -DCONFIG=$<CONFIG>
    -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/data/cmu_05_02.bvh
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_check.cmake)
set_tests_properties(install.find_package PROPERTIES TIMEOUT 300)

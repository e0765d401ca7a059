cmake_minimum_required(VERSION 3.20)
project(dancecut VERSION 0.1.0 DESCRIPTION "Cut dance motion capture into choreography units" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DANCECUT_BUILD_CLI "Build the dancecut command-line tool" ON)
option(DANCECUT_BUILD_TESTS "Build the unit and CLI tests" ON)
option(DANCECUT_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" OFF)
option(DANCECUT_BUILD_FUZZ "Build the libFuzzer harnesses (needs clang)" OFF)
option(DANCECUT_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(DANCECUT_WERROR "Treat compiler warnings as errors" ON)
foreach(opt DANCECUT_BUILD_CLI DANCECUT_BUILD_TESTS DANCECUT_BUILD_BENCHMARKS DANCECUT_BUILD_FUZZ
            DANCECUT_SANITIZE DANCECUT_WERROR)
  message(STATUS "${opt}: ${${opt}}")
endforeach()

include(cmake/warnings.cmake)
include(cmake/sanitizers.cmake)
include(cmake/dependencies.cmake)
include(cmake/viewer.cmake OPTIONAL)   # the browser viewer's bundled page (viewer/)

# ---- the library ------------------------------------------------------------
file(GLOB_RECURSE DANCECUT_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(dancecut ${DANCECUT_SOURCES})
add_library(dancecut::dancecut ALIAS dancecut)
# Position-independent, so the static library links into shared objects too (the Python module,
# python/). -fno-semantic-interposition keeps GCC inlining and calling the library's own functions
# directly, as in the position-independent executables Debian's GCC builds by default (clang does
# so already): -fPIC alone would let every exported function be interposed at load time.
set_target_properties(dancecut PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(dancecut PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
# The batch sine-cosine of forward kinematics is written to be vectorised; GCC's -O2 uses the
# "very cheap" vectoriser cost model, which gives up on its aliasing check (docs/performance.md).
set_source_files_properties(src/core/trig.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-ftree-vectorize;-fvect-cost-model=dynamic>")
target_include_directories(dancecut
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(dancecut PUBLIC cxx_std_20)
target_compile_definitions(dancecut PRIVATE DANCECUT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(dancecut
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads PkgConfig::sndfile PkgConfig::kissfft
          PkgConfig::cairo PkgConfig::sqlite3 PkgConfig::xxhash assimp::assimp)
dancecut_set_warnings(dancecut)

if(DANCECUT_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(DANCECUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DANCECUT_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DANCECUT_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(python)   # the Python package (DANCECUT_BUILD_PYTHON: ON, OFF or AUTO)

# ---- install and export -----------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/dancecut DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS dancecut EXPORT dancecutTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT dancecutTargets NAMESPACE dancecut:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dancecut)
configure_package_config_file(cmake/dancecutConfig.cmake.in ${PROJECT_BINARY_DIR}/dancecutConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dancecut)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dancecutConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dancecutConfig.cmake ${PROJECT_BINARY_DIR}/dancecutConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dancecut)

# libFuzzer harnesses (DANCECUT_BUILD_FUZZ=ON, clang only). tests/fuzz/run_fuzz.sh configures and
# builds this in its own build folder and runs it on a corpus seeded from real files.
#
# The harness compiles the reader's own sources (BVH reader and writer, skeleton, core) with
# coverage instrumentation rather than linking the whole library: the fuzz build stays small and
# quick, and the instrumentation covers exactly the code under test. Add DANCECUT_SANITIZE=ON for
# ASan + UBSan (run_fuzz.sh does).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DANCECUT_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "-DCMAKE_C_COMPILER=clang, or use tests/fuzz/run_fuzz.sh")
endif()
# Every core source: the reader reports through core's formatter, input-file and atomic-writer
# helpers, and a list of single files went stale when core grew (the CI link failure of 2026-12-15).
file(GLOB fuzz_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.cpp)
add_executable(bvh_reader_fuzz
  bvh_reader_fuzz.cpp
  ${PROJECT_SOURCE_DIR}/src/bvh/reader.cpp
  ${PROJECT_SOURCE_DIR}/src/bvh/writer.cpp
  ${PROJECT_SOURCE_DIR}/src/skeleton/skeleton.cpp
  ${fuzz_core_sources})
target_include_directories(bvh_reader_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bvh_reader_fuzz PRIVATE Threads::Threads PkgConfig::xxhash)  # core's content hash
target_compile_features(bvh_reader_fuzz PRIVATE cxx_std_20)
target_compile_options(bvh_reader_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(bvh_reader_fuzz PRIVATE -fsanitize=fuzzer)
dancecut_set_warnings(bvh_reader_fuzz)
set_target_properties(bvh_reader_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The whole analysis on small generated takes (analysis_fuzz.cpp). It links the library, which is
# instrumented for coverage here too so that libFuzzer sees which branches an input reaches.
target_compile_options(dancecut PRIVATE -fsanitize=fuzzer-no-link)
add_executable(analysis_fuzz analysis_fuzz.cpp)
target_link_libraries(analysis_fuzz PRIVATE dancecut::dancecut)
target_compile_options(analysis_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(analysis_fuzz PRIVATE -fsanitize=fuzzer)
dancecut_set_warnings(analysis_fuzz)
set_target_properties(analysis_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

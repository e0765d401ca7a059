# Benchmarks (DANCECUT_BUILD_BENCHMARKS=ON; Google Benchmark from Debian's libbenchmark-dev).
# Each bench/<area>/ with a CMakeLists.txt is added; its scripts (bench/<area>/run.sh) build what
# they need and print their tables. Timing goals live here, never in the tests.
file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

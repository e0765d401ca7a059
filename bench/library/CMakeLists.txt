# search_bench: dancecut search over N synthetic units in memory (default 1,000,000): the time of
# one query once the index is loaded, and the memory per unit. bench/library/run.sh runs it with
# the index benchmarks (throughput vs --jobs, overhead vs segment, database size per hour).
add_executable(search_bench search_bench.cpp)
target_link_libraries(search_bench PRIVATE dancecut::dancecut)
dancecut_set_warnings(search_bench)
set_target_properties(search_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

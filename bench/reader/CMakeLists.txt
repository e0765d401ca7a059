# reader_bench: Google Benchmark of BVH parsing in memory (1 and 2 threads) and of forward
# kinematics over every frame of a file. bench/reader/run.sh runs it next to the peer readers.
add_executable(reader_bench reader_bench.cpp)
target_link_libraries(reader_bench PRIVATE dancecut::dancecut benchmark::benchmark)
dancecut_set_warnings(reader_bench)
set_target_properties(reader_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

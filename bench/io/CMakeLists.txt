# format_read_bench: reading one take as BVH and as FBX, glTF 2.0 binary and Collada (written from
# the BVH by our assimp exporter), through read_motion. bench/io/run.sh runs it.
add_executable(format_read_bench format_read_bench.cpp)
target_link_libraries(format_read_bench PRIVATE dancecut::dancecut benchmark::benchmark)
dancecut_set_warnings(format_read_bench)
set_target_properties(format_read_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

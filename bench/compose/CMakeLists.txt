# compose_bench: the composer's quality against the naive baseline on a synthetic library and
# songs, and its speed against the library's size (bench/compose/run.sh, docs/compose.md).
add_executable(compose_bench compose_bench.cpp)
target_link_libraries(compose_bench PRIVATE dancecut::dancecut)
target_include_directories(compose_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
dancecut_set_warnings(compose_bench)
set_target_properties(compose_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

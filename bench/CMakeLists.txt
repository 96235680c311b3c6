# Framework benchmarks. Plugin benchmarks live in their plugin folders
# (bench_<name> targets); scripts/bench.sh runs them all.
# The framework tests' trivial nodes, under ids of their own.
pel_add_plugin(bench_nodes SOURCES ${PROJECT_SOURCE_DIR}/tests/framework/plugins/test_nodes.cpp
               OUTPUT_DIR ${CMAKE_BINARY_DIR}/bench-plugins)
target_compile_definitions(pelorus_bench_nodes PRIVATE PEL_TEST_ID_PREFIX="org.pelorus.bench.")
add_executable(bench_framework framework_bench.cpp)
target_link_libraries(bench_framework PRIVATE pelorus_host benchmark::benchmark)
target_compile_definitions(bench_framework PRIVATE BENCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}/bench-plugins")
add_dependencies(bench_framework pelorus_bench_nodes)

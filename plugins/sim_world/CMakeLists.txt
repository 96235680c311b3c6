# plugins/sim_world: the simulated world (own ship + other vessels) as a
# simulator node. The World class is a framework-independent static library so
# tests and tools can drive it without a host.
pel_add_library(pelorus_sim_world_core SOURCES src/world.cpp src/perturb.cpp INCLUDE src
  PUBLIC pelorus::scenario pelorus::marine nlohmann_json::nlohmann_json)

pel_add_plugin(sim_world
  SOURCES src/plugin.cpp
  LIBS pelorus_sim_world_core)

if(PELORUS_BUILD_TESTS)
  pel_add_gtest(sim_world_tests
    SOURCES test/world_test.cpp test/node_test.cpp
    LIBS pelorus_sim_world_core pelorus::sdk)
endif()

add_executable(sim_world_run tools/sim_world_run.cpp)
target_link_libraries(sim_world_run PRIVATE pelorus_sim_world_core)
target_compile_options(sim_world_run PRIVATE ${PELORUS_WARNINGS})

if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_sim_world bench/bench_sim_world.cpp)
  target_link_libraries(bench_sim_world PRIVATE pelorus_sim_world_core benchmark::benchmark)
  target_compile_options(bench_sim_world PRIVATE ${PELORUS_WARNINGS})
  target_compile_definitions(bench_sim_world PRIVATE PELORUS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

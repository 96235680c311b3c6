# SB-MPC collision avoidance (paper Section III): framework-independent core + plugin.
add_library(pelorus_sbmpc_core STATIC src/colregs.cpp src/cost.cpp src/sbmpc.cpp
                                      src/cost_kernel.cpp src/cost_kernel_avx2.cpp)
target_include_directories(pelorus_sbmpc_core PUBLIC include)
target_link_libraries(pelorus_sbmpc_core PUBLIC pelorus::marine Threads::Threads)
target_compile_options(pelorus_sbmpc_core PRIVATE ${PELORUS_WARNINGS})
# The cost-kernel variants are bit-identical to the scalar loop only without contracted
# multiply-adds (a build with FMA enabled would otherwise contract them differently).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(pelorus_sbmpc_core PRIVATE -ffp-contract=off)
endif()

pel_add_plugin(sbmpc
  SOURCES src/plugin.cpp
  MANIFEST sbmpc.plugin.yaml
  LIBS pelorus_sbmpc_core pelorus::scenario)

pel_add_gtest(sbmpc_test
  SOURCES test/cost_test.cpp test/colregs_test.cpp test/decision_test.cpp test/rules_test.cpp
          test/prediction_speed_test.cpp test/kernel_test.cpp
  LIBS pelorus_sbmpc_core)

# Obstacle manager core -> SB-MPC core (both in this project's plugins/ folders).
pel_add_gtest(sbmpc_chain_test
  SOURCES test/chain_test.cpp
  LIBS pelorus_sbmpc_core pelorus_obstacle_manager_core)

# The plugin library through the C ABI with the SDK FakeHost (fallback behaviour).
pel_add_gtest(sbmpc_plugin_test
  SOURCES test/plugin_test.cpp
  LIBS pelorus::sdk ${CMAKE_DL_LIBS})
if(TARGET sbmpc_plugin_test)
  add_dependencies(sbmpc_plugin_test pelorus_sbmpc)
endif()

if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_sbmpc bench/bench_sbmpc.cpp)
  target_link_libraries(bench_sbmpc PRIVATE pelorus_sbmpc_core benchmark::benchmark)
  target_compile_options(bench_sbmpc PRIVATE ${PELORUS_WARNINGS})
endif()

# The Imazu table of README.md: `build/plugins/sbmpc/sbmpc_imazu`.
add_executable(sbmpc_imazu bench/imazu.cpp)
target_link_libraries(sbmpc_imazu PRIVATE pelorus_sbmpc_core)
target_compile_options(sbmpc_imazu PRIVATE ${PELORUS_WARNINGS})

# plugins/ipda: IPDA multi-target tracker (paper Sec. II), its evaluation
# library (GOSPA & co.), the Autoferry dataset replay and the track-eval command.

# --- framework-independent core -------------------------------------------------
add_library(pelorus_ipda_core STATIC
  src/core/params.cpp
  src/core/clutter_map.cpp
  src/core/tracker.cpp)
target_include_directories(pelorus_ipda_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pelorus_ipda_core PUBLIC pelorus::tracking Eigen3::Eigen)
target_compile_options(pelorus_ipda_core PRIVATE ${PELORUS_WARNINGS})

# --- evaluation: GOSPA, pairing metrics, JSON, Autoferry loader, config --------
add_library(pelorus_ipda_eval STATIC
  src/eval/json.cpp
  src/eval/evaluation.cpp
  src/eval/autoferry.cpp
  src/eval/eval_config.cpp
  src/eval/cross_validation.cpp)
target_include_directories(pelorus_ipda_eval PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pelorus_ipda_eval PUBLIC pelorus_ipda_core nlohmann_json::nlohmann_json PRIVATE yaml-cpp)
target_compile_options(pelorus_ipda_eval PRIVATE ${PELORUS_WARNINGS})

add_executable(ipda_replay tools/ipda_replay.cpp)
target_link_libraries(ipda_replay PRIVATE pelorus_ipda_eval
  $<TARGET_NAME_IF_EXISTS:pelorus_jipda_core>)
target_compile_definitions(ipda_replay PRIVATE
  $<$<TARGET_EXISTS:pelorus_jipda_core>:PELORUS_HAVE_JIPDA=1>)
target_include_directories(ipda_replay PRIVATE
  $<$<TARGET_EXISTS:pelorus_jipda_core>:${CMAKE_CURRENT_SOURCE_DIR}/../jipda/include>)
target_compile_options(ipda_replay PRIVATE ${PELORUS_WARNINGS})

# IMO MSC.192(79) accuracy sweep (tool, not a test): IPDA core + plot-level 4G model.
add_executable(ipda_imo_accuracy tools/ipda_imo_accuracy.cpp)
target_include_directories(ipda_imo_accuracy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
target_link_libraries(ipda_imo_accuracy PRIVATE pelorus_ipda_eval pelorus::radar_sim)
target_compile_options(ipda_imo_accuracy PRIVATE ${PELORUS_WARNINGS})
target_compile_definitions(ipda_imo_accuracy PRIVATE
  IPDA_SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../configs/tracking/simrad4g-sim.yaml")

# --- plugin library (tracker, autoferry source, track scorer, track-eval) ------
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/plugin/plugin.cpp" AND COMMAND pel_add_plugin)
  pel_add_plugin(ipda
    SOURCES src/plugin/plugin.cpp
    MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/ipda.plugin.yaml
    LIBS pelorus_ipda_eval yaml-cpp $<TARGET_NAME_IF_EXISTS:pelorus_jipda_core>)
  # track-eval --cv also runs the JIPDA core (plugins/jipda, defined later in the glob order)
  # when that plugin is part of the build.
  target_compile_definitions(pelorus_ipda PRIVATE
    PELORUS_IPDA_DEFAULT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../configs/tracking/autoferry.yaml"
    $<$<TARGET_EXISTS:pelorus_jipda_core>:PELORUS_HAVE_JIPDA=1>)
  target_include_directories(pelorus_ipda PRIVATE
    $<$<TARGET_EXISTS:pelorus_jipda_core>:${CMAKE_CURRENT_SOURCE_DIR}/../jipda/include>)
endif()

# --- tests ----------------------------------------------------------------------
if(PELORUS_BUILD_TESTS)
  pel_add_gtest(ipda_core_test
    SOURCES test/models_test.cpp test/tracker_test.cpp test/evaluation_test.cpp test/imm_test.cpp
            test/online_test.cpp
    LIBS pelorus_ipda_eval)
  pel_add_gtest(ipda_realdata_test
    SOURCES test/realdata_test.cpp
    LIBS pelorus_ipda_eval)
  if(TARGET pelorus_ipda)
    pel_add_gtest(ipda_plugin_test SOURCES test/plugin_test.cpp LIBS pelorus_ipda_eval)
    target_compile_definitions(ipda_plugin_test PRIVATE
      IPDA_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../configs/tracking/autoferry.yaml")
  endif()
  # The simulated 4G radar is libs/radar_simrad's plot-level model.
  pel_add_gtest(ipda_sim_test SOURCES test/sim_test.cpp LIBS pelorus_ipda_eval pelorus::radar_sim)
  target_compile_definitions(ipda_sim_test PRIVATE
    IPDA_SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../configs/tracking/simrad4g-sim.yaml")
  target_compile_definitions(ipda_realdata_test PRIVATE
    IPDA_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    IPDA_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../configs/tracking/autoferry.yaml")
endif()

# --- benchmark ------------------------------------------------------------------
if(PELORUS_BUILD_BENCHMARKS)
  add_executable(bench_ipda bench/bench_ipda.cpp bench/bench_capacity.cpp)
  target_include_directories(bench_ipda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/test)
  target_link_libraries(bench_ipda PRIVATE pelorus_ipda_eval pelorus::radar_sim benchmark::benchmark
                                           $<TARGET_NAME_IF_EXISTS:pelorus_jipda_core>)
  target_compile_definitions(bench_ipda PRIVATE $<$<TARGET_EXISTS:pelorus_jipda_core>:PELORUS_HAVE_JIPDA=1>)
  target_include_directories(bench_ipda PRIVATE
    $<$<TARGET_EXISTS:pelorus_jipda_core>:${CMAKE_CURRENT_SOURCE_DIR}/../jipda/include>)
  target_compile_definitions(bench_ipda PRIVATE
    IPDA_SIM_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../../configs/tracking/simrad4g-sim.yaml")
  target_compile_options(bench_ipda PRIVATE ${PELORUS_WARNINGS})
endif()

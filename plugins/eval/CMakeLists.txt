# plugins/eval: scenario-suite evaluation (`pelorus eval`), HTML report and
# closed-loop replay (`pelorus replay`). The metrics, the recording conversion and
# the report writer live in a static library so that tests use them without
# the host.
add_library(pelorus_eval_core STATIC
  src/campaign.cpp
  src/json.cpp
  src/metrics.cpp
  src/process.cpp
  src/recording.cpp
  src/png.cpp
  src/report.cpp
  src/robustness.cpp
  src/slurm.cpp
  src/suite.cpp)
target_include_directories(pelorus_eval_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pelorus_eval_core PUBLIC pelorus::scenario pelorus::recording Threads::Threads
                                        PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(pelorus_eval_core PRIVATE ${PELORUS_WARNINGS})

# PNG copies of the plots: librsvg + cairo (Debian librsvg2-dev libcairo2-dev), optional.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PELORUS_RSVG QUIET IMPORTED_TARGET librsvg-2.0>=2.52 cairo)
endif()
if(PELORUS_RSVG_FOUND)
  message(STATUS "eval: PNG export with librsvg ${PELORUS_RSVG_librsvg-2.0_VERSION}")
  target_link_libraries(pelorus_eval_core PUBLIC PkgConfig::PELORUS_RSVG)
  target_compile_definitions(pelorus_eval_core PUBLIC PELORUS_EVAL_HAVE_PNG)
else()
  message(STATUS "eval: librsvg-2.0/cairo not found: plots are SVG only (no PNG export)")
endif()

pel_add_plugin(eval
  SOURCES src/plugin.cpp
  MANIFEST ${CMAKE_CURRENT_SOURCE_DIR}/eval.plugin.yaml
  LIBS pelorus_eval_core)

if(PELORUS_BUILD_TESTS)
  pel_add_gtest(eval_metrics_test
    SOURCES test/metrics_test.cpp test/json_test.cpp test/recording_test.cpp
            test/robustness_test.cpp test/campaign_test.cpp
    LIBS pelorus_eval_core)
  # Needs the host and the simulation plugins (the pel_add_gtest dependencies).
  pel_add_gtest(eval_e2e_test SOURCES test/e2e_test.cpp LIBS pelorus_eval_core)
  add_dependencies(eval_e2e_test pelorus_eval)
  # --shard, merge and (as root, with slurm-wlm + munge) a single-node Slurm cluster.
  pel_add_gtest(eval_shard_test SOURCES test/shard_test.cpp LIBS pelorus_eval_core)
  add_dependencies(eval_shard_test pelorus_eval)
  # One Trondheimsfjord scenario (real coastline) through the host and configs/ground-truth.yaml.
  pel_add_gtest(eval_trondheim_e2e_test SOURCES test/trondheim_e2e_test.cpp LIBS pelorus_eval_core)
  add_dependencies(eval_trondheim_e2e_test pelorus_eval)
  # The stubborn node is a test plugin of tests/framework, which a partial build
  # (PELORUS_COMPONENTS) leaves out.
  if(NOT PELORUS_COMPONENTS)
    pel_add_gtest(eval_faults_test SOURCES test/faults_test.cpp LIBS pelorus_eval_core)
    add_dependencies(eval_faults_test pelorus_eval pelorus_test_nodes)
    target_compile_definitions(eval_faults_test PRIVATE
      EVAL_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
  endif()
  pel_add_gtest(eval_report_browser_test SOURCES test/browser_test.cpp LIBS pelorus_eval_core)
endif()

# plugins/radar_simrad: the plugin module (driver, replay, simulator, extractor and plot-level
# radar nodes + the `radar-info` command). The codec, capture reader, plot extraction and
# simulator it runs are host-independent libraries in libs/radar_simrad.
set(_rs ${CMAKE_CURRENT_SOURCE_DIR})

pel_add_gtest(radar_halo_e2e_test SOURCES test/halo_e2e_test.cpp)

# ---- the plugin module ------------------------------------------------------------------
pel_add_plugin(radar_simrad
  SOURCES src/plugin/plugin.cpp src/plugin/common.cpp src/plugin/driver_node.cpp
          src/plugin/replay_node.cpp src/plugin/simulator_node.cpp src/plugin/extractor_node.cpp
          src/plugin/plot_sim_node.cpp
  MANIFEST radar_simrad.plugin.yaml
  LIBS pelorus_radar_sim pelorus_navico_capture yaml-cpp)
if(TARGET pelorus_scenario)
  target_link_libraries(pelorus_radar_simrad PRIVATE pelorus_scenario)
  target_compile_definitions(pelorus_radar_simrad PRIVATE PELORUS_RADAR_HAVE_SCENARIO)
endif()

pel_add_gtest(radar_plugin_test SOURCES test/plugin_test.cpp LIBS pelorus_navico pelorus::abi ${CMAKE_DL_LIBS})
if(TARGET radar_plugin_test)
  target_compile_definitions(radar_plugin_test PRIVATE RADAR_SIMRAD_DIR="${_rs}")
endif()

# radar_simrad: Navico (Simrad BR24/3G/4G) radar driver, pcap replay, spoke-level simulator,
# plot extraction and a fast plot-level radar model.
#
# Framework-independent static libraries first (usable and tested without the host):
#   pelorus_navico         protocol codec, no I/O
#   pelorus_navico_capture pcap/pcapng(.gz) reader, IPv4 reassembly, stream classification, radar-info
#   pelorus_radar_plots    plot extraction (CFAR, clustering, NED conversion)
#   pelorus_radar_sim      spoke-level simulator and plot-level radar model
set(_rs ${CMAKE_CURRENT_SOURCE_DIR})

add_library(pelorus_navico STATIC src/navico.cpp)
target_include_directories(pelorus_navico PUBLIC ${_rs}/include)
target_compile_options(pelorus_navico PRIVATE ${PELORUS_WARNINGS})

add_library(pelorus_navico_capture STATIC src/capture.cpp src/stream.cpp src/radar_info.cpp)
target_link_libraries(pelorus_navico_capture PUBLIC pelorus_navico ZLIB::ZLIB)
target_compile_options(pelorus_navico_capture PRIVATE ${PELORUS_WARNINGS})

if(EXISTS ${_rs}/src/plot_extractor.cpp)
  add_library(pelorus_radar_plots STATIC src/plot_extractor.cpp src/geometry.cpp)
  target_link_libraries(pelorus_radar_plots PUBLIC pelorus_navico)
  target_compile_options(pelorus_radar_plots PRIVATE ${PELORUS_WARNINGS})
endif()

add_executable(radar_info_tool tools/radar_info_main.cpp)
target_link_libraries(radar_info_tool PRIVATE pelorus_navico_capture)

add_library(pelorus_radar_sim STATIC src/radar_sim.cpp)
target_link_libraries(pelorus_radar_sim PUBLIC pelorus_radar_plots pelorus_navico)
target_compile_options(pelorus_radar_sim PRIVATE ${PELORUS_WARNINGS})

pel_add_gtest(radar_protocol_test SOURCES test/test_protocol.cpp LIBS pelorus_navico)
pel_add_gtest(radar_capture_test SOURCES test/test_capture.cpp LIBS pelorus_navico_capture)
pel_add_gtest(radar_golden_test SOURCES test/test_golden.cpp LIBS pelorus_navico_capture)
pel_add_gtest(radar_roundtrip_test SOURCES test/test_roundtrip.cpp LIBS pelorus_radar_sim pelorus_navico_capture)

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
pel_add_gtest(radar_plugin_test SOURCES test/test_plugin.cpp LIBS pelorus_navico pelorus::abi ${CMAKE_DL_LIBS})

# NMEA 0183 / AIS plugins: org.pelorus.nmea.input, org.pelorus.nmea.output,
# org.pelorus.nmea.ais_fusion, and the `pelorus nmea-decode` command.
# The protocol work lives in libs/nmea (pelorus_nmea); this folder is I/O,
# state in ABI units and the nodes.
set(_np ${CMAKE_CURRENT_SOURCE_DIR})

# Node-independent parts, linked by the plugin and by the tests.
add_library(pelorus_nmea_plugin_core STATIC
  src/state.cpp src/fusion.cpp src/sources.cpp src/pcap_udp.cpp)
target_include_directories(pelorus_nmea_plugin_core PUBLIC ${_np}/src)
target_link_libraries(pelorus_nmea_plugin_core PUBLIC pelorus_nmea0183 pelorus::abi pelorus::marine)
target_compile_options(pelorus_nmea_plugin_core PRIVATE ${PELORUS_WARNINGS})

pel_add_plugin(nmea
  SOURCES src/plugin.cpp src/input_node.cpp src/output_node.cpp src/fusion_node.cpp src/command.cpp
  MANIFEST ${_np}/nmea.plugin.yaml
  LIBS pelorus_nmea_plugin_core)

pel_add_gtest(nmea_plugin_test
  SOURCES test/nmea_plugin_test.cpp
  LIBS pelorus_nmea_plugin_core ${CMAKE_DL_LIBS})
if(TARGET nmea_plugin_test)
  target_compile_definitions(nmea_plugin_test PRIVATE NMEA_PLUGIN_SOURCE_DIR="${_np}")
endif()

pel_add_gtest(nmea_gpsd_test
  SOURCES test/nmea_gpsd_test.cpp
  LIBS pelorus_nmea_plugin_core ${CMAKE_DL_LIBS})

# Signal K plugins: org.pelorus.signalk.output (deltas to a server) and
# org.pelorus.signalk.input (own-ship navigation from a server). WebSocket client: Boost.Beast
# (header-only, Debian's libboost-dev); JSON: nlohmann-json; NED <-> WGS-84: libs/nmea.
set(_sk ${CMAKE_CURRENT_SOURCE_DIR})

# Node-independent parts (delta codec, WebSocket client), linked by the plugin and the tests.
add_library(pelorus_signalk_core STATIC src/delta.cpp src/stream_client.cpp)
target_include_directories(pelorus_signalk_core PUBLIC ${_sk}/src)
target_link_libraries(pelorus_signalk_core
  PUBLIC pelorus_nmea0183 pelorus::marine pelorus::abi nlohmann_json::nlohmann_json
  PRIVATE Boost::headers Threads::Threads)
target_compile_options(pelorus_signalk_core PRIVATE ${PELORUS_WARNINGS})

pel_add_plugin(signalk
  SOURCES src/plugin.cpp src/output_node.cpp src/input_node.cpp
  MANIFEST ${_sk}/signalk.plugin.yaml
  LIBS pelorus_signalk_core)

pel_add_gtest(signalk_delta_test
  SOURCES test/signalk_delta_test.cpp
  LIBS pelorus_signalk_core Boost::headers)

# End to end against a real signalk-server from npm (pinned in test/npm/package-lock.json,
# installed with `npm ci` into the build tree on first use; skipped without node/npm).
if(PELORUS_BUILD_TESTS)
  add_test(NAME signalk_e2e
    COMMAND ${CMAKE_COMMAND} -E env
      PELORUS_BIN=$<TARGET_FILE:pelorus>
      PELORUS_SOURCE_DIR=${CMAKE_SOURCE_DIR}
      SIGNALK_NPM_DIR=${CMAKE_BINARY_DIR}/npm-signalk
      bash ${_sk}/test/e2e.sh)
  set_tests_properties(signalk_e2e PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK signalk_npm)
endif()

pel_add_gtest(signalk_node_test
  SOURCES test/signalk_node_test.cpp
  LIBS pelorus_nmea0183 pelorus::sdk Boost::headers Threads::Threads ${CMAKE_DL_LIBS})

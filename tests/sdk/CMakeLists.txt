# The out-of-tree example builds against the *installed* SDK (find_package) and
# is run by the installed host: the acceptance test for third-party plugins.
add_test(NAME sdk_out_of_tree_example
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DWORK_DIR=${CMAKE_BINARY_DIR}/sdk-example-test -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree.cmake)
set_tests_properties(sdk_out_of_tree_example PROPERTIES TIMEOUT 300)

# examples/custom_message built against the installed SDK, run, recorded and exported.
pel_add_gtest(sdk_custom_message_test SOURCES custom_message_test.cpp
  LIBS nlohmann_json::nlohmann_json)

# Obstacle manager (paper Section III-E): framework-independent core + plugin.
pel_add_library(pelorus_obstacle_manager_core SOURCES src/obstacle_manager.cpp INCLUDE include
  PUBLIC Eigen3::Eigen)

pel_add_plugin(obstacle_manager
  SOURCES src/plugin.cpp
  LIBS pelorus_obstacle_manager_core pelorus::scenario)

pel_add_gtest(obstacle_manager_test
  SOURCES test/obstacle_manager_test.cpp
  LIBS pelorus_obstacle_manager_core pelorus::scenario)

# The plugin library through the C ABI with the SDK's FakeHost (pel_add_gtest makes every test
# wait for the plugin modules).
pel_add_gtest(obstacle_manager_plugin_test SOURCES test/plugin_test.cpp LIBS pelorus::sdk ${CMAKE_DL_LIBS})

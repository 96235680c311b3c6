# Obstacle manager (paper Section III-E): framework-independent core + plugin.
add_library(pelorus_obstacle_manager_core STATIC src/obstacle_manager.cpp)
target_include_directories(pelorus_obstacle_manager_core PUBLIC include)
target_link_libraries(pelorus_obstacle_manager_core PUBLIC Eigen3::Eigen)
target_compile_options(pelorus_obstacle_manager_core PRIVATE ${PELORUS_WARNINGS})

pel_add_plugin(obstacle_manager
  SOURCES src/plugin.cpp
  MANIFEST obstacle_manager.plugin.yaml
  LIBS pelorus_obstacle_manager_core pelorus::scenario)

pel_add_gtest(obstacle_manager_test
  SOURCES test/obstacle_manager_test.cpp
  LIBS pelorus_obstacle_manager_core pelorus::scenario)

# The plugin library through the C ABI with the SDK's FakeHost.
pel_add_gtest(obstacle_manager_plugin_test
  SOURCES test/plugin_test.cpp
  LIBS pelorus::sdk ${CMAKE_DL_LIBS})
if(TARGET obstacle_manager_plugin_test)
  add_dependencies(obstacle_manager_plugin_test pelorus_obstacle_manager)
endif()

# plugins/los_guidance: LOS waypoint guidance node on pelorus::marine's LOS law.
pel_add_plugin(los_guidance
  SOURCES src/plugin.cpp
  LIBS pelorus::marine pelorus::scenario yaml-cpp)

if(PELORUS_BUILD_TESTS)
  pel_add_gtest(los_guidance_tests
    SOURCES test/los_guidance_test.cpp
    LIBS pelorus::marine pelorus::scenario pelorus::sdk ${CMAKE_DL_LIBS})
  target_compile_definitions(los_guidance_tests PRIVATE
    LOS_GUIDANCE_PLUGIN="$<TARGET_FILE:pelorus_los_guidance>"
    SIM_WORLD_PLUGIN="$<TARGET_FILE:pelorus_sim_world>")
  add_dependencies(los_guidance_tests pelorus_los_guidance pelorus_sim_world)
endif()

# plugins/autopilot_pd: PD course / feedback-linearising speed autopilot node on
# pelorus::marine (the same law SB-MPC's own-ship prediction uses).
pel_add_library(pelorus_autopilot_pd_core SOURCES src/autopilot_pd_core.cpp INCLUDE src
  PUBLIC pelorus::marine pelorus::abi)

pel_add_plugin(autopilot_pd
  SOURCES src/plugin.cpp
  LIBS pelorus_autopilot_pd_core)

pel_add_gtest(autopilot_pd_tests
  SOURCES test/autopilot_pd_test.cpp
  LIBS pelorus_autopilot_pd_core pelorus::sdk ${CMAKE_DL_LIBS})
if(TARGET autopilot_pd_tests)
  target_compile_definitions(autopilot_pd_tests PRIVATE
    AUTOPILOT_PD_PLUGIN="$<TARGET_FILE:pelorus_autopilot_pd>")
  add_dependencies(autopilot_pd_tests pelorus_autopilot_pd)
endif()

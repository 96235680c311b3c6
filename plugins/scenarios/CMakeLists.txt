# plugins/scenarios: the `pelorus scenarios` command (encounter generator).
# No graph nodes. The generator itself is in libs/scenario (pelorus::scenario,
# generator.hpp) so that tests and other tools use it without the host; this
# folder is the command line and the check against the own ship's vessel model.
pel_add_library(pelorus_scenarios_core SOURCES src/command.cpp INCLUDE src
  PUBLIC pelorus::scenario pelorus::marine pelorus::sdk)

pel_add_plugin(scenarios
  SOURCES src/plugin.cpp
  LIBS pelorus_scenarios_core)

if(PELORUS_BUILD_TESTS)
  # Runs `pelorus scenarios generate` through the host and loads what it wrote.
  pel_add_gtest(scenarios_command_test SOURCES test/command_test.cpp
                LIBS pelorus_scenarios_core)
  add_dependencies(scenarios_command_test pelorus_scenarios)
endif()

// The scenarios plugin library: no nodes, one command (`pelorus scenarios`).
// The registration lives in the module's own object file, because objects taken
// from a static library would be dropped by the linker.
#include <pelorus/sdk/plugin.hpp>

#include "command.hpp"

namespace {

int cmd_scenarios(const pelorus::ToolHost&, const std::vector<std::string>& args) {
  return pelorus::scenarios::scenarios_main(args);
}

}  // namespace

PEL_REGISTER_COMMAND("scenarios",
                     "generate labelled COLREGs encounter suites (pelorus.scenario/1 files + "
                     "labels.json)",
                     cmd_scenarios);
PEL_PLUGIN_LIBRARY();

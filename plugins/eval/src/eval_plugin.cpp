// The eval plugin library: no nodes, two commands (`pelorus eval`, `pelorus replay`).
// Registrations live here, in the module's own object file, because objects
// taken from the static core library would be dropped by the linker.
#include <pelorus/sdk/plugin.hpp>

#include "pelorus/eval/suite.hpp"

namespace {

int cmd_eval(const pelorus::ToolHost& host, const std::vector<std::string>& args) {
  return pelorus::eval::eval_main(host.executable_path(), args);
}

int cmd_replay(const pelorus::ToolHost& host, const std::vector<std::string>& args) {
  return pelorus::eval::replay_main(host.executable_path(), args);
}

}  // namespace

PEL_REGISTER_COMMAND("eval",
                     "run scenario suites x seeds in parallel, score safety and COLREGs, "
                     "write summary.json and an HTML report",
                     cmd_eval);
PEL_REGISTER_COMMAND("replay",
                     "re-run an eval recording's run with overrides (e.g. SB-MPC params) and "
                     "compare the metrics",
                     cmd_replay);
PEL_PLUGIN_LIBRARY();

// The eval plugin library: no nodes, two commands (`pelorus eval`, `pelorus replay`).
// Registrations live here, in the module's own object file, because objects
// taken from the static core library would be dropped by the linker.
#include <unistd.h>

#include <cstdio>
#include <pelorus/sdk/plugin.hpp>

#include "pelorus/eval/png.hpp"
#include "pelorus/eval/suite.hpp"

namespace {

int cmd_eval(const pelorus::ToolHost& host, const std::vector<std::string>& args) {
  return pelorus::eval::eval_main(host.executable_path(), args);
}

int cmd_replay(const pelorus::ToolHost& host, const std::vector<std::string>& args) {
  return pelorus::eval::replay_main(host.executable_path(), args);
}

int cmd_eval_png(const pelorus::ToolHost&, const std::vector<std::string>& args) {
  const int rc = pelorus::eval::eval_png_main(args);
  // A short-lived helper: exit at once, without the process-lifetime caches of fontconfig and
  // pango being reported as leaks by LeakSanitizer at exit (the OS frees them either way).
  std::fflush(nullptr);
  _exit(rc);
}

}  // namespace

PEL_REGISTER_COMMAND("eval-png",
                     "render eval plot SVGs to PNG (SVG PNG pairs; used by `pelorus eval`)",
                     cmd_eval_png);
PEL_REGISTER_COMMAND("eval",
                     "run scenario suites x seeds in parallel, score safety and COLREGs, "
                     "write summary.json and an HTML report",
                     cmd_eval);
PEL_REGISTER_COMMAND("replay",
                     "re-run an eval recording's run with overrides (e.g. SB-MPC params) and "
                     "compare the metrics",
                     cmd_replay);
PEL_PLUGIN_LIBRARY();

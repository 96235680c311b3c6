// Child processes for the evaluation tool.
//
// Each run of a suite is a separate `pelorus run` process (a crash or a hang
// in one run must not take the suite down, and processes give parallelism
// without making the single-threaded scheduler thread-safe), and recordings
// are read back through `pelorus export`, the host's own decoder. posix_spawn
// is used rather than fork() because the suite starts processes from several
// threads at once.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace pelorus::eval {

/// SIGINT/SIGTERM to this process: stop starting children and pass SIGTERM
/// on to every running one (they flush their recordings and exit 130).
void install_stop_signals();
/// True once such a signal came.
bool stop_requested();

/// Runs argv[0] (a path) with stdout and stderr appended to `log_path`
/// (empty: inherited). Returns the exit code, 128 + signal if it was killed,
/// or throws std::runtime_error if it could not be started.
int run_process(const std::vector<std::string>& argv, const std::string& log_path);

/// Time limits of one child: after `timeout_s` of wall time (0: none) it gets
/// SIGTERM; `kill_after_s` after any SIGTERM (its limit's or a stop of the
/// suite) it gets SIGKILL.
struct Watchdog {
  double timeout_s = 0;
  double kill_after_s = 10;
};

/// run_process under a watchdog. `killed` (if given) is set to why the child
/// was ended by the watchdog (its time limit, or SIGKILL after the grace
/// period), empty if it exited by itself or on the suite's SIGTERM.
int run_process(const std::vector<std::string>& argv, const std::string& log_path,
                const Watchdog& watchdog, std::string* killed);

/// Runs argv[0] and calls on_line for every line of its stdout (without the
/// newline); stderr goes to `stderr_path` (empty: discarded). Returns the
/// exit code as run_process does.
int run_process_lines(const std::vector<std::string>& argv,
                      const std::function<void(const std::string&)>& on_line,
                      const std::string& stderr_path);

}  // namespace pelorus::eval

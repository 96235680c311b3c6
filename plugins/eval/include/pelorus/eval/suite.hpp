// `pelorus eval` and `pelorus replay`: running scenario suites and judging them.
//
// A suite is every scenario file found in the inputs times seeds 1..N. Each
// run is an independent `pelorus run` worker process writing an MCAP
// recording; after it ends, the recording is decoded with `pelorus export`,
// the metrics computed, and DIR/runs/<name>.json plus the plots written. The
// per-run JSON is the resume marker: a run whose JSON exists is not run again.
// Finally DIR/summary.json (a JSON array of the run objects), the stdout table
// and DIR/report.html are produced from all per-run JSON files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"
#include "pelorus/eval/recording.hpp"
#include "pelorus/eval/robustness.hpp"

namespace pelorus::eval {

struct EvalOptions {
  std::vector<std::string> inputs;  // scenario files or folders
  std::string graph = "configs/default.yaml";
  int seeds = 1;
  int jobs = 2;
  std::optional<double> duration_s;
  std::string out_dir;
  std::vector<std::string> sets;  // forwarded to every run as --set
  bool force = false;             // re-run even if the run's JSON exists
  bool report = true;
  bool png = true;                  // PNG copies of the plots (when built with librsvg)
  bool discard_recordings = false;  // delete each MCAP after a successful analysis
  bool reanalyse = false;           // re-analyse runs whose MCAP exists instead of running
  Topics topics;
  MetricParams params;
  RobustnessOptions robust;  // --track-loss, --false-plots, --radar-noise, --non-cooperating
};

/// Parses the command line of `pelorus eval`. Throws std::invalid_argument
/// with a message naming the bad option. Sets `help` instead for --help.
EvalOptions parse_eval_args(const std::vector<std::string>& args, bool& help);
extern const char* kEvalUsage;
extern const char* kReplayUsage;

/// Absolute paths of every *.yaml in the inputs (folders recursively), sorted
/// and de-duplicated. Throws std::runtime_error for a missing input or an
/// empty result.
std::vector<std::string> discover_scenarios(const std::vector<std::string>& inputs);

/// A unique file-name stem per scenario: the file stem, or parent_stem when
/// two scenarios share a stem. Characters outside [A-Za-z0-9._-] become '_'.
std::vector<std::string> scenario_names(const std::vector<std::string>& scenarios);

/// Leg directions of the own ship's mission (for time lost); empty if the
/// scenario cannot be read.
PathInfo path_of_scenario(const std::string& scenario);

/// Decodes a finished run's recording and writes its JSON and plots into
/// out_dir; returns the run JSON (with `error` set if the analysis failed). With `robustness`
/// (the knobs, robustness_json()), the JSON gets it as `robustness`, with the own ship's
/// behaviour in each track-loss window added.
Json analyse_run(const std::string& exe, const std::string& out_dir, const RunIdentity& id,
                 const Topics& topics, const MetricParams& params, const Json* robustness = nullptr,
                 bool png = true);

/// The stdout table of a summary (array of run objects).
std::string summary_table(const Json& summary);

int eval_main(const std::string& exe, const std::vector<std::string>& args);
int replay_main(const std::string& exe, const std::vector<std::string>& args);

}  // namespace pelorus::eval

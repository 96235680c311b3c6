// `pelorus eval` and `pelorus replay`: running scenario suites and judging them.
//
// A suite is every scenario file found in the inputs times seeds 1..N. Each
// run is an independent `pelorus run` worker process writing an MCAP
// recording; after it ends, the recording is decoded with `pelorus export`,
// the metrics computed, and DIR/runs/<name>.json plus the plots written. The
// per-run JSON is the resume marker: a run whose JSON exists is not run again.
// Finally DIR/summary.json (a JSON array of the run objects), the stdout table
// and DIR/report.html are produced from all per-run JSON files.
//
// A campaign too large for one machine is split with --shard K/N into N
// deterministic slices of the run list (the same slices on every machine), run
// anywhere (a Slurm job array: --slurm, GNU parallel, Kubernetes indexed jobs),
// and `pelorus eval merge` makes the suite-level outputs from the shards'
// per-run JSON with the same function the single-machine eval ends with.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"
#include "pelorus/eval/process.hpp"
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
  Watchdog watchdog;              // --run-timeout, --kill-after
  std::vector<std::string> sets;  // forwarded to every run as --set
  bool force = false;             // re-run even if the run's JSON exists
  bool report = true;
  bool png = true;                  // PNG copies of the plots (when built with librsvg)
  bool discard_recordings = false;  // delete each MCAP after a successful analysis
  bool reanalyse = false;           // re-analyse runs whose MCAP exists instead of running
  Topics topics;
  MetricParams params;
  RobustnessOptions robust;  // --track-loss, --false-plots, --radar-noise, --non-cooperating
  int shard_k = 0;           // --shard K/N: run only slice K (1..N) of N; 0 = every run
  int shard_n = 0;
  // --slurm: submit the campaign as a job array of `array_size` shards plus a merge job.
  bool slurm = false;
  std::string partition;   // --partition (empty: the cluster's default)
  int array_size = 0;      // --array-size (0: one shard per run, at most 100)
  std::string time_limit;  // --time per array task, Slurm syntax (empty: partition default)
  bool wait = false;       // --wait: follow the jobs until the merge has run
  bool resume = false;     // --resume: submit only the shards that did not complete
  // --world: the graph's vars.world (configs/default.yaml: radar error budget, clutter, model
  // mismatch and current in `realistic`; today's idealised world in `ideal`).
  std::string world = "realistic";
  // --perturb none: every seed sails the nominal scenario (sim node's perturb_seed = 0).
  bool perturb = true;
  std::string sim_node = "sim";  // --sim-node
};

/// The --set options that --world and --perturb stand for (before the robustness knobs and
/// the explicit --sets, which win).
std::vector<std::string> world_sets(const EvalOptions& o);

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
/// behaviour in each track-loss window added. The run's label is looked up in the
/// labels.json beside `scenario_source` (the input file, when the run used a
/// derived copy) or else beside the scenario: `situation_type`, `label`,
/// `wrong_side`, `stand_on_broken` and `stand_on_broken_at` (campaign.hpp).
Json analyse_run(const std::string& exe, const std::string& out_dir, const RunIdentity& id,
                 const Topics& topics, const MetricParams& params, const Json* robustness = nullptr,
                 bool png = true, const std::string& scenario_source = {});

/// The stdout table of a summary (array of run objects).
std::string summary_table(const Json& summary);

/// Indices into `names` (the run names of a suite) of shard k of n (1 <= k <= n).
/// The slices depend only on the names: they are ordered by a 64-bit FNV-1a hash
/// of the name (ties by name) and dealt round-robin, so shards differ in size by
/// at most one run and neighbouring scenarios (often similar in cost) are spread.
std::vector<size_t> shard_indices(const std::vector<std::string>& names, int k, int n);

/// Parses "K/N" (1 <= K <= N); throws std::invalid_argument naming --shard.
void parse_shard_option(const std::string& v, int& k, int& n);

/// Writes every suite-level output of a campaign from its per-run JSON objects
/// (`summary`, in plan order) into out_dir: summary.json and, with `report`,
/// report.html; with `print`, the table and the paths on stdout. Both the end of
/// `pelorus eval` and `pelorus eval merge` call this, so a merged campaign has
/// exactly the outputs of a single-machine one. Returns 0, or 4 if a file could
/// not be written (the message is on stderr).
int write_suite_outputs(const std::string& out_dir, const Json& summary, bool report,
                        bool print = true);

/// DIR/plan.json: every run of the campaign in summary order ({name, scenario,
/// graph, seed, recording} each), written by every eval and every shard.
Json plan_json(const std::vector<RunIdentity>& runs);

/// `pelorus eval merge DIR... --out DIR [--no-report]`.
int merge_main(const std::string& exe, const std::vector<std::string>& args);

/// `pelorus eval --slurm ...`: `args` is eval's command line (the Slurm options
/// are removed before it is forwarded to the array tasks), `run_names` the
/// suite's runs in plan order. Implemented in slurm.cpp.
int slurm_main(const std::string& exe, const EvalOptions& o, const std::vector<std::string>& args,
               const std::vector<std::string>& run_names);

Json read_json_file(const std::string& path);
/// Writes `j` to a unique temporary name beside `path` and renames it, so a
/// reader (or a resuming suite) never sees a half-written file.
void write_json_file(const std::string& path, const Json& j);

int eval_main(const std::string& exe, const std::vector<std::string>& args);
int replay_main(const std::string& exe, const std::vector<std::string>& args);

}  // namespace pelorus::eval

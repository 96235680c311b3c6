// Campaign statistics of an evaluation suite: rates with confidence intervals
// over all runs and per situation type.
//
// A suite of generated encounters (`pelorus scenarios generate`) is a sample of
// the situation space, so its figures are estimates: a count of 0 hull contacts
// in 300 runs bounds the contact rate by ~1.3 %, not by 0. This module turns the
// per-run JSON objects into DIR/campaign.json — counts, rates and 95 % Wilson
// score intervals for hull contact, grounding, passes below d_safe/2 and
// d_safe, wrong first side and a broken stand-on duty; percentiles of the
// minimum distance over d_safe and of the decision switches; the mean COLREGs
// score with a 95 % Student-t interval — over all runs and per situation type
// (the `type` of the run's scenario in the labels.json next to it, "unlabelled"
// without one). It also holds the two per-run judgements that need a label:
// wrong first side and stand-on broken (definitions in plugins/eval/README.md).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"

namespace pelorus::eval {

/// One entry of a generated suite's labels.json.
struct ScenarioLabel {
  std::string type;
  std::vector<std::string> roles;  // own ship's role per vessel: give_way | stand_on
  std::optional<std::string> expected_first_side;  // starboard | not-port | none given
};

/// Reads DIR/labels.json ({name: {"type", "roles", "expected_first_side", ...}}).
/// Throws std::runtime_error naming the file and the bad entry.
std::map<std::string, ScenarioLabel> load_labels(const std::string& path);

/// The label of a scenario file: the entry named by its file stem in the
/// labels.json of its folder; nullopt without one. A malformed labels.json
/// throws (a suite must not silently lose its labels).
std::optional<ScenarioLabel> label_for_scenario(const std::string& scenario_path);

/// Wrong first side: the expected side is "starboard" and the first manoeuvre
/// (first_manoeuvre_side) is a port turn or a speed change only, or the
/// expected side is "not-port" and it is a port turn. No manoeuvre is not a
/// wrong side. nullopt when nothing is expected.
std::optional<bool> wrong_first_side(const std::optional<std::string>& expected,
                                     const std::string& first_side);

struct StandOnResult {
  bool applicable = false;  // the own ship is stand-on to at least one vessel
  bool broken = false;
  std::optional<uint32_t> obstacle;  // the first vessel whose stand-on duty was broken
  double t_s = 0, range_m = 0;       // when, and the range to it then
};

/// The own ship's role towards one obstacle.
enum class Role { kNone, kGiveWay, kStandOn };

/// Roles towards m.obstacles: from the label (vessel id i has roles[i - 1]) or,
/// without one, from the metrics' situations (crossing stand-on and overtaken:
/// stand-on; head-on, crossing give-way, overtaking: give-way; none: none).
std::vector<Role> own_roles(const RunMetrics& m, const std::optional<ScenarioLabel>& label);

/// Stand-on broken: the own ship is the stand-on vessel towards obstacle k
/// (`roles[k]`, in the order of m.obstacles; from the label's roles, or the
/// metrics' situation crossing-stand-on / overtaken without a label), and a
/// ColavCommand that is a manoeuvre (the first-manoeuvre definition: |course
/// offset| >= 15 deg or speed factor < 1) is issued at a time t in [t_detect_k,
/// t_CPA_k] while the range to k exceeds r_stand_on (the Rule 17 point,
/// --r-stand-on, default 1100 m) and the own ship is not inside the give-way
/// encounter [t_detect_j, t_CPA_j] of another obstacle j (role give-way) (that manoeuvre is
/// required, as in the rule 17 score).
StandOnResult stand_on_broken(const std::vector<Trajectory>& vessels,
                              const std::vector<ColavSample>& cmds, const RunMetrics& m,
                              const std::vector<Role>& roles, const MetricParams& p);

// --- statistics ---------------------------------------------------------------

struct Interval {
  double lo = 0, hi = 0;
};

/// Wilson score interval of k successes in n trials (z = 1.96 for 95 %). n > 0.
Interval wilson_interval(int k, int n, double z = 1.959963984540054);

/// Percentile p in [0, 100] with linear interpolation between closest ranks
/// (Hyndman-Fan type 7, numpy's default). `v` non-empty; need not be sorted.
double percentile(std::vector<double> v, double p);

/// Two-sided 97.5 % quantile of Student's t with `dof` >= 1 degrees of freedom.
double student_t975(int dof);

/// Mean and its 95 % Student-t interval; the interval is [mean, mean] for one value.
struct MeanCi {
  double mean = 0;
  Interval ci95;
};
MeanCi mean_ci95(const std::vector<double>& v);

/// DIR/campaign.json from the summary (array of per-run JSON objects). Reads
/// per run: `error`, `collision`, `grounding` (optional), `min_distance_ratio`,
/// `decisions_switched`, `colregs_score`, `situation_type`, `wrong_side`,
/// `stand_on_broken`.
Json campaign_json(const Json& summary);

/// The campaign table printed after the per-run table.
std::string campaign_table(const Json& campaign);

/// The report section (an HTML fragment with its own heading).
std::string campaign_html(const Json& campaign);

}  // namespace pelorus::eval

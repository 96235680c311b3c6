// The paper's robustness experiments as `pelorus eval` options.
//
// Each knob maps to documented parameters of the radar simulator nodes of the graph
// (org.pelorus.radar_simrad.simulator / .plot_simulator, node names `radar_sim` and `plot_sim`
// unless --radar-node says otherwise), forwarded to every run as `--set`, so a single run can be
// reproduced with `pelorus run ... --set` alone:
//
//   --track-loss ID:START_S:DURATION_S   -> <node>.track_loss (repeatable, comma-joined)
//   --false-plots RATE[:SCANS[:MAX_RANGE_M]]
//                                       -> <node>.false_plots_per_scan / false_plot_scans /
//                                          false_plot_max_range_m
//   --radar-noise SCALE                  -> plot model: noise_scale = SCALE; spoke model:
//                                          range_jitter_m = 20 SCALE, bearing_jitter_deg =
//                                          2.3 SCALE (the paper's sigma_r, sigma_theta)
//   --non-cooperating                    -> a copy of the scenario in which every `colregs`
//                                          vessel is `non_cooperating` (never gives way)
//
// The knobs are recorded in each run's JSON (and so in summary.json) as `robustness`, together
// with what the own ship did during each track-loss window.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"

namespace pelorus::eval {

struct TrackLossWindow {
  uint32_t target = 0;  // GroundTruth vessel id, 0 = every obstacle
  double start_s = 0, duration_s = 0;
};

struct RobustnessOptions {
  std::vector<TrackLossWindow> track_loss;
  std::optional<double> false_plots_per_scan;
  int false_plot_scans = 1;
  double false_plot_max_range_m = 0;  // 0 = the radar's range
  std::optional<double> radar_noise_scale;
  bool non_cooperating = false;
  std::vector<std::string> radar_nodes = {"radar_sim", "plot_sim"};
  bool radar_nodes_given = false;

  bool any() const {
    return !track_loss.empty() || false_plots_per_scan || radar_noise_scale || non_cooperating;
  }
};

/// "ID:START_S:DURATION_S". Throws std::invalid_argument naming the option.
TrackLossWindow parse_track_loss_option(const std::string& v);
/// "RATE[:SCANS[:MAX_RANGE_M]]" into o. Throws std::invalid_argument.
void parse_false_plots_option(const std::string& v, RobustnessOptions& o);

/// The `--set` overrides the knobs stand for (empty when none is given).
std::vector<std::string> robustness_sets(const RobustnessOptions& o);

/// The `robustness` object of a run JSON (knobs only).
Json robustness_json(const RobustnessOptions& o);

/// Adds `track_loss_windows` to a robustness object: for each window, the own ship's largest
/// course change from the window start (deg), its largest yaw rate (deg/s, from heading), the
/// largest change of the commanded course offset from the one in effect at the window start
/// (deg), and the minimum distance to the lost target (or any obstacle for id 0) in the window.
Json track_loss_effects(const Json& robustness, const std::vector<Trajectory>& vessels,
                        const std::vector<ColavSample>& cmds);

/// For --non-cooperating: writes a Pelorus-format copy of `scenario` into `dir` in which every
/// `colregs` vessel is `non_cooperating` and not flagged cooperating; returns its path and the
/// number of vessels changed. Throws std::runtime_error if the scenario cannot be read.
std::string write_non_cooperating(const std::string& scenario, const std::string& dir,
                                  const std::string& name, int* changed = nullptr);

}  // namespace pelorus::eval

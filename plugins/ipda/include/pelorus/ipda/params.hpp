// Parameters of the IPDA tracker and their schema (name, default, range, unit).
//
// One table drives everything that needs to know the parameters: the plugin's
// parameter descriptors, `--set name=value` overrides of track-eval, the YAML
// config files in configs/tracking/ and the parameter table of the README.
// Keeping the table next to the struct means a new parameter cannot be added
// to the tracker without also getting a range and a description.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace pelorus::ipda {

// All tracker tunables. Angles are degrees here because this is the config
// edge; the tracker converts to radians once at construction.
struct TrackerParams {
  // Motion model (paper eq. (1), Table II).
  double process_noise = 0.0025;  // q = (0.05 m/s^2)^2; with the IMM: the steady mode's q
  // "ncv": one model. "imm": two NCV models (q = process_noise, imm_process_noise_high) with a
  // symmetric Markov switch, mixed every scan; a target that turns needs the high q only
  // while it turns, so the steady mode can keep a low q for GOSPA.
  std::string motion_model = "ncv";
  double imm_process_noise_high = 0.5;
  double imm_switch_probability = 0.05;  // per markov_interval_s
  // Measurement model (paper Sec. II-B: polar noise converted to NED).
  double sigma_range_m = 20.0;
  double sigma_bearing_deg = 2.3;
  double sigma_cartesian_m = 0.0;  // isotropic floor for extended targets
  bool use_plot_sigmas = false;    // take sigma_range/bearing from each plot
  // Detection, gating, clutter.
  double detection_probability = 0.8;  // P_D; with the online estimate: its prior
  // Online P_D (one value per sensor): exponentially forgotten ratio of the confirmed tracks'
  // posterior detection probability to their visibility, started from detection_probability.
  bool detection_probability_online = false;
  double detection_probability_time_constant_s = 300.0;
  double detection_probability_prior_scans = 20.0;  // prior's weight at start, track-scans
  double gate_probability = 0.99;
  // > 0: a plot inside this (wider) gate of a CONFIRMED track starts no new track, so a
  // target's own outlying plot cannot grow a duplicate track beside it. 0 = off.
  double init_exclusion_probability = 0.0;
  std::string clutter_model = "parametric";  // "parametric" | "nonparametric"
  double clutter_density = 1e-5;             // 1/m^2
  // Non-parametric model only: > 0 counts the plots in the larger of the gate and a disc of this
  // area around the prediction, over that area. The gate's own m_k / V_k caps a single plot's
  // likelihood ratio near P_D gamma / 2 however tight the gate; a fixed window lets a track whose
  // gate has shrunk (velocity known) gain existence faster, while a burst of plots in the window
  // still reads as dense clutter. 0 = the gate alone (Musicki).
  double clutter_window_area_m2 = 0.0;
  bool clutter_map = false;
  double clutter_map_cell_m = 10.0;
  double clutter_map_time_constant_s = 60.0;
  // "ned": square cells of clutter_map_cell_m fixed in the graph frame (land, moored boats);
  // "polar": range x bearing cells around each plot's antenna (sea clutter follows the sensor).
  std::string clutter_map_geometry = "ned";
  // Polar map only: what the map assumes before it has seen a scan, forgotten with
  // clutter_map_time_constant_s. Separate from the floor clutter_density so that the floor can
  // be the open-sea value far from the antenna while the start assumes sea clutter near it
  // (0 = clutter_density, the earlier behaviour).
  double clutter_map_prior_density = 0.0;
  double clutter_map_range_cell_m = 50.0;
  double clutter_map_bearing_cell_deg = 10.0;
  // Existence Markov chain.
  double survival_probability = 0.99;  // per markov_interval_s
  double markov_interval_s = 2.8;
  bool visibility_model = false;
  double visibility_loss_probability = 0.1;      // visible -> invisible per interval
  double visibility_recovery_probability = 0.1;  // invisible -> visible per interval
  // Initiation and track logic.
  double initial_existence = 0.2;
  double birth_density = 0.0;  // 1/m^2; > 0 replaces initial_existence
  double max_speed_mps = 15.0;
  double confirm_threshold = 0.95;     // P_C
  double terminate_threshold = 0.1;    // P_T
  double max_coast_s = 0.0;            // 0 = off
  double termination_grace_scans = 0;  // new tracks skip the P_T test this many scans
  // Re-initiation after a loss (occlusion, merged echoes): a confirmed track deleted by P_T or
  // coasting stays "lost" for reinit_window_s, its state predicted (NCV, NED of the graph
  // origin); a track confirmed inside a lost track's gate (P_G, position) takes the lost ID,
  // so a target that reappears keeps the ID consumers know. 0 = off (a new ID every time).
  double reinit_window_s = 0.0;
  // A plot inside a lost track's gate starts a track at max(initial_existence, this): the
  // loss itself is evidence that a target is near there. 0 = initial_existence.
  double reinit_existence = 0.0;
  double merge_threshold = 7.78;  // chi^2_4 gate; 0 = no merging
  double merge_max_distance_m = 30.0;
  double merge_distance_m = 10.0;     // also merge if this close ...
  double merge_speed_diff_mps = 1.5;  // ... and velocities differ by less (0 = off)
  // Implementation.
  double grid_cell_m = 50.0;
  double max_tracks = 5000;
};

enum class ParamType { kBool, kDouble, kInt, kString };

struct ParamInfo {
  const char* name;
  ParamType type;
  const char* default_text;  // YAML text of the default
  double min;                // inclusive (numbers)
  double max;                // inclusive (numbers)
  const char* unit;
  const char* description;
  const char* choices;  // '|'-separated allowed strings, nullptr for numbers
};

// The schema, in a stable order.
const std::vector<ParamInfo>& tracker_param_table();

// Parses `value` (YAML scalar text) into the parameter `name`, range checked.
// Returns an empty string on success, otherwise a message naming the field.
std::string set_tracker_param(TrackerParams& p, std::string_view name, std::string_view value);

// Cross-field checks (e.g. P_T < P_C). Empty string if fine.
std::string validate_tracker_params(const TrackerParams& p);

// Current value of `name` as text (for logs and result files); empty if unknown.
std::string tracker_param_text(const TrackerParams& p, std::string_view name);

}  // namespace pelorus::ipda

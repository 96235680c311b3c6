#include "pelorus/ipda/params.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace pelorus::ipda {
namespace {

// Member access for the table; kept out of the public header so the table
// itself stays a plain description.
struct Binding {
  double TrackerParams::*d = nullptr;
  bool TrackerParams::*b = nullptr;
  std::string TrackerParams::*s = nullptr;
};

struct Entry {
  ParamInfo info;
  Binding bind;
};

const std::vector<Entry>& entries() {
  using P = TrackerParams;
  static const std::vector<Entry> kEntries = {
      {{"process_noise", ParamType::kDouble, "0.0025", 0.0, 100.0, "m^2/s^4",
        "q of the NCV model (Table II: (0.05 m/s^2)^2); with motion_model imm the steady mode's q",
        nullptr},
       {&P::process_noise}},
      {{"motion_model", ParamType::kString, "ncv", 0, 0, "",
        "ncv: one NCV model with process_noise; imm: interacting multiple model of two NCV "
        "models, q = process_noise (steady) and imm_process_noise_high (manoeuvring), mixed "
        "every scan",
        "ncv|imm"},
       {nullptr, nullptr, &P::motion_model}},
      {{"imm_process_noise_high", ParamType::kDouble, "0.5", 0.0, 100.0, "m^2/s^4",
        "with motion_model imm: q of the manoeuvring mode", nullptr},
       {&P::imm_process_noise_high}},
      {{"imm_switch_probability", ParamType::kDouble, "0.05", 0.0, 0.5, "",
        "with motion_model imm: probability of changing mode per markov_interval_s (both "
        "ways)",
        nullptr},
       {&P::imm_switch_probability}},
      {{"sigma_range_m", ParamType::kDouble, "20.0", 0.01, 1000.0, "m",
        "1-sigma range noise (Table II: 20 m)", nullptr},
       {&P::sigma_range_m}},
      {{"sigma_bearing_deg", ParamType::kDouble, "2.3", 0.001, 45.0, "deg",
        "1-sigma bearing noise (Table II: 2.3 deg)", nullptr},
       {&P::sigma_bearing_deg}},
      {{"sigma_cartesian_m", ParamType::kDouble, "0.0", 0.0, 1000.0, "m",
        "isotropic Cartesian noise added to the converted covariance (target extent)", nullptr},
       {&P::sigma_cartesian_m}},
      {{"use_plot_sigmas", ParamType::kBool, "false", 0, 1, "",
        "use each plot's sigma_range/sigma_bearing instead of the two parameters above", nullptr},
       {nullptr, &P::use_plot_sigmas}},
      {{"detection_probability", ParamType::kDouble, "0.8", 0.01, 0.999, "",
        "P_D of a visible target", nullptr},
       {&P::detection_probability}},
      {{"detection_probability_online", ParamType::kBool, "false", 0, 1, "",
        "estimate P_D on line from the confirmed tracks (detection_probability is the prior)",
        nullptr},
       {nullptr, &P::detection_probability_online}},
      {{"detection_probability_time_constant_s", ParamType::kDouble, "300.0", 1.0, 1e6, "s",
        "memory of the online P_D estimate (exponential forgetting)", nullptr},
       {&P::detection_probability_time_constant_s}},
      {{"detection_probability_prior_scans", ParamType::kDouble, "20.0", 0.0, 1e6, "",
        "weight of detection_probability at the start of the online estimate, in confirmed-track "
        "scans (forgotten like the data)",
        nullptr},
       {&P::detection_probability_prior_scans}},
      {{"gate_probability", ParamType::kDouble, "0.99", 0.5, 0.999999, "",
        "P_G; gate threshold gamma = -2 ln(1 - P_G) (chi^2, 2 dof)", nullptr},
       {&P::gate_probability}},
      {{"init_exclusion_probability", ParamType::kDouble, "0", 0, 0.999999, "",
        "> 0: plots inside this gate (chi^2, 2 dof) of a confirmed track start no track (0 = off)",
        nullptr},
       {&P::init_exclusion_probability}},
      {{"clutter_model", ParamType::kString, "parametric", 0, 0, "",
        "parametric: clutter_density (and clutter map); nonparametric: m_k/V_k estimate per track",
        "parametric|nonparametric"},
       {nullptr, nullptr, &P::clutter_model}},
      {{"clutter_density", ParamType::kDouble, "1e-5", 1e-12, 1.0, "1/m^2",
        "lambda, false plots per m^2 per scan (floor when the clutter map is on)", nullptr},
       {&P::clutter_density}},
      {{"clutter_window_area_m2", ParamType::kDouble, "0", 0.0, 1e9, "m^2",
        "nonparametric clutter: count plots in the larger of the gate and a disc of this area "
        "around the prediction (0 = the gate alone)",
        nullptr},
       {&P::clutter_window_area_m2}},
      {{"clutter_map", ParamType::kBool, "false", 0, 1, "",
        "learn a spatial clutter density from plots not explained by confirmed tracks", nullptr},
       {nullptr, &P::clutter_map}},
      {{"clutter_map_cell_m", ParamType::kDouble, "10.0", 1.0, 1000.0, "m",
        "clutter map cell size (density read as a 3x3-cell average)", nullptr},
       {&P::clutter_map_cell_m}},
      {{"clutter_map_time_constant_s", ParamType::kDouble, "60.0", 1.0, 1e6, "s",
        "memory of the clutter map (exponential forgetting)", nullptr},
       {&P::clutter_map_time_constant_s}},
      {{"clutter_map_geometry", ParamType::kString, "ned", 0, 0, "",
        "ned: square cells fixed in the graph frame; polar: range x bearing cells around the "
        "plot's antenna (sea clutter)",
        "ned|polar"},
       {nullptr, nullptr, &P::clutter_map_geometry}},
      {{"clutter_map_prior_density", ParamType::kDouble, "0", 0, 1.0, "1/m^2",
        "polar map: density assumed where the map has no data yet, forgotten with tau "
        "(0 = clutter_density)",
        nullptr},
       {&P::clutter_map_prior_density}},
      {{"clutter_map_range_cell_m", ParamType::kDouble, "50.0", 1.0, 1e5, "m",
        "range size of a polar clutter-map cell", nullptr},
       {&P::clutter_map_range_cell_m}},
      {{"clutter_map_bearing_cell_deg", ParamType::kDouble, "10.0", 0.1, 90.0, "deg",
        "bearing size of a polar clutter-map cell (rounded to divide 360)", nullptr},
       {&P::clutter_map_bearing_cell_deg}},
      {{"survival_probability", ParamType::kDouble, "0.99", 0.5, 1.0, "",
        "P_S over markov_interval_s; P_S(dt) = P_S^(dt / markov_interval_s)", nullptr},
       {&P::survival_probability}},
      {{"markov_interval_s", ParamType::kDouble, "2.8", 0.01, 1000.0, "s",
        "reference interval of survival/visibility probabilities (Table II T_r)", nullptr},
       {&P::markov_interval_s}},
      {{"visibility_model", ParamType::kBool, "false", 0, 1, "",
        "IPDA Markov chain two: existing targets may be invisible (occlusion)", nullptr},
       {nullptr, &P::visibility_model}},
      {{"visibility_loss_probability", ParamType::kDouble, "0.1", 0.0, 1.0, "",
        "visible -> invisible per markov_interval_s", nullptr},
       {&P::visibility_loss_probability}},
      {{"visibility_recovery_probability", ParamType::kDouble, "0.1", 0.0, 1.0, "",
        "invisible -> visible per markov_interval_s", nullptr},
       {&P::visibility_recovery_probability}},
      {{"initial_existence", ParamType::kDouble, "0.2", 1e-6, 0.99, "",
        "existence probability of a new preliminary track", nullptr},
       {&P::initial_existence}},
      {{"birth_density", ParamType::kDouble, "0.0", 0.0, 1.0, "1/m^2",
        "if > 0: r0 = P_D b / (lambda + P_D b) with the local clutter density", nullptr},
       {&P::birth_density}},
      {{"max_speed_mps", ParamType::kDouble, "15.0", 0.1, 100.0, "m/s",
        "v_max of the initiation velocity prior, sigma_v^2 = v_max^2 / 3", nullptr},
       {&P::max_speed_mps}},
      {{"confirm_threshold", ParamType::kDouble, "0.95", 0.5, 0.999999, "", "P_C (Table II: 0.95)",
        nullptr},
       {&P::confirm_threshold}},
      {{"terminate_threshold", ParamType::kDouble, "0.1", 1e-6, 0.5, "", "P_T (Table II: 0.1)",
        nullptr},
       {&P::terminate_threshold}},
      {{"max_coast_s", ParamType::kDouble, "0.0", 0.0, 1e6, "s",
        "terminate a track without a likely plot for this long (0 = off)", nullptr},
       {&P::max_coast_s}},
      {{"termination_grace_scans", ParamType::kInt, "0", 0, 10, "",
        "a preliminary track is exempt from the P_T test for its first N scans (lets a small "
        "initial_existence survive the weak first update of a single-point track)",
        nullptr},
       {&P::termination_grace_scans}},
      {{"reinit_window_s", ParamType::kDouble, "0.0", 0.0, 1e6, "s",
        "a confirmed track deleted by P_T or coasting is kept predicted this long; a new track "
        "confirmed inside its gate takes its ID (0 = off: every track a new ID)",
        nullptr},
       {&P::reinit_window_s}},
      {{"reinit_existence", ParamType::kDouble, "0.0", 0.0, 0.99, "",
        "with reinit_window_s: initial existence of a track started inside a lost track's gate "
        "(0 = initial_existence; the larger of the two is used)",
        nullptr},
       {&P::reinit_existence}},
      {{"merge_threshold", ParamType::kDouble, "7.78", 0.0, 1000.0, "",
        "merge two tracks if their state difference has Mahalanobis^2 below this (4 dof, 0 = "
        "off)",
        nullptr},
       {&P::merge_threshold}},
      {{"merge_max_distance_m", ParamType::kDouble, "30.0", 0.0, 1e5, "m",
        "and their positions are closer than this", nullptr},
       {&P::merge_max_distance_m}},
      {{"merge_distance_m", ParamType::kDouble, "10.0", 0.0, 1e5, "m",
        "also merge two tracks closer than this whose velocities differ by less than "
        "merge_speed_diff_mps (covariances of long-lived tracks get too small for the test above)",
        nullptr},
       {&P::merge_distance_m}},
      {{"merge_speed_diff_mps", ParamType::kDouble, "1.5", 0.0, 100.0, "m/s",
        "velocity difference limit of that Euclidean merge rule (0 = rule off)", nullptr},
       {&P::merge_speed_diff_mps}},
      {{"grid_cell_m", ParamType::kDouble, "50.0", 1.0, 1e6, "m",
        "cell size of the spatial index used for gating", nullptr},
       {&P::grid_cell_m}},
      {{"max_tracks", ParamType::kInt, "5000", 1, 1e6, "",
        "cap on live tracks; unused plots beyond it start no track (logged)", nullptr},
       {&P::max_tracks}},
  };
  return kEntries;
}

const Entry* find(std::string_view name) {
  for (const auto& e : entries()) {
    if (name == e.info.name) return &e;
  }
  return nullptr;
}

std::string trim(std::string_view v) {
  size_t a = 0, b = v.size();
  while (a < b && (v[a] == ' ' || v[a] == '\t' || v[a] == '"' || v[a] == '\'')) ++a;
  while (b > a && (v[b - 1] == ' ' || v[b - 1] == '\t' || v[b - 1] == '"' || v[b - 1] == '\'')) --b;
  return std::string(v.substr(a, b - a));
}

}  // namespace

const std::vector<ParamInfo>& tracker_param_table() {
  static const std::vector<ParamInfo> kTable = [] {
    std::vector<ParamInfo> t;
    for (const auto& e : entries()) t.push_back(e.info);
    return t;
  }();
  return kTable;
}

std::string set_tracker_param(TrackerParams& p, std::string_view name, std::string_view value) {
  const Entry* e = find(name);
  if (!e) return "unknown tracker parameter '" + std::string(name) + "'";
  const std::string v = trim(value);
  const std::string field = "parameter '" + std::string(name) + "'";
  switch (e->info.type) {
    case ParamType::kBool:
      if (v == "true" || v == "True" || v == "1" || v == "on" || v == "yes") {
        p.*(e->bind.b) = true;
      } else if (v == "false" || v == "False" || v == "0" || v == "off" || v == "no") {
        p.*(e->bind.b) = false;
      } else {
        return field + ": '" + v + "' is not a boolean";
      }
      return {};
    case ParamType::kString: {
      const std::string choices = e->info.choices ? e->info.choices : "";
      if (!choices.empty()) {
        bool ok = false;
        size_t start = 0;
        while (start <= choices.size()) {
          size_t end = choices.find('|', start);
          if (end == std::string::npos) end = choices.size();
          if (choices.compare(start, end - start, v) == 0) ok = true;
          start = end + 1;
        }
        if (!ok) return field + ": '" + v + "' is not one of " + choices;
      }
      p.*(e->bind.s) = v;
      return {};
    }
    case ParamType::kDouble:
    case ParamType::kInt: {
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(d)) {
        return field + ": '" + v + "' is not a finite number";
      }
      if (e->info.type == ParamType::kInt && d != std::floor(d)) {
        return field + ": '" + v + "' is not an integer";
      }
      if (d < e->info.min || d > e->info.max) {
        char buf[160];
        std::snprintf(buf, sizeof buf, ": %g is outside [%g, %g]", d, e->info.min, e->info.max);
        return field + buf;
      }
      p.*(e->bind.d) = d;
      return {};
    }
  }
  return field + ": unhandled type";
}

std::string validate_tracker_params(const TrackerParams& p) {
  // Re-run the range checks so a struct filled in code gets the same scrutiny
  // as one read from a file.
  for (const auto& e : entries()) {
    const std::string text = tracker_param_text(p, e.info.name);
    TrackerParams scratch = p;
    std::string err = set_tracker_param(scratch, e.info.name, text);
    if (!err.empty()) return err;
  }
  if (p.terminate_threshold >= p.confirm_threshold) {
    return "terminate_threshold must be below confirm_threshold";
  }
  if (p.reinit_existence >= p.confirm_threshold) {
    return "reinit_existence must be below confirm_threshold (a single plot confirms nothing)";
  }
  if (p.initial_existence >= p.confirm_threshold) {
    return "initial_existence must be below confirm_threshold (a single plot confirms nothing)";
  }
  return {};
}

std::string tracker_param_text(const TrackerParams& p, std::string_view name) {
  const Entry* e = find(name);
  if (!e) return {};
  switch (e->info.type) {
    case ParamType::kBool:
      return p.*(e->bind.b) ? "true" : "false";
    case ParamType::kString:
      return p.*(e->bind.s);
    case ParamType::kDouble:
    case ParamType::kInt: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", p.*(e->bind.d));
      return buf;
    }
  }
  return {};
}

}  // namespace pelorus::ipda

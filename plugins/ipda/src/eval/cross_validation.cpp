#include "pelorus/ipda/cross_validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

namespace pelorus::ipda {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Every dimension the search knows, with its range. Ranges are wide on
// purpose: the search, not the range, should find the value.
const std::vector<SearchDim>& known_dims() {
  static const std::vector<SearchDim> k = {
      {"process_noise", 1e-3, 1.0, true},
      {"sigma_range_m", 0.3, 30.0, true},
      {"sigma_bearing_deg", 0.1, 3.0, true},
      {"source.sigma_range_m", 0.3, 30.0, true},
      {"source.sigma_bearing_deg", 0.1, 3.0, true},
      {"detection_probability", 0.5, 0.99, false},
      {"clutter_density", 1e-7, 1e-3, true},
      {"survival_probability", 0.9, 0.999, false},
      {"visibility_loss_probability", 0.005, 0.3, true},
      {"visibility_recovery_probability", 0.05, 0.9, false},
      {"initial_existence", 0.01, 0.5, true},
      {"max_speed_mps", 1.0, 15.0, false},
      {"reinit_existence", 0.01, 0.9, true},
      {"imm_process_noise_high", 0.1, 10.0, true},
      {"imm_switch_probability", 0.005, 0.5, true},
      // Radius 18-310 m: from about one early gate to the whole near harbour.
      {"clutter_window_area_m2", 1e3, 3e5, true},
  };
  return k;
}

const SearchDim* find_dim(const std::string& name) {
  for (const SearchDim& d : known_dims()) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

// With the IMM, process_noise is the steady mode's q and the two modes' ranges do not overlap,
// so the search cannot spend samples on the mirror image of a set (modes swapped) nor on two
// equal modes (the NCV, searched on its own).
SearchDim for_model(const SearchDim& d, const TrackerParams& p) {
  if (p.motion_model == "imm" && d.name == "process_noise") return {d.name, 1e-4, 0.1, true};
  return d;
}

// Unit-cube coordinate of a value and back.
double to_unit(const SearchDim& d, double v) {
  if (d.log_scale) return (std::log(v) - std::log(d.lo)) / (std::log(d.hi) - std::log(d.lo));
  return (v - d.lo) / (d.hi - d.lo);
}
double from_unit(const SearchDim& d, double u) {
  u = std::clamp(u, 0.0, 1.0);
  if (d.log_scale) return std::exp(std::log(d.lo) + u * (std::log(d.hi) - std::log(d.lo)));
  return d.lo + u * (d.hi - d.lo);
}

// Summary over scenarios, with the same aggregation as track-eval.
nlohmann::ordered_json summary_value(const std::vector<EvalResult>& rs, double coverage_weight) {
  double g = 0, g2 = 0, cov = 0, f = 0, b = 0, conf = 0;
  for (const EvalResult& r : rs) {
    g += r.gospa_mean;
    g2 += r.gospa_rms;
    cov += r.coverage;
    f += static_cast<double>(r.false_tracks);
    b += static_cast<double>(r.track_breaks);
    conf += static_cast<double>(r.confirmed_tracks);
  }
  const double n = rs.empty() ? 1.0 : static_cast<double>(rs.size());
  return {{"gospa_mean", g / n},
          {"gospa_rms", g2 / n},
          {"coverage", cov / n},
          {"false_tracks", f},
          {"track_breaks", b},
          {"confirmed_tracks", conf},
          {"objective", tuning_objective(rs, coverage_weight)}};
}

nlohmann::ordered_json params_value(const Candidate& c, const std::vector<SearchDim>& dims) {
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  for (const SearchDim& d : dims) o[d.name] = get_dimension(c, d.name);
  return o;
}

}  // namespace

std::vector<SearchDim> default_search_space(const TrackerParams& p) {
  std::vector<SearchDim> out;
  for (const SearchDim& d : known_dims()) {
    const std::string& n = d.name;
    if ((n == "sigma_range_m" || n == "sigma_bearing_deg") && p.use_plot_sigmas) continue;
    if (n.rfind("source.", 0) == 0 && !p.use_plot_sigmas) continue;
    if (n == "detection_probability" && p.detection_probability_online) continue;
    if (n == "clutter_density" && (p.clutter_model != "parametric" || p.clutter_map)) continue;
    if (n.rfind("visibility_", 0) == 0 && !p.visibility_model) continue;
    if (n == "reinit_existence" && !(p.reinit_window_s > 0.0)) continue;
    if (n.rfind("imm_", 0) == 0 && p.motion_model != "imm") continue;
    if (n == "clutter_window_area_m2" &&
        !(p.clutter_model == "nonparametric" && p.clutter_window_area_m2 > 0.0))
      continue;
    // Fixed by default (0.05 per markov_interval_s): searched too, it lost leave-one-out
    // (plugins/ipda/README.md); --cv-free can still name it.
    if (n == "imm_switch_probability") continue;
    out.push_back(for_model(d, p));
  }
  return out;
}

bool select_search_space(const std::string& names, const TrackerParams& p,
                         std::vector<SearchDim>* out, std::string* error) {
  out->clear();
  size_t start = 0;
  while (start <= names.size()) {
    size_t end = names.find(',', start);
    if (end == std::string::npos) end = names.size();
    const std::string n = names.substr(start, end - start);
    start = end + 1;
    if (n.empty()) continue;
    const SearchDim* d = find_dim(n);
    if (!d) {
      std::string known;
      for (const SearchDim& k : known_dims()) known += (known.empty() ? "" : ", ") + k.name;
      *error = "--cv-free: unknown search parameter '" + n + "' (known: " + known + ")";
      return false;
    }
    out->push_back(for_model(*d, p));
  }
  if (out->empty()) {
    *error = "--cv-free: no parameter named";
    return false;
  }
  return true;
}

bool set_dimension(Candidate* c, const std::string& name, double v) {
  if (name == "source.sigma_range_m") {
    if (!(v > 0.0)) return false;
    c->noise.sigma_range_m = v;
    return true;
  }
  if (name == "source.sigma_bearing_deg") {
    if (!(v > 0.0)) return false;
    c->noise.sigma_bearing_rad = v * std::numbers::pi / 180.0;
    return true;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return set_tracker_param(c->tracker, name, buf).empty();
}

double get_dimension(const Candidate& c, const std::string& name) {
  if (name == "source.sigma_range_m") return c.noise.sigma_range_m;
  if (name == "source.sigma_bearing_deg")
    return c.noise.sigma_bearing_rad * 180.0 / std::numbers::pi;
  const std::string t = tracker_param_text(c.tracker, name);
  return t.empty() ? std::nan("") : std::strtod(t.c_str(), nullptr);
}

double tuning_objective(const std::vector<EvalResult>& rs, double coverage_weight) {
  if (rs.empty()) return kInf;
  double g = 0, cov = 0, f = 0, b = 0;
  for (const EvalResult& r : rs) {
    g += r.gospa_mean;
    cov += r.coverage;
    f += static_cast<double>(r.false_tracks);
    b += static_cast<double>(r.track_breaks);
  }
  const double n = static_cast<double>(rs.size());
  return g / n + coverage_weight * (1.0 - cov / n) + 0.5 * f / n + 2.0 * b / n;
}

SearchResult search_parameters(const Candidate& start, const std::vector<SearchDim>& dims,
                               const SearchOptions& opt,
                               const std::function<double(const Candidate&)>& score) {
  SearchResult best{start, score(start), 1};
  if (dims.empty()) return best;
  auto eval_at = [&](const std::vector<double>& u, Candidate* c) {
    *c = start;
    for (size_t k = 0; k < dims.size(); ++k) {
      if (!set_dimension(c, dims[k].name, from_unit(dims[k], u[k]))) return kInf;
    }
    ++best.evaluations;
    return score(*c);
  };
  std::vector<double> u_best(dims.size());
  for (size_t k = 0; k < dims.size(); ++k) {
    const double v = get_dimension(start, dims[k].name);
    u_best[k] = std::isfinite(v) && v > 0.0 ? std::clamp(to_unit(dims[k], v), 0.0, 1.0) : 0.5;
  }
  // 1. Random sampling of the unit cube (fixed seed: the search is repeatable).
  std::mt19937_64 rng(opt.seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> u(dims.size());
  Candidate c;
  for (int s = 0; s < opt.random_samples; ++s) {
    for (double& x : u) x = uni(rng);
    const double j = eval_at(u, &c);
    if (j < best.objective) {
      best.objective = j;
      best.best = c;
      u_best = u;
    }
  }
  // 2. Coordinate search from the best point: +-step per dimension, the step
  // halved after a pass without improvement.
  double step = 0.1;
  int budget = opt.local_evaluations;
  while (budget > 0 && step > 0.004) {
    bool improved = false;
    for (size_t k = 0; k < dims.size() && budget > 0; ++k) {
      for (double sign : {1.0, -1.0}) {
        if (budget <= 0) break;
        u = u_best;
        u[k] = std::clamp(u[k] + sign * step, 0.0, 1.0);
        if (u[k] == u_best[k]) continue;
        --budget;
        const double j = eval_at(u, &c);
        if (j < best.objective) {
          best.objective = j;
          best.best = c;
          u_best = u;
          improved = true;
          break;
        }
      }
    }
    if (!improved) step *= 0.5;
  }
  return best;
}

std::vector<CvFold> leave_one_out_splits(size_t scenarios) {
  std::vector<CvFold> folds(scenarios);
  for (size_t k = 0; k < scenarios; ++k) {
    folds[k].held_out = k;
    for (size_t i = 0; i < scenarios; ++i) {
      if (i != k) folds[k].tuned_on.push_back(i);
    }
  }
  return folds;
}

std::vector<CvFold> leave_one_out(size_t scenarios, const Candidate& start,
                                  const std::vector<SearchDim>& dims, const SearchOptions& opt,
                                  const ScenarioEval& eval) {
  std::vector<CvFold> folds = leave_one_out_splits(scenarios);
  for (CvFold& f : folds) {
    const std::vector<size_t> tuning = f.tuned_on;  // the only scenarios the search sees
    f.search = search_parameters(start, dims, opt, [&](const Candidate& c) {
      std::vector<EvalResult> rs;
      rs.reserve(tuning.size());
      for (size_t s : tuning) rs.push_back(eval(c, s));
      return tuning_objective(rs, opt.coverage_weight);
    });
    f.held_out_result = eval(f.search.best, f.held_out);
  }
  return folds;
}

Candidate neutral_start(const Candidate& c, const std::vector<SearchDim>& dims) {
  const Candidate defaults;
  Candidate out = c;
  for (const SearchDim& d : dims) {
    const double v = std::clamp(get_dimension(defaults, d.name), d.lo, d.hi);
    set_dimension(&out, d.name, v);
  }
  return out;
}

std::string autoferry_cv_json(const std::vector<AutoferryScenario>& scenarios,
                              const Candidate& given, const std::vector<SearchDim>& dims,
                              const SearchOptions& opt, const EvalParams& scoring,
                              const TrackerFactory& make) {
  // The given values of the free parameters were found on these scenarios; a
  // fold must not start from them.
  const Candidate start = neutral_start(given, dims);
  const ScenarioEval eval = [&](const Candidate& c, size_t s) -> EvalResult {
    if (!validate_tracker_params(c.tracker).empty()) {
      EvalResult bad;
      bad.gospa_mean = kInf;
      return bad;
    }
    return replay_autoferry(scenarios[s], c.tracker, c.noise, scoring, false, make).eval;
  };
  const std::vector<CvFold> folds = leave_one_out(scenarios.size(), start, dims, opt, eval);
  // The set to commit: the same search on every scenario (its score is in-sample).
  std::vector<size_t> all(scenarios.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  const SearchResult full = search_parameters(start, dims, opt, [&](const Candidate& c) {
    std::vector<EvalResult> rs;
    for (size_t s : all) rs.push_back(eval(c, s));
    return tuning_objective(rs, opt.coverage_weight);
  });
  std::vector<EvalResult> held, in_sample, start_rs, given_rs;
  for (const CvFold& f : folds) held.push_back(f.held_out_result);
  for (size_t s : all) {
    in_sample.push_back(eval(full.best, s));
    start_rs.push_back(eval(start, s));
    given_rs.push_back(eval(given, s));
  }

  nlohmann::ordered_json free = nlohmann::ordered_json::array();
  for (const SearchDim& d : dims) free.push_back(d.name);
  char cw_text[32];
  std::snprintf(cw_text, sizeof cw_text, "%g", opt.coverage_weight);
  const std::string cw = cw_text;
  nlohmann::ordered_json o;
  o["cv"] = "leave-one-scenario-out";
  o["search"] = {{"free", free},
                 {"random_samples", opt.random_samples},
                 {"local_evaluations", opt.local_evaluations},
                 {"seed", opt.seed},
                 {"objective", "mean gospa_mean + " + cw +
                                   " (1 - mean coverage) + 0.5 false_tracks/scenario + "
                                   "2 track_breaks/scenario"}};
  o["held_out"] = summary_value(held, opt.coverage_weight);
  o["in_sample"] = summary_value(in_sample, opt.coverage_weight);
  o["in_sample_params"] = params_value(full.best, dims);
  o["start"] = summary_value(start_rs, opt.coverage_weight);
  o["config"] = summary_value(given_rs, opt.coverage_weight);
  o["folds"] = nlohmann::ordered_json::array();
  for (const CvFold& f : folds) {
    nlohmann::ordered_json tuned_on = nlohmann::ordered_json::array();
    for (size_t k : f.tuned_on) tuned_on.push_back(scenarios[k].name);
    o["folds"].push_back({{"held_out", scenarios[f.held_out].name},
                          {"tuned_on", tuned_on},
                          {"tuning_objective", f.search.objective},
                          {"evaluations", f.search.evaluations},
                          {"params", params_value(f.search.best, dims)},
                          {"result", eval_result_value(f.held_out_result, 0.0)}});
  }
  return o.dump();
}

}  // namespace pelorus::ipda

#include "pelorus/ipda/eval_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>

namespace pelorus::ipda {
namespace {

bool set_raw(EvalConfig* cfg, const std::string& name, const std::string& value, bool strict,
             std::string* error) {
  bool replaced = false;
  for (auto& [k, v] : cfg->tracker_raw) {
    if (k == name) {
      v = value;
      replaced = true;
    }
  }
  if (!replaced) cfg->tracker_raw.emplace_back(name, value);
  const std::string err = set_tracker_param(cfg->tracker, name, value);
  if (!err.empty() && strict) {
    *error = err;
    return false;
  }
  return true;
}

bool number(const YAML::Node& n, const std::string& where, double* out, std::string* error) {
  try {
    *out = n.as<double>();
  } catch (const YAML::Exception&) {
    *error = where + ": not a number";
    return false;
  }
  if (!std::isfinite(*out)) {
    *error = where + ": not finite";
    return false;
  }
  return true;
}

}  // namespace

bool load_eval_config(const std::string& path, bool strict_tracker, EvalConfig* out,
                      std::string* error) {
  *out = EvalConfig{};
  if (path.empty()) return true;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    *error = path + ": " + e.what();
    return false;
  }
  if (!root.IsMap()) {
    *error = path + ": top level must be a map with tracker/source/scoring";
    return false;
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "tracker" && key != "source" && key != "scoring") {
      *error = path + ": unknown section '" + key + "' (expected tracker, source, scoring)";
      return false;
    }
  }
  if (const YAML::Node t = root["tracker"]) {
    if (!t.IsMap()) {
      *error = path + ": tracker must be a map of parameter: value";
      return false;
    }
    for (const auto& kv : t) {
      const std::string name = kv.first.as<std::string>();
      if (!kv.second.IsScalar()) {
        *error = path + ": tracker." + name + " must be a scalar";
        return false;
      }
      std::string err;
      if (!set_raw(out, name, kv.second.Scalar(), strict_tracker, &err)) {
        *error = path + ": tracker." + name + ": " + err;
        return false;
      }
    }
    if (strict_tracker) {
      const std::string err = validate_tracker_params(out->tracker);
      if (!err.empty()) {
        *error = path + ": tracker: " + err;
        return false;
      }
    }
  }
  if (const YAML::Node s = root["source"]) {
    for (const auto& kv : s) {
      const std::string name = kv.first.as<std::string>();
      const std::string where = path + ": source." + name;
      double v = 0;
      if (!number(kv.second, where, &v, error)) return false;
      if (name == "sigma_range_m" && v > 0) {
        out->noise.sigma_range_m = v;
      } else if (name == "sigma_bearing_deg" && v > 0) {
        out->noise.sigma_bearing_rad = v * std::numbers::pi / 180.0;
      } else if (name == "sensor_id") {
        out->sensor_id = static_cast<int>(v);
      } else {
        *error = where + ": unknown or non-positive (sigma_range_m, sigma_bearing_deg, sensor_id)";
        return false;
      }
    }
  }
  if (const YAML::Node s = root["scoring"]) {
    for (const auto& kv : s) {
      const std::string name = kv.first.as<std::string>();
      const std::string where = path + ": scoring." + name;
      double v = 0;
      if (!number(kv.second, where, &v, error)) return false;
      if (v <= 0) {
        *error = where + ": must be positive";
        return false;
      }
      if (name == "gospa_c") {
        out->scoring.gospa_c = v;
      } else if (name == "gospa_p") {
        out->scoring.gospa_p = v;
      } else if (name == "gospa_alpha") {
        if (v > 2) {
          *error = where + ": alpha must be in (0, 2]";
          return false;
        }
        out->scoring.gospa_alpha = v;
      } else if (name == "pair_distance_m") {
        out->scoring.pair_distance_m = v;
      } else {
        *error = where + ": unknown (gospa_c, gospa_p, gospa_alpha, pair_distance_m)";
        return false;
      }
    }
  }
  return true;
}

bool apply_tracker_override(const std::string& assignment, bool strict_tracker, EvalConfig* cfg,
                            std::string* error) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    *error = "--set expects name=value, got '" + assignment + "'";
    return false;
  }
  std::string err;
  if (!set_raw(cfg, assignment.substr(0, eq), assignment.substr(eq + 1), strict_tracker, &err)) {
    *error = "--set " + assignment + ": " + err;
    return false;
  }
  if (strict_tracker) {
    err = validate_tracker_params(cfg->tracker);
    if (!err.empty()) {
      *error = "--set " + assignment + ": " + err;
      return false;
    }
  }
  return true;
}

}  // namespace pelorus::ipda

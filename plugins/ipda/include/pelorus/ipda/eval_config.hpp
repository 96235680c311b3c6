// Reading the per-dataset tracking config (configs/tracking/*.yaml).
//
// The file has three sections, so that one file fixes everything that
// track-eval needs for one dataset:
//   tracker: {name: value, ...}   parameters of the tracker plugin
//   source:  {sigma_range_m, sigma_bearing_deg, sensor_id}   how plots are declared
//   scoring: {gospa_c, gospa_p, gospa_alpha, pair_distance_m}
// The tracker section is also kept as raw text pairs so that another tracker
// plugin (track-eval --tracker ID) can be given its own parameters.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/evaluation.hpp"
#include "pelorus/ipda/params.hpp"

namespace pelorus::ipda {

struct EvalConfig {
  std::vector<std::pair<std::string, std::string>> tracker_raw;  // in file order
  TrackerParams tracker;  // tracker_raw applied to the defaults (if it names our params)
  PlotNoise noise;
  int sensor_id = 2;
  EvalParams scoring;
};

// Loads `path` (empty: defaults only). Unknown tracker keys are an error only
// when `strict_tracker` (i.e. the tracker is org.pelorus.ipda).
bool load_eval_config(const std::string& path, bool strict_tracker, EvalConfig* out,
                      std::string* error);

// Applies "name=value" (tracker parameter) to the config.
bool apply_tracker_override(const std::string& assignment, bool strict_tracker, EvalConfig* cfg,
                            std::string* error);

}  // namespace pelorus::ipda

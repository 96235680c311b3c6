// Loader and direct replay of the Autoferry sensor-fusion dataset
// (github.com/Autoferry/sensor_fusion_dataset; layout in
// data/autoferry-sensor-fusion/README.md).
//
// Only the radar (sensorID 2) is used. Plots are given there relative to the
// own ship in NED; they are converted to the dataset's "Piren" NED frame,
// which is also the frame of the ground truth and of every output here.
// Ground-truth positions are the GNSS antennas of the target boats, sampled
// at every sensor message; velocities are derived from them by differencing
// over about +-1 s.
//
// `replay_autoferry` runs the tracker core directly (no host). The plugin's
// track-eval command runs the same data through the host instead; both must
// give the same numbers.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pelorus/ipda/evaluation.hpp"
#include "pelorus/ipda/tracker.hpp"

namespace pelorus::ipda {

struct AutoferryScan {
  double time_s = 0.0;  // unix time
  double own_north = 0.0, own_east = 0.0;
  std::vector<Vec2> plots;  // Piren NED
  std::vector<TruthPoint> truth;
};

struct AutoferryScenario {
  std::string name;  // folder name, e.g. "scenario2"
  std::vector<AutoferryScan> scans;
};

// Loads DIR/*_detections.json and DIR/*_groundTruth.json. Errors name the
// file and the entry.
bool load_autoferry_scenario(const std::string& dir, AutoferryScenario* out, std::string* error,
                             int sensor_id = 2);

// DIR itself if it holds a *_detections.json, else its sub-folders that do
// (sorted by name).
std::vector<std::string> autoferry_scenario_dirs(const std::string& dir);

// Noise the dataset's plots are declared with (the dataset has none).
struct PlotNoise {
  double sigma_range_m = 5.0;
  double sigma_bearing_rad = 0.02;
};

int64_t unix_to_ns(double t_s);
Scan make_tracker_scan(const AutoferryScan& s, const PlotNoise& noise);

struct OutputTrack {
  uint64_t id;
  double north, east, v_north, v_east, existence;
};
// One line of the --tracks-out file (without newline).
std::string tracks_out_line(double time_s, const std::vector<OutputTrack>& tracks);

struct ReplayResult {
  EvalResult eval;
  double ms_per_scan = 0.0;  // tracker time only
  std::vector<std::string> tracks_lines;
  size_t rejections = 0;
};

// Builds the tracker core a replay runs: IPDA by default; any core derived
// from Tracker (plugins/jipda) runs through the same replay and scoring.
using TrackerFactory = std::function<std::unique_ptr<Tracker>(const TrackerParams&)>;

ReplayResult replay_autoferry(const AutoferryScenario& sc, const TrackerParams& params,
                              const PlotNoise& noise, const EvalParams& eval,
                              bool keep_lines = false, const TrackerFactory& make = {});

}  // namespace pelorus::ipda

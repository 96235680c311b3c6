// Scoring of a tracker's confirmed tracks against ground truth, scan by scan.
//
// Metrics (all with the definitions used for the vimmjipda comparison of
// issue 5):
// - GOSPA (Rahmathullah, Garcia-Fernandez, Svensson 2017) per scan with
//   cut-off c, order p and alpha; mean over scans (gospa_mean) and root mean
//   square over scans (gospa_rms, the figure Helgesen et al. 2022 publish).
// - Pairing: per scan an optimal (Hungarian) assignment of confirmed tracks to
//   targets, pairs only closer than `pair_distance_m`.
// - coverage: paired target-scans / all target-scans.
// - track break: a target paired with a different ID than the ID it was last
//   paired with (the first pairing is no break).
// - false track: a confirmed ID that was within pair_distance_m of some target
//   in fewer than half of the scans it was reported (or never).
// - time to confirm: from a target's first scan to its first pairing.
// - RMS position / velocity error over the paired target-scans.
#pragma once

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pelorus::ipda {

struct EvalParams {
  double gospa_c = 20.0;
  double gospa_p = 2.0;
  double gospa_alpha = 2.0;
  double pair_distance_m = 20.0;
};

struct TruthPoint {
  int id = 0;
  double north = 0.0, east = 0.0;
  double v_north = 0.0, v_east = 0.0;
  bool has_velocity = false;
};

struct EstimatePoint {
  uint64_t id = 0;
  double north = 0.0, east = 0.0;
  double v_north = 0.0, v_east = 0.0;
};

// Optimal assignment minimising the sum of cost[i][j] over a full matching of
// the smaller side (rows x cols, any shape). Returns for each row the column
// (or -1 if the row is left over because rows > cols).
std::vector<int> hungarian(const std::vector<std::vector<double>>& cost);

// GOSPA distance between point sets (positions only).
double gospa(const std::vector<TruthPoint>& truth, const std::vector<EstimatePoint>& est, double c,
             double p, double alpha);

struct TargetSummary {
  int id = 0;
  size_t scans = 0;
  size_t paired = 0;
  size_t breaks = 0;
  std::vector<uint64_t> track_ids;  // distinct IDs paired with it, in order of first pairing
  double time_to_confirm_s = -1.0;  // -1: never paired
};

struct EvalResult {
  size_t scans = 0;
  double gospa_mean = 0.0;
  double gospa_rms = 0.0;     // sqrt(mean over scans of GOSPA^2)
  std::vector<double> gospa;  // per scan
  size_t track_breaks = 0;
  size_t false_tracks = 0;
  size_t confirmed_tracks = 0;  // distinct confirmed IDs reported
  size_t true_targets = 0;
  double tracks_per_target = 0.0;  // mean distinct paired IDs per target
  double time_to_confirm_s = 0.0;  // mean over targets ever paired
  size_t targets_never_tracked = 0;
  double rms_position_m = 0.0;
  double rms_velocity_mps = 0.0;
  double coverage = 0.0;
  std::vector<TargetSummary> targets;
};

class Evaluator {
 public:
  explicit Evaluator(const EvalParams& p = {}) : p_(p) {}
  void add_scan(double time_s, const std::vector<TruthPoint>& truth,
                const std::vector<EstimatePoint>& confirmed);
  EvalResult finish() const;

 private:
  struct IdLife {
    size_t life = 0;
    size_t near = 0;
  };
  struct TargetState {
    TargetSummary s;
    double first_time_s = 0.0;
    uint64_t last_id = 0;
    bool has_last = false;
  };
  EvalParams p_;
  std::vector<double> gospa_;
  std::map<uint64_t, IdLife> ids_;
  std::map<int, TargetState> targets_;
  double sq_pos_ = 0.0, sq_vel_ = 0.0;
  size_t n_pos_ = 0, n_vel_ = 0;
  size_t target_scans_ = 0, paired_scans_ = 0;
};

// The result as one JSON object (keys as documented in the README); non-finite
// numbers are written as null.
nlohmann::ordered_json eval_result_value(const EvalResult& r, double ms_per_scan);
std::string eval_result_json(const EvalResult& r, double ms_per_scan);

}  // namespace pelorus::ipda

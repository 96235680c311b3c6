// Multi-target tracker made of single-target IPDA filters run in parallel
// (Kufoalor et al., Sec. II-A; Musicki, Evans & Stankovic 1994).
//
// Every track is an independent IPDA: NCV Kalman prediction over the actual
// scan interval, ellipsoidal gating, PDA mixture update and an existence
// probability driven by the likelihood ratio of the gated plots. A plot may
// fall in several gates and is then used by each of those tracks as if the
// others did not exist -- the paper's "parallel" approximation, which is exact
// when targets are separated. Close, similar tracks are merged instead
// (duplicates on one target are the usual failure of parallel IPDAs). Plots
// in no gate start preliminary tracks (single-point initiation with a
// maximum-speed velocity prior, Wilthil et al. 2018). Tracks are confirmed at
// existence >= P_C and deleted below P_T; every new track gets a new ID.
//
// The class is framework independent: the plugin (src/plugin) wraps it, and
// tests and tools drive it directly.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pelorus/ipda/clutter_map.hpp"
#include "pelorus/ipda/models.hpp"
#include "pelorus/ipda/params.hpp"

namespace pelorus::ipda {

// One radar plot in the NED frame of the tracker.
struct Plot {
  double north = 0.0, east = 0.0;                // m
  double sensor_north = 0.0, sensor_east = 0.0;  // antenna position, m
  double sigma_range = 0.0;                      // m (used if use_plot_sigmas)
  double sigma_bearing = 0.0;                    // rad (used if use_plot_sigmas)
  std::array<double, 4> cov_ne{};                // converted covariance [nn, ne, en, ee], m^2
};

struct Scan {
  int64_t stamp_ns = 0;
  std::vector<Plot> plots;
};

enum class TrackStatus { kPreliminary, kConfirmed, kTerminated };

struct TrackEstimate {
  uint64_t id = 0;
  TrackStatus status = TrackStatus::kPreliminary;
  Vec4 x = Vec4::Zero();  // (p_N, v_N, p_E, v_E)
  Mat4 P = Mat4::Identity();
  double existence = 0.0;
  double visibility = 1.0;             // P(visible | exists)
  double manoeuvre_probability = 0.0;  // IMM: P(manoeuvring mode); 0 with one model
  int64_t first_stamp_ns = 0;
  int64_t last_update_ns = 0;  // last scan whose plots explained the track
};

struct ScanResult {
  bool accepted = true;                   // false: the whole scan was rejected
  std::vector<std::string> rejections;    // one line per rejected scan/plot, with the reason
  std::vector<TrackEstimate> confirmed;   // ascending id
  std::vector<TrackEstimate> terminated;  // confirmed tracks that ended in this scan
  std::vector<TrackEstimate> preliminary;
  size_t plots_used = 0;  // valid plots
  size_t tracks_started = 0;
  size_t tracks_merged = 0;
  size_t tracks_reinitiated = 0;       // confirmed this scan with the ID of a lost track
  double detection_probability = 0.0;  // P_D used in this scan (the online estimate if on)
};

class Tracker {
 public:
  // Throws std::invalid_argument if the parameters fail validation.
  explicit Tracker(const TrackerParams& params);
  virtual ~Tracker() = default;

  // Processes one scan. Never throws for bad data: bad plots are dropped and
  // a scan whose time does not advance is rejected, each with a reason in
  // ScanResult::rejections; the tracker state stays usable.
  ScanResult process(const Scan& scan);

  const TrackerParams& params() const { return params_; }
  size_t track_count() const { return tracks_.size(); }
  uint64_t next_id() const { return next_id_; }
  // P_D the next scan will use: the parameter, or the online estimate.
  double detection_probability() const;

 protected:
  // The association step is the one place where trackers of this family differ
  // (plugins/jipda overrides it); prediction, gating, the existence chain,
  // initiation, merging, the clutter map and the online P_D are shared.
  // IMM (motion_model imm): mode 0 steady (process_noise), mode 1 manoeuvring.
  static constexpr int kModes = 2;
  struct Track {
    uint64_t id;
    bool confirmed = false;
    Vec4 x;  // with the IMM: the moment-matched mixture of the modes
    Mat4 P;
    // IMM only: per-mode state and mode probability (sum 1).
    std::array<Vec4, kModes> xm;
    std::array<Mat4, kModes> Pm;
    std::array<double, kModes> mu{};
    double p_visible;    // P(exists and visible)
    double p_invisible;  // P(exists and invisible)
    int64_t first_ns;
    int64_t last_update_ns;
    int64_t confirmed_ns = 0;
    int updates = 0;  // scans processed since initiation
    double existence() const { return p_visible + p_invisible; }
  };
  struct Gated {
    uint32_t plot;
    double ratio;  // P_D l_i / lambda_i (IMM: l_i mixed over the predicted mode probabilities)
    Vec2 nu;
    Mat2 S_inv;
    // IMM only: per mode, P_D l_{m,i} / lambda_i, innovation and S^-1.
    std::array<double, kModes> mode_ratio{};
    std::array<Vec2, kModes> mode_nu;
    std::array<Mat2, kModes> mode_S_inv;
  };

  // What the association step needs besides the tracks and their gates.
  struct ScanContext {
    double pd = 0.0;  // P_D of this scan
    double pg = 0.0;  // P_G
    int64_t now = 0;
    std::vector<double>* explained = nullptr;  // per plot: sum of beta (clutter map)
  };

  // Turns every track's gated plots (gated[i] belongs to tracks_[i], ascending
  // plot index, ratio = P_D l / lambda) into its posterior. Default: the
  // parallel IPDA, every track on its own gate.
  virtual void associate(std::vector<std::vector<Gated>>& gated, const ScanContext& ctx);
  // The single-target IPDA update of one track from its own gate.
  void ipda_update(Track& t, const std::vector<Gated>& gated, const ScanContext& ctx);
  // Applies a posterior: P(exists, visible), P(exists, invisible), P(exists,
  // detected in the gate) (online P_D statistic), and, if update_state, the PDA
  // mixture with weights conditional on existence (b0: no plot, b[k]: gated[k]).
  void apply_posterior(Track& t, const std::vector<Gated>& gated, double p_visible,
                       double p_invisible, double p_detected, bool update_state, double b0,
                       const std::vector<double>& b, const ScanContext& ctx);

  std::vector<Track> tracks_;

 private:
  Mat2 measurement_cov(const Vec2& at, const Plot& plot) const;
  Mat2 polar_cov(const Vec2& at, const Plot& plot, double sigma_r, double sigma_b) const;
  double clutter_at(const Plot& plot, int64_t stamp_ns) const;
  void predict(Track& t, double dt) const;
  // IMM mixing and per-mode prediction over dt; leaves t.x, t.P the moment-matched prediction.
  void imm_predict(Track& t, double dt) const;
  // IMM update of the modes from the association weights (conditional on existence).
  void imm_update(Track& t, const std::vector<Gated>& gated, double b0,
                  const std::vector<double>& b) const;
  bool imm_ = false;
  TrackEstimate estimate(const Track& t, TrackStatus status) const;

  TrackerParams params_;
  double sigma_bearing_rad_;
  double gamma_;
  double gamma_excl_;  // initiation-exclusion gate of confirmed tracks (0 = off)
  Mat24 H_;
  std::vector<double> weights_scratch_;
  uint64_t next_id_ = 1;
  bool have_time_ = false;
  int64_t last_ns_ = 0;
  std::unique_ptr<ClutterMap> map_;
  // Confirmed tracks deleted by P_T or coasting in the last reinit_window_s (state predicted,
  // existence unused); deleted_ns = scan of deletion.
  struct Lost {
    Track track;
    int64_t deleted_ns;
  };
  std::vector<Lost> lost_;
  // Index into lost_ of the lost track whose gate holds position z (with extra covariance R),
  // closest in Mahalanobis distance, or -1.
  int lost_gate(const Vec2& z, const Mat2& R) const;
  // Online P_D: forgotten sums over confirmed tracks of P(exists, detected in gate | data)
  // and P(exists, visible | data); their ratio is P_D P_G. Both start with the prior's
  // pseudo-counts.
  double pd_detected_ = 0.0;
  double pd_visible_ = 0.0;
};

}  // namespace pelorus::ipda

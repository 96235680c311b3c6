// Obstacle manager core (paper Section III-E), independent of the plugin framework.
//
// The collision-avoidance layer must not see the tracker's list directly: a track
// that was used for a while and then terminated must fade out instead of vanishing,
// and a short-lived (probably false) track must vanish at once. This class keeps
// its own obstacle list keyed by (source, id), smooths each source track with a
// nearly-constant-velocity Kalman filter whose measurement covariance is
// deliberately high, predicts open loop while the track is lost, and computes the
// track-loss factor l_i = T_s / t_lost^q_l of eq. (4).
//
// Frame: NED of the graph origin; north/east in metres, velocities in m/s,
// course clockwise from north in radians (atan2(v_east, v_north)).
// Time: int64 nanoseconds on the host clock; all durations below are seconds.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pelorus::obstacle_manager {

/// Where a measurement came from; part of the obstacle key so that a radar track id
/// and a ground-truth vessel id never collide.
enum class Source : uint32_t { kTrack = 1, kTruth = 2 };

struct Config {
  double t_min_track_s =
      15.0;  ///< t_min^track: a terminated track younger than this is dropped at once
  /// \bar t_lost: a lost obstacle is dropped after this long. 60 s, not the paper's 15 s:
  /// a track lost mid-avoidance must be kept long enough to finish the avoidance (with
  /// 15 s a 40 s radar loss of a head-on vessel ended in a 25 m near miss).
  double t_lost_max_s = 60.0;
  double sample_time_s = 5.0;  ///< T_s of eq. (4) (the SB-MPC period)
  double q_l = 1.0;            ///< exponent of eq. (4), >= 1
  double max_position_sigma_m =
      100.0;                       ///< drop a lost obstacle once sqrt(max(P_nn, P_ee)) exceeds this
  double default_length_m = 10.0;  ///< L_i when the source gives none (or use_source_length is off)
  bool use_source_length = true;   ///< take L_i from the track/truth length when > 0
  double default_width_m = 3.0;
  // Kalman filter. The measurement is the tracker's full [n, e, vn, ve] estimate; its
  // covariance is set high on purpose so the output stays close to, but smoother than,
  // the track (paper III-E).
  double meas_sigma_pos_m = 10.0;
  double meas_sigma_vel_mps = 0.5;
  double accel_sigma_mps2 = 0.05;  ///< white-acceleration process noise (NCV)
  double init_sigma_pos_m = 10.0;
  double init_sigma_vel_mps = 1.0;
  // Sanity limits for incoming data.
  double max_speed_mps = 40.0;    ///< faster measurements are rejected as corrupt
  double jump_gate_m = 200.0;     ///< position jump that means "id reused for another vessel"
  double jump_gate_sigmas = 6.0;  ///< ... or this many innovation sigmas, whichever is larger
  double max_range_m = 0.0;       ///< if > 0 and own position known: ignore farther measurements
};

/// One measurement of one vessel, as produced by a tracker or a simulator.
struct Measurement {
  Source source = Source::kTrack;
  uint64_t id = 0;
  double north_m = 0, east_m = 0, v_north_mps = 0, v_east_mps = 0;
  double length_m = 0;  ///< <= 0: unknown
  double width_m = 0;
  int64_t first_stamp_ns = 0;  ///< when the source track began (tracks); ignored for truth
  int64_t stamp_ns = 0;        ///< time of validity
  bool terminated = false;     ///< tracker says the track ended in this scan
};

/// The manager's view of one obstacle at a given time.
struct Obstacle {
  Source source = Source::kTrack;
  uint64_t id = 0;
  bool lost = false;
  double north_m = 0, east_m = 0, v_north_mps = 0, v_east_mps = 0;
  double speed_mps = 0, course_rad = 0;
  double sigma_speed_mps = 0, sigma_course_rad = 0;
  std::array<double, 16> cov{};  ///< 4x4 row-major over [n, e, vn, ve]
  double length_m = 0, width_m = 0;
  double age_s = 0;          ///< since the source track started
  double time_lost_s = 0;    ///< t_lost, 0 while tracked
  double loss_factor = 1.0;  ///< l_i of eq. (4)
};

enum class Severity { kInfo, kWarn };
/// Every rejected or sanitised datum and every drop decision is reported here, with
/// the reason, so nothing is lost silently.
using Logger = std::function<void(Severity, const std::string&)>;

/// l_i of eq. (4): 1 while t_lost < T_s, else T_s / t_lost^q_l.
double loss_factor(double t_lost_s, double sample_time_s, double q_l);

/// Speed and course with their 1-sigma values from a velocity and its 2x2 covariance
/// (first-order propagation). Course sigma is capped at pi for near-zero speed.
void speed_course(double vn, double ve, double p_nn, double p_ne, double p_ee, double* speed,
                  double* course, double* sigma_speed, double* sigma_course);

class ObstacleManager {
 public:
  /// Throws std::invalid_argument naming the field if the configuration is unusable.
  explicit ObstacleManager(Config cfg, Logger log = {});

  const Config& config() const { return cfg_; }

  /// One scan of a source (all tracks of one Tracks message, or all vessels of one
  /// GroundTruth message). `complete` means an obstacle of this source missing from
  /// the scan is treated as terminated (ground truth: vessel disappeared; tracks:
  /// the tracker stopped listing a confirmed track without a TERMINATED entry).
  /// Returns false (and logs) if the scan is rejected as a whole (time going backwards).
  bool update(Source source, int64_t stamp_ns, const std::vector<Measurement>& scan, bool complete);

  /// Own position for max_range_m gating (optional).
  void set_own_position(double north_m, double east_m);

  /// Predict every obstacle to `now_ns`, apply the drop rules, return the list sorted
  /// by (source, id) so that the output order never depends on arrival order.
  std::vector<Obstacle> obstacles(int64_t now_ns);

  size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    Source source;
    uint64_t id;
    std::array<double, 4> x{};  // [n, e, vn, ve]
    std::array<double, 16> P{};
    int64_t filter_ns = 0;  // time of x, P
    int64_t first_ns = 0;   // track start
    bool lost = false;
    int64_t lost_since_ns = 0;
    double length_m = 0, width_m = 0;
  };
  using Key = std::pair<uint32_t, uint64_t>;

  void predict(Entry& e, int64_t to_ns) const;
  void correct(Entry& e, const Measurement& m) const;
  void start(Entry& e, const Measurement& m) const;
  void terminate(Entry& e, int64_t at_ns, const char* why);
  bool sane(const Measurement& m, std::string* why) const;
  void warn(const std::string& s) const;
  void info(const std::string& s) const;

  Config cfg_;
  Logger log_;
  std::map<Key, Entry> entries_;
  std::map<uint32_t, int64_t> last_scan_ns_;
  bool have_own_ = false;
  double own_n_ = 0, own_e_ = 0;
};

}  // namespace pelorus::obstacle_manager

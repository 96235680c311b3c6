// Fast own-ship trajectory prediction for SB-MPC (paper Section III-A): for one
// control behaviour (course offset chi_m, speed factor u_m) it simulates the
// vessel model + the Autopilot + LOS guidance with chi_c = chi_d + chi_m and
// u_c = u_d u_m over the horizon and writes samples at a fixed output interval
// into a caller-provided buffer. No heap allocation per call; the guidance and
// autopilot are copied by value (cheap) so the caller's objects stay untouched.
//
// SB-MPC evaluates 13 x 3 = 39 behaviours every decision over 300 s; see
// libs/marine/README.md for the measured cost (bench_marine).
#pragma once

#include <cstddef>
#include <span>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/vessel_model.hpp"

namespace pelorus::marine {

/// One predicted sample. Frames: NED, angles clockwise from north.
struct PredictionSample {
  double t = 0.0;        ///< [s] since the prediction start (first sample t = 0)
  double north = 0.0;    ///< [m]
  double east = 0.0;     ///< [m]
  double heading = 0.0;  ///< psi [rad]
  double course = 0.0;   ///< chi over ground [rad]
  double speed = 0.0;    ///< U over ground [m/s]
  double v_north = 0.0;  ///< [m/s]
  double v_east = 0.0;   ///< [m/s]
};

/// Steady-state fast path of the predictor (off by default). Once the closed loop
/// has converged to the equilibrium of a constant command — straight line at the
/// commanded course (course hold) or parallel to the LOS leg at the cross-track
/// offset the course offset settles at — the state is put exactly at that equilibrium
/// (yaw rate 0, sway 0, surge = commanded speed or the steady speed at full thrust,
/// heading = steady course, crab filter 0) and advanced analytically along the line,
/// one guidance step at a time, until the guidance reference changes (next LOS leg,
/// end of the path) or the horizon ends; then the integration resumes from there.
/// The neglected remainder of the transient is bounded by the tolerances below
/// (README: position error bound and the test that checks it). Used only without
/// ocean current and with zero_order_hold off; otherwise ignored.
struct SteadyStateConfig {
  bool enabled = false;
  double surge_mps = 0.01;       ///< |u - u_eq|
  double sway_mps = 0.05;        ///< |v| (equilibrium sway is 0 without current)
  double crab_mps = 0.05;        ///< |u beta_f|: crab-filter residual as a lateral speed
  double yaw_rate_radps = 2e-3;  ///< |r|
  double heading_rad = 5e-3;     ///< |psi - steady course|
  double cross_track_m = 0.5;    ///< LOS: |e - lookahead tan(chi_m)|
  /// LOS quasi-steady phase (needs `enabled`): once surge, sway, yaw rate and the crab
  /// filter have settled on the present command but the cross-track error is still
  /// converging to its offset line (time constant lookahead / (U cos^2 chi_m), 30-120 s),
  /// the fast states are put at their equilibrium (u = u_eq, v = r = 0, crab 0) and the
  /// heading follows the guidance command chi_d + chi_m kinematically, one guidance step
  /// at a time (the command is held over the step as in the integration), until the leg
  /// changes, the path ends or the offset line is reached (then the steady path above).
  /// Entry: |u - u_eq| <= `surge_mps` and the tolerances below.
  bool quasi_steady = false;
  double quasi_yaw_rate_radps = 0.01;  ///< |r - rate of the command along the path|
  double quasi_course_rad = 0.05;      ///< |course over ground - chi_c|
  double quasi_sway_mps = 0.5;         ///< |v| (residual sway of the crab compensation)
};

struct PredictionConfig {
  double dt = 0.5;               ///< [s] integration step (and guidance update interval)
  double horizon = 300.0;        ///< [s] T
  double output_interval = 5.0;  ///< [s] sample spacing (rounded to a multiple of dt)
  Current current{};             ///< ocean current assumed over the horizon
  /// false (default): the autopilot law is evaluated at every RK4 stage, i.e. the
  /// continuous-time closed loop is integrated. This stays stable and accurate at
  /// dt = 0.5 s, where holding the PD output over 0.5 s would make the heading loop
  /// chatter (its discrete-time pole leaves the unit circle for dt >~ 0.35 s with
  /// the reference gains). The step is further split automatically so that
  /// dt * max(kp_psi kd_psi, sqrt(kp_psi), kp_u) <= 2.5 (RK4 stability).
  /// true: the force is computed once per dt and held, exactly like autopilot_pd +
  /// sim at that rate (use dt <= 0.2 s).
  bool zero_order_hold = false;
  SteadyStateConfig steady{};  ///< steady-state fast path (off by default)
};

/// Number of samples a prediction with this config writes (t = 0 .. horizon).
std::size_t prediction_sample_count(const PredictionConfig& cfg);

/// Predicts with LOS guidance. Writes min(out.size(), prediction_sample_count(cfg))
/// samples and returns how many. `guidance` supplies the waypoints and its current
/// leg state; `autopilot` its gains and integrator state (both copied).
std::size_t predict_own_ship(const VesselModel& model, const Autopilot& autopilot,
                             const VesselState& initial, const LosGuidance& guidance,
                             double course_offset_rad, double speed_factor,
                             const PredictionConfig& cfg, std::span<PredictionSample> out);

/// Same with a constant desired course/speed (no waypoints: course-hold mode).
std::size_t predict_own_ship_course_hold(const VesselModel& model, const Autopilot& autopilot,
                                         const VesselState& initial, double course_d,
                                         double speed_d, double course_offset_rad,
                                         double speed_factor, const PredictionConfig& cfg,
                                         std::span<PredictionSample> out);

/// Convenience bundle of model + autopilot + config.
class OwnShipPredictor {
 public:
  OwnShipPredictor() = default;
  OwnShipPredictor(const VesselModel& model, const Autopilot& autopilot,
                   const PredictionConfig& cfg)
      : model_(model), autopilot_(autopilot), cfg_(cfg) {}
  explicit OwnShipPredictor(const VesselParams& params, const PredictionConfig& cfg = {})
      : model_(params), autopilot_(params), cfg_(cfg) {}

  std::size_t predict(const VesselState& initial, const LosGuidance& guidance,
                      double course_offset_rad, double speed_factor,
                      std::span<PredictionSample> out) const {
    return predict_own_ship(model_, autopilot_, initial, guidance, course_offset_rad, speed_factor,
                            cfg_, out);
  }
  std::size_t sample_count() const { return prediction_sample_count(cfg_); }

  const VesselModel& model() const { return model_; }
  const Autopilot& autopilot() const { return autopilot_; }
  Autopilot& autopilot() { return autopilot_; }
  const PredictionConfig& config() const { return cfg_; }
  void set_config(const PredictionConfig& c) { cfg_ = c; }

 private:
  VesselModel model_;
  Autopilot autopilot_;
  PredictionConfig cfg_;
};

}  // namespace pelorus::marine

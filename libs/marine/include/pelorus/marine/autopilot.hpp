// The ONE course/speed autopilot of Pelorus: PD heading control with yaw-rate
// damping and crab-angle compensation, plus feedback-linearising speed control
// (paper Section III-A; law as in the reference implementation, see
// NTNU psbmpc, asv_ctrl_sb_mpc ship_model.cpp):
//
//   psi_c = chi_c - beta_f, beta = atan2(v, u), beta_f low-passed beta (course -> heading)
//   Fx    = [C(nu)nu + D(nu)nu]_x + kp_u m11 (u_c - u)     (+ ki_u m11 int(u_c - u))
//   N     = kp_psi m33 (wrap(psi_c - psi) - kd_psi r)      (+ ki_psi m33 int(e_psi))
//   rudder-lever vessels: Fy = N / lever; then saturate.
//
// Used by plugins/autopilot_pd and by SB-MPC's own-ship predictor, so the
// predicted and the sailed trajectories come from the same code. Value type,
// no heap: copy it freely (the copy carries its integrator state).
#pragma once

#include "pelorus/marine/vessel_model.hpp"
#include "pelorus/marine/vessel_params.hpp"

namespace pelorus::marine {

/// Internal signals of the last compute() call, for logging/diagnostics.
struct AutopilotDiagnostics {
  double heading_cmd = 0.0;    ///< psi_c [rad]
  double crab_angle = 0.0;     ///< beta used [rad]
  double heading_error = 0.0;  ///< wrap(psi_c - psi) [rad]
  double speed_error = 0.0;    ///< u_c - u [m/s]
  bool surge_saturated = false;
  bool yaw_saturated = false;
  double unsaturated_surge_n = 0.0;  ///< law output before saturation
  double unsaturated_yaw_nm = 0.0;
};

class Autopilot {
 public:
  Autopilot() = default;
  Autopilot(const VesselModel& model, const AutopilotGains& gains);
  /// Uses the gains stored with the vessel parameters.
  explicit Autopilot(const VesselParams& params);

  /// Force for commanded course chi_c [rad] and surge speed u_c [m/s]. dt [s] is
  /// the time since the previous call, used only by the integrators (dt <= 0:
  /// integrators frozen). The output is already saturated to the vessel limits.
  Tau compute(const VesselState& s, double course_cmd, double speed_cmd, double dt = 0.0);

  /// Same with a heading command (no crab-angle compensation).
  Tau compute_heading(const VesselState& s, double heading_cmd, double speed_cmd, double dt = 0.0);

  /// Clears the integrators and the crab-angle filter.
  void reset();

  // --- Building blocks of compute(), for integrators that evaluate the law at
  // --- several points of a step (the SB-MPC predictor's RK4 stages).

  /// Updates the low-passed crab angle with the measured state and returns it
  /// (0 when crab compensation is off). compute() calls this first.
  double update_crab(const VesselState& s, double dt);
  /// Current low-passed crab angle beta_f [rad].
  double crab() const { return gains_.crab_compensation ? beta_f_ : 0.0; }
  /// Sets the crab filter state (the predictor's steady-state path puts it at its
  /// equilibrium before resuming the integration).
  void set_crab(double beta_f) {
    beta_f_ = beta_f;
    have_beta_ = true;
  }
  /// The control law itself for a heading command, using the present integrator
  /// values; changes nothing. Output saturated. `diag` (optional) gets the signals.
  Tau force(const VesselState& s, double heading_cmd, double speed_cmd,
            AutopilotDiagnostics* diag = nullptr) const;
  /// force() with cd = model().coriolis_damping(s.u, s.v, s.r) supplied (same result).
  Tau force_cd(const VesselState& s, double heading_cmd, double speed_cmd, const Tau& cd,
               AutopilotDiagnostics* diag = nullptr) const;
  /// Advances the integrators (with anti-windup) from the signals of force().
  void update_integrators(const AutopilotDiagnostics& d, double dt);

  const AutopilotGains& gains() const { return gains_; }
  void set_gains(const AutopilotGains& g) { gains_ = g; }
  const VesselModel& model() const { return model_; }
  const AutopilotDiagnostics& diagnostics() const { return diag_; }

 private:
  VesselModel model_;
  AutopilotGains gains_;
  double int_u_ = 0.0, int_psi_ = 0.0;
  double beta_f_ = 0.0;  // low-passed crab angle
  bool have_beta_ = false;
  AutopilotDiagnostics diag_;
};

/// Crab (drift) angle beta = atan2(v, u) as the autopilot uses it: 0 below
/// min_speed, clamped to +-max_abs.
double crab_angle(const VesselState& s, double min_speed, double max_abs);

}  // namespace pelorus::marine

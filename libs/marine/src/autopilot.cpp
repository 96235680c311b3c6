// PD course autopilot + feedback-linearising speed control (see autopilot.hpp).
#include "pelorus/marine/autopilot.hpp"

#include <algorithm>
#include <cmath>

#include "pelorus/marine/angles.hpp"

namespace pelorus::marine {

double crab_angle(const VesselState& s, double min_speed, double max_abs) {
  if (s.u * s.u + s.v * s.v < min_speed * min_speed) return 0.0;
  // Only meaningful while making headway; going astern atan2 would flip by pi.
  if (s.u <= 0.0) return 0.0;
  return std::clamp(std::atan2(s.v, s.u), -max_abs, max_abs);
}

Autopilot::Autopilot(const VesselModel& model, const AutopilotGains& gains)
    : model_(model), gains_(gains) {}

Autopilot::Autopilot(const VesselParams& params) : model_(params), gains_(params.autopilot) {}

void Autopilot::reset() {
  int_u_ = 0.0;
  int_psi_ = 0.0;
  beta_f_ = 0.0;
  have_beta_ = false;
}

double Autopilot::update_crab(const VesselState& s, double dt) {
  if (!gains_.crab_compensation) return 0.0;
  const double raw = crab_angle(s, gains_.crab_min_speed_mps, gains_.crab_max_rad);
  if (!have_beta_ || gains_.crab_filter_time_s <= 0.0) {
    beta_f_ = raw;
    have_beta_ = true;
  } else if (dt > 0.0 && !(gains_.crab_freeze_yaw_rate_radps > 0.0 &&
                           std::abs(s.r) >= gains_.crab_freeze_yaw_rate_radps)) {
    // Frozen while turning: the sway transient of a turn is not a crab to be
    // compensated (it decays by itself), and learning it causes overshoot.
    // Backward-Euler form of the first-order filter: stable for any dt.
    beta_f_ += (raw - beta_f_) * dt / (gains_.crab_filter_time_s + dt);
  }
  return beta_f_;
}

Tau Autopilot::force(const VesselState& s, double heading_cmd, double speed_cmd,
                     AutopilotDiagnostics* diag) const {
  // Feedback linearisation: cancel the modelled Coriolis + damping so the speed
  // error obeys u_dot = -kp_u e_u (first order, no steady-state error).
  return force_cd(s, heading_cmd, speed_cmd, model_.coriolis_damping(s.u, s.v, s.r), diag);
}

Tau Autopilot::force_cd(const VesselState& s, double heading_cmd, double speed_cmd, const Tau& cd,
                        AutopilotDiagnostics* diag) const {
  const AutopilotGains& g = gains_;
  const double e_u = speed_cmd - s.u;
  const double e_psi = angle_diff(heading_cmd, s.heading);
  const double fx = cd.surge_n + model_.m11() * (g.kp_u * e_u + g.ki_u * int_u_);
  // Clamping the error (not the output) bounds the commanded turn rate to
  // yaw_rate_max while leaving the small-error linear PD law untouched.
  double e_p = e_psi;
  if (g.yaw_rate_max_radps > 0.0 && g.kd_psi > 0.0) {
    const double lim = g.kd_psi * g.yaw_rate_max_radps;
    e_p = std::clamp(e_psi, -lim, lim);
  }
  const double n = model_.m33() * (g.kp_psi * (e_p - g.kd_psi * s.r) + g.ki_psi * int_psi_);

  Tau cmd;
  cmd.surge_n = fx;
  if (model_.yaw_actuation() == YawActuation::kRudderLever) {
    cmd.sway_n = n / model_.rudder_lever();
    cmd.yaw_nm = n;
  } else {
    cmd.sway_n = 0.0;
    cmd.yaw_nm = n;
  }
  const Tau out = model_.saturate(cmd);
  if (diag) {
    diag->heading_cmd = wrap_to_pi(heading_cmd);
    diag->heading_error = e_psi;
    diag->speed_error = e_u;
    diag->surge_saturated = out.surge_n != fx;
    diag->yaw_saturated = std::abs(out.yaw_nm - n) > 1e-9 * (1.0 + std::abs(n));
    diag->unsaturated_surge_n = fx;
    diag->unsaturated_yaw_nm = n;
  }
  return out;
}

void Autopilot::update_integrators(const AutopilotDiagnostics& d, double dt) {
  const AutopilotGains& g = gains_;
  if (!(dt > 0.0)) return;
  // Anti-windup: conditional integration, frozen while the actuator is saturated
  // in the direction the error pushes, plus a hard clamp.
  const bool push_x = d.unsaturated_surge_n > 0.0 ? d.speed_error > 0.0 : d.speed_error < 0.0;
  if (g.ki_u > 0.0 && !(d.surge_saturated && push_x))
    int_u_ = std::clamp(int_u_ + d.speed_error * dt, -g.integral_limit_u, g.integral_limit_u);
  const bool push_n = d.unsaturated_yaw_nm > 0.0 ? d.heading_error > 0.0 : d.heading_error < 0.0;
  if (g.ki_psi > 0.0 && !(d.yaw_saturated && push_n))
    int_psi_ =
        std::clamp(int_psi_ + d.heading_error * dt, -g.integral_limit_psi, g.integral_limit_psi);
}

Tau Autopilot::compute(const VesselState& s, double course_cmd, double speed_cmd, double dt) {
  const double beta = update_crab(s, dt);
  const Tau t = compute_heading(s, course_cmd - beta, speed_cmd, dt);
  diag_.crab_angle = beta;
  return t;
}

Tau Autopilot::compute_heading(const VesselState& s, double heading_cmd, double speed_cmd,
                               double dt) {
  AutopilotDiagnostics d;
  const Tau out = force(s, heading_cmd, speed_cmd, &d);
  update_integrators(d, dt);
  diag_ = d;
  return out;
}

}  // namespace pelorus::marine

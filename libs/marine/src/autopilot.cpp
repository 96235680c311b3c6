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
}

Tau Autopilot::compute(const VesselState& s, double course_cmd, double speed_cmd, double dt) {
  const double beta = gains_.crab_compensation
                          ? crab_angle(s, gains_.crab_min_speed_mps, gains_.crab_max_rad)
                          : 0.0;
  const Tau t = compute_heading(s, course_cmd - beta, speed_cmd, dt);
  diag_.crab_angle = beta;
  return t;
}

Tau Autopilot::compute_heading(const VesselState& s, double heading_cmd, double speed_cmd,
                               double dt) {
  const AutopilotGains& g = gains_;
  const double psi_c = wrap_to_pi(heading_cmd);
  const double e_u = speed_cmd - s.u;
  const double e_psi = angle_diff(psi_c, s.heading);

  // Feedback linearisation: cancel the modelled Coriolis + damping so the speed
  // error obeys u_dot = -kp_u e_u (first order, no steady-state error).
  const Tau cd = model_.coriolis_damping(s.u, s.v, s.r);
  const double fx = cd.surge_n + model_.m11() * (g.kp_u * e_u + g.ki_u * int_u_);
  const double n = model_.m33() * (g.kp_psi * (e_psi - g.kd_psi * s.r) + g.ki_psi * int_psi_);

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
  const bool sat_x = out.surge_n != fx;
  const bool sat_n = std::abs(out.yaw_nm - n) > 1e-9 * (1.0 + std::abs(n));

  // Anti-windup: conditional integration, frozen while the actuator is saturated
  // in the direction the error pushes, plus a hard clamp.
  if (dt > 0.0) {
    if (g.ki_u > 0.0 && !(sat_x && (fx > out.surge_n) == (e_u > 0.0)))
      int_u_ = std::clamp(int_u_ + e_u * dt, -g.integral_limit_u, g.integral_limit_u);
    if (g.ki_psi > 0.0 && !(sat_n && (n > out.yaw_nm) == (e_psi > 0.0)))
      int_psi_ = std::clamp(int_psi_ + e_psi * dt, -g.integral_limit_psi, g.integral_limit_psi);
  }
  diag_.heading_cmd = psi_c;
  diag_.crab_angle = 0.0;
  diag_.heading_error = e_psi;
  diag_.speed_error = e_u;
  diag_.surge_saturated = sat_x;
  diag_.yaw_saturated = sat_n;
  return out;
}

}  // namespace pelorus::marine

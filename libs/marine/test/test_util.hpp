// Shared helpers for the marine tests: vessel files and a closed-loop runner.
#pragma once

#include <string>

#include "pelorus/marine/marine.hpp"

namespace pelorus::marine::test {

inline std::string vessel_file(const std::string& name) {
  return std::string(PELORUS_SOURCE_DIR) + "/configs/vessels/" + name + ".yaml";
}

/// Result of a course/speed step run with autopilot + model at the plugin rate.
struct StepResult {
  double overshoot = 0.0;     ///< [rad] max course excursion beyond the target
  double settle_time = -1.0;  ///< [s] after the step, last entry into +-band (-1: never)
  double final_error = 0.0;   ///< [rad] course error at the end
  double final_speed_error = 0.0;
  double max_abs_surge_force = 0.0, max_abs_sway_force = 0.0, max_abs_yaw_moment = 0.0;
};

/// Sails `pre` seconds on course chi0 at speed u, then steps to chi1 for `post` s.
inline StepResult course_step(const VesselParams& p, double chi0, double chi1, double u, double pre,
                              double post, double band, double dt = 0.1, Current cur = {}) {
  const VesselModel m(p);
  Autopilot ap(m, p.autopilot);
  VesselState s;
  s.heading = chi0;
  s.u = u;
  StepResult res;
  const double sign = angle_diff(chi1, chi0) >= 0.0 ? 1.0 : -1.0;
  const int n_pre = static_cast<int>(pre / dt), n_post = static_cast<int>(post / dt);
  for (int i = 0; i < n_pre + n_post; ++i) {
    const bool after = i >= n_pre;
    const double chi_c = after ? chi1 : chi0;
    const Tau tau = ap.compute(s, chi_c, u, dt);
    res.max_abs_surge_force = std::max(res.max_abs_surge_force, std::abs(tau.surge_n));
    res.max_abs_sway_force = std::max(res.max_abs_sway_force, std::abs(tau.sway_n));
    res.max_abs_yaw_moment = std::max(res.max_abs_yaw_moment, std::abs(tau.yaw_nm));
    m.step(s, tau, dt, cur);
    if (!after) continue;
    const double e = angle_diff(ground_velocity(s).course, chi1);
    res.overshoot = std::max(res.overshoot, sign * e);
    if (std::abs(e) > band)
      res.settle_time = -1.0;
    else if (res.settle_time < 0.0)
      res.settle_time = (i + 1 - n_pre) * dt;
    res.final_error = e;
    res.final_speed_error = s.u - u;
  }
  return res;
}

}  // namespace pelorus::marine::test

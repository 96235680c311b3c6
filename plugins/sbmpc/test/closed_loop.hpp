// Test harness: the own ship (libs/marine model + autopilot) sailing under SB-MPC
// commands in course-hold guidance, with constant-velocity (or scripted) obstacles.
// Frame NED. Used by the decision-level tests; not a simulator plugin.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/vessel_model.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace pelorus::sbmpc::test {

struct Target {
  uint64_t id = 1;
  double n = 0, e = 0, speed = 0, course = 0, length = 10;
  double age0 = 1e6;  // age at t = 0
};

struct RunResult {
  double min_dist = std::numeric_limits<double>::infinity();
  double t_first_manoeuvre = -1;  // first decision with a non-nominal behaviour
  double first_offset = 0;        // its course offset
  double first_speed_factor = 1;
  double max_abs_offset = 0;
  double min_speed_factor = 1;
  bool side_flip = false;       // both port and starboard offsets used
  std::vector<double> offsets;  // per decision
  std::vector<double> speed_factors;
  // Own position when crossing each target's track line, and the target's along-track
  // position then (>0: own passed ahead of the target, <0: astern).
  double cross_along = std::numeric_limits<double>::quiet_NaN();
  double final_n = 0, final_e = 0;  // own position at the end
  std::vector<Target> final_targets;
};

inline RunResult run_closed_loop(
    Sbmpc& mpc, std::vector<Target> targets, double duration_s, double own_speed = 5.0,
    double own_course = 0.0,
    const std::function<void(double, std::vector<Target>&)>& script = nullptr) {
  const auto vp = marine::telemetron_params();
  marine::VesselModel model(vp);
  marine::Autopilot ap(vp);
  marine::VesselState s;
  s.heading = own_course;
  s.u = own_speed;
  RunResult r;
  double chi_m = 0, u_m = 1;
  const double dt = 0.1;
  const double ts = mpc.params().sample_time_s;
  const int per = int(std::lround(ts / dt));
  bool used_sb = false, used_port = false;
  double prev_side = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i * dt <= duration_s; ++i) {
    const double t = i * dt;
    if (script) script(t, targets);
    if (i % per == 0) {
      DecisionInput in;
      in.own = s;
      in.hold = {own_course, own_speed};
      for (const Target& tg : targets) {
        ObstacleInput o;
        o.id = tg.id;
        o.north_m = tg.n;
        o.east_m = tg.e;
        o.speed_mps = tg.speed;
        o.course_rad = tg.course;
        o.length_m = tg.length;
        o.sigma_speed_mps = 0.1;
        o.sigma_course_rad = 0.02;
        o.age_s = tg.age0 + t;
        in.obstacles.push_back(o);
      }
      const Decision& d = mpc.decide(in);
      chi_m = d.course_offset_rad;
      u_m = d.speed_factor;
      r.offsets.push_back(chi_m);
      r.speed_factors.push_back(u_m);
      if ((chi_m != 0 || u_m != 1) && r.t_first_manoeuvre < 0) {
        r.t_first_manoeuvre = t;
        r.first_offset = chi_m;
        r.first_speed_factor = u_m;
      }
      used_sb |= chi_m > 0;
      used_port |= chi_m < 0;
      r.max_abs_offset = std::max(r.max_abs_offset, std::abs(chi_m));
      r.min_speed_factor = std::min(r.min_speed_factor, u_m);
    }
    const marine::Tau tau = ap.compute(s, own_course + chi_m, own_speed * u_m, dt);
    model.step(s, tau, dt);
    for (Target& tg : targets) {
      tg.n += tg.speed * std::cos(tg.course) * dt;
      tg.e += tg.speed * std::sin(tg.course) * dt;
      const double d = std::hypot(tg.n - s.north, tg.e - s.east) - 0.5 * tg.length;
      r.min_dist = std::min(r.min_dist, d);
    }
    if (!targets.empty()) {
      // Which side of target 0's track line is the own ship on (cross product sign)?
      const Target& tg = targets[0];
      const double dn = s.north - tg.n, de = s.east - tg.e;
      const double side = std::cos(tg.course) * de - std::sin(tg.course) * dn;
      if (!std::isnan(prev_side) && (side > 0) != (prev_side > 0) && std::isnan(r.cross_along))
        r.cross_along = std::cos(tg.course) * dn + std::sin(tg.course) * de;
      prev_side = side;
    }
  }
  r.side_flip = used_sb && used_port;
  r.final_n = s.north;
  r.final_e = s.east;
  r.final_targets = targets;
  return r;
}

}  // namespace pelorus::sbmpc::test

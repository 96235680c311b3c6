// Vessel states and straight-line trajectories the eval tests build their
// recordings from, so that every metric is checked on the same kinematics
// (course and speed give the velocity; heading is the course).
#pragma once

#include <cmath>
#include <utility>

#include "pelorus/eval/metrics.hpp"

namespace pelorus::eval::test {

inline VesselState at(double n, double e, double course, double speed) {
  VesselState s;
  s.north_m = n;
  s.east_m = e;
  s.heading_rad = s.course_rad = course;
  s.speed_mps = speed;
  s.v_north_mps = speed * std::cos(course);
  s.v_east_mps = speed * std::sin(course);
  return s;
}

// A vessel at constant course and speed from (n0, e0), sampled every dt from t = 0 to t_end.
inline Trajectory straight_line(VesselInfo info, double n0, double e0, double course, double speed,
                                double t_end, double dt) {
  Trajectory tr;
  tr.info = std::move(info);
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    tr.t_s.push_back(t);
    tr.states.push_back(
        at(n0 + speed * std::cos(course) * t, e0 + speed * std::sin(course) * t, course, speed));
  }
  return tr;
}

}  // namespace pelorus::eval::test

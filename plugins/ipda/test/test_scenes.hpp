// The plots, scans and tracker parameters the IPDA and JIPDA unit tests build
// their scenes from: one radar noise model (polar sigmas turned into a NED
// covariance at the plot), so that both trackers are tested on the same input.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "pelorus/ipda/tracker.hpp"

namespace pelorus::ipda::test {

constexpr int64_t kSec = 1000000000LL;

// Tracker parameters of the unit tests, with the radar noise the plots have.
inline TrackerParams base_params(double sigma_range_m, double sigma_bearing_deg) {
  TrackerParams p;
  p.sigma_range_m = sigma_range_m;
  p.sigma_bearing_deg = sigma_bearing_deg;
  p.detection_probability = 0.9;
  p.clutter_density = 1e-6;
  p.initial_existence = 0.2;
  p.max_speed_mps = 10.0;
  return p;
}

// A plot at (n, e) seen from an antenna at (sensor_n, sensor_e).
inline Plot plot_at(double n, double e, double sigma_range_m, double sigma_bearing_deg,
                    double sensor_n = 0.0, double sensor_e = 0.0) {
  Plot p{.north = n,
         .east = e,
         .sensor_north = sensor_n,
         .sensor_east = sensor_e,
         .sigma_range = sigma_range_m,
         .sigma_bearing = sigma_bearing_deg * std::numbers::pi / 180.0};
  const Mat2 R =
      polar_to_ned_covariance_at(n - sensor_n, e - sensor_e, p.sigma_range, p.sigma_bearing);
  p.cov_ne = {R(0, 0), R(0, 1), R(1, 0), R(1, 1)};
  return p;
}

inline Scan scan_at(double t_s, std::vector<Plot> plots) {
  Scan s;
  s.stamp_ns = static_cast<int64_t>(std::llround(t_s * kSec));
  s.plots = std::move(plots);
  return s;
}

}  // namespace pelorus::ipda::test

// Small planar geometry shared by the simulator and the plot extractor (NED, metres, radians).
//
// Land is given as simple polygons in the graph's NED frame; both the simulator (to paint land
// echoes) and the extractor (to mask them) need point-in-polygon and ray/polygon intersection.
// Scenario files describe land as YAML (see README, "Land polygons"); parsing lives in the
// plugin, these types stay dependency-free.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

namespace pelorus::radar_simrad {

struct PointNE {
  double n = 0, e = 0;
};

struct Polygon {
  std::vector<PointNE> pts;  // closed implicitly, either orientation
  double min_n = 0, max_n = 0, min_e = 0, max_e = 0;
  void update_bounds();
  bool contains(double n, double e) const;
  // Distance from (n, e) to the nearest edge (m); used to widen land masks by a margin.
  double distance_to_edge(double n, double e) const;
  // Ray from (n0,e0) along bearing b (clockwise from north): sorted distances where it crosses
  // an edge, appended to `out`.
  void ray_crossings(double n0, double e0, double b, std::vector<double>& out) const;
};

// Own-ship (antenna) pose at a given time.
struct Pose {
  double north_m = 0, east_m = 0, heading_rad = 0;
};

inline double wrap_pi(double a) {
  a = std::fmod(a + std::numbers::pi, 2 * std::numbers::pi);
  if (a < 0) a += 2 * std::numbers::pi;
  return a - std::numbers::pi;
}
inline double wrap_2pi(double a) {
  a = std::fmod(a, 2 * std::numbers::pi);
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

// Converted measurement covariance of tracking-radar.md 1.3: R = J diag(sr^2, st^2) J^T,
// J = d(n,e)/d(r,theta); out = [nn, ne, en, ee]. `floor_m2` is added to the diagonal.
void polar_to_ne_cov(double r, double theta, double sigma_r, double sigma_theta, double floor_m2,
                     double out[4]);

}  // namespace pelorus::radar_simrad

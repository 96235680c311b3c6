// Small planar geometry shared by the simulator and the plot extractor (NED, metres, radians).
//
// Land is given as simple polygons in the graph's NED frame; both the simulator (to paint land
// echoes) and the extractor (to mask them) need point-in-polygon and ray/polygon intersection.
// Scenario files describe land as YAML (see README, "Land polygons"); parsing lives in the
// plugin, these types stay dependency-free.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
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

// Land as a raster in the graph frame, for charts with thousands of vertices (a real coastline):
// per-cell lookups instead of per-edge loops. Built once; `inside` answers the even-odd test at
// the cell centre, `near` is inside or within `margin_m` of an edge. Lookups are exact up to half
// a cell diagonal. Everything outside the raster's box (the land's box grown by the margin) is
// water.
class LandRaster {
 public:
  // Returns false (and stays empty) if there is no land. The cell grows beyond `cell_m` if the
  // raster would exceed `max_cells`.
  bool build(const std::vector<Polygon>& land, double margin_m, double cell_m,
             size_t max_cells = size_t(1) << 25);
  bool empty() const { return w_ == 0; }
  bool inside(double n, double e) const { return at(n, e) & 1; }
  bool near(double n, double e) const { return at(n, e) & 3; }
  double cell_m() const { return cell_; }

 private:
  uint8_t at(double n, double e) const {
    const double fr = (n - n0_) / cell_, fc = (e - e0_) / cell_;
    if (!(fr >= 0 && fc >= 0 && fr < double(h_) && fc < double(w_))) return 0;
    return bits_[size_t(fr) * w_ + size_t(fc)];
  }
  double n0_ = 0, e0_ = 0, cell_ = 1;
  size_t w_ = 0, h_ = 0;
  std::vector<uint8_t> bits_;  // bit 0: inside, bit 1: within the margin of an edge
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

#include "pelorus/radar_simrad/geometry.hpp"

#include <algorithm>

namespace pelorus::radar_simrad {

void Polygon::update_bounds() {
  if (pts.empty()) return;
  min_n = max_n = pts[0].n;
  min_e = max_e = pts[0].e;
  for (const auto& p : pts) {
    min_n = std::min(min_n, p.n), max_n = std::max(max_n, p.n);
    min_e = std::min(min_e, p.e), max_e = std::max(max_e, p.e);
  }
}

bool Polygon::contains(double n, double e) const {
  if (pts.size() < 3 || n < min_n || n > max_n || e < min_e || e > max_e) return false;
  bool in = false;
  for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    const PointNE &a = pts[i], &b = pts[j];
    if ((a.e > e) != (b.e > e) && n < (b.n - a.n) * (e - a.e) / (b.e - a.e) + a.n) in = !in;
  }
  return in;
}

double Polygon::distance_to_edge(double n, double e) const {
  double best = 1e300;
  for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    const double an = pts[j].n, ae = pts[j].e, bn = pts[i].n - an, be = pts[i].e - ae;
    const double len2 = bn * bn + be * be;
    const double t = len2 > 0 ? std::clamp(((n - an) * bn + (e - ae) * be) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(n - an - t * bn, e - ae - t * be));
  }
  return best;
}

void Polygon::ray_crossings(double n0, double e0, double b, std::vector<double>& out) const {
  if (pts.size() < 3) return;
  const double dn = std::cos(b), de = std::sin(b);
  for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    const double an = pts[j].n - n0, ae = pts[j].e - e0;
    const double sn = pts[i].n - pts[j].n, se = pts[i].e - pts[j].e;
    const double den = dn * se - de * sn;  // cross(d, s)
    if (std::abs(den) < 1e-12) continue;
    const double t = (an * se - ae * sn) / den;  // distance along the ray
    const double u = (an * de - ae * dn) / den;  // fraction along the edge
    if (t > 0 && u >= 0 && u < 1) out.push_back(t);
  }
}

bool LandRaster::build(const std::vector<Polygon>& land, double margin_m, double cell_m,
                       size_t max_cells) {
  w_ = h_ = 0;
  bits_.clear();
  double n0 = 1e300, n1 = -1e300, e0 = 1e300, e1 = -1e300;
  for (const auto& p : land)
    for (const auto& q : p.pts)
      n0 = std::min(n0, q.n), n1 = std::max(n1, q.n), e0 = std::min(e0, q.e),
      e1 = std::max(e1, q.e);
  if (!(n1 >= n0 && e1 >= e0)) return false;
  margin_m = std::max(0.0, margin_m);
  const double pad = margin_m + 2 * cell_m;
  n0 -= pad, e0 -= pad, n1 += pad, e1 += pad;
  cell_ = std::max(cell_m, 1e-3);
  while ((n1 - n0) / cell_ * ((e1 - e0) / cell_) > double(max_cells)) cell_ *= 1.5;
  n0_ = n0, e0_ = e0;
  h_ = size_t(std::ceil((n1 - n0) / cell_));
  w_ = size_t(std::ceil((e1 - e0) / cell_));
  bits_.assign(w_ * h_, 0);
  // Inside: even-odd scanline through each row's cell centres.
  std::vector<double> xs;
  for (size_t r = 0; r < h_; ++r) {
    const double n = n0_ + (double(r) + 0.5) * cell_;
    for (const auto& p : land) {
      if (p.pts.size() < 3 || n < p.min_n || n > p.max_n) continue;
      xs.clear();
      for (size_t i = 0, j = p.pts.size() - 1; i < p.pts.size(); j = i++) {
        const PointNE &a = p.pts[i], &b = p.pts[j];
        if ((a.n > n) != (b.n > n)) xs.push_back(a.e + (n - a.n) * (b.e - a.e) / (b.n - a.n));
      }
      std::sort(xs.begin(), xs.end());
      for (size_t k = 0; k + 1 < xs.size(); k += 2) {
        // Cells whose centre lies in [xs[k], xs[k+1]).
        const double c0 = std::ceil((xs[k] - e0_) / cell_ - 0.5);
        const double c1 = std::ceil((xs[k + 1] - e0_) / cell_ - 0.5);
        for (size_t c = size_t(std::max(0.0, c0)); c < size_t(std::clamp(c1, 0.0, double(w_))); ++c)
          bits_[r * w_ + c] ^= 1;  // xor: overlapping polygons follow the even-odd rule too
      }
    }
  }
  // Near: every cell centre within margin_m of an edge.
  if (margin_m > 0) {
    for (const auto& p : land) {
      for (size_t i = 0, j = p.pts.size() - 1; i < p.pts.size(); j = i++) {
        const PointNE &a = p.pts[j], &b = p.pts[i];
        const double bn = b.n - a.n, be = b.e - a.e, len2 = bn * bn + be * be;
        const long r0 = std::max(0L, long((std::min(a.n, b.n) - margin_m - n0_) / cell_) - 1);
        const long r1 =
            std::min(long(h_) - 1, long((std::max(a.n, b.n) + margin_m - n0_) / cell_) + 1);
        const long q0 = std::max(0L, long((std::min(a.e, b.e) - margin_m - e0_) / cell_) - 1);
        const long q1 =
            std::min(long(w_) - 1, long((std::max(a.e, b.e) + margin_m - e0_) / cell_) + 1);
        for (long r = r0; r <= r1; ++r) {
          const double n = n0_ + (double(r) + 0.5) * cell_;
          for (long c = q0; c <= q1; ++c) {
            const double e = e0_ + (double(c) + 0.5) * cell_;
            const double t =
                len2 > 0 ? std::clamp(((n - a.n) * bn + (e - a.e) * be) / len2, 0.0, 1.0) : 0.0;
            if (std::hypot(n - a.n - t * bn, e - a.e - t * be) <= margin_m)
              bits_[size_t(r) * w_ + size_t(c)] |= 2;
          }
        }
      }
    }
  }
  return true;
}

void polar_to_ne_cov(double r, double th, double sr, double st, double floor_m2, double out[4]) {
  const double c = std::cos(th), s = std::sin(th);
  const double a = sr * sr, b = r * r * st * st;
  out[0] = a * c * c + b * s * s + floor_m2;
  out[1] = (a - b) * s * c;
  out[2] = out[1];
  out[3] = a * s * s + b * c * c + floor_m2;
}

}  // namespace pelorus::radar_simrad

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

void polar_to_ne_cov(double r, double th, double sr, double st, double floor_m2, double out[4]) {
  const double c = std::cos(th), s = std::sin(th);
  const double a = sr * sr, b = r * r * st * st;
  out[0] = a * c * c + b * s * s + floor_m2;
  out[1] = (a - b) * s * c;
  out[2] = out[1];
  out[3] = a * s * s + b * c * c + floor_m2;
}

}  // namespace pelorus::radar_simrad

#include "pelorus/sbmpc/cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pelorus::sbmpc {

double collision_risk(const Params& p, double d, double t, double d_safe_i) {
  if (!(d <= d_safe_i)) return 0.0;
  const double dd = std::max(d, p.risk_dist_floor_m);
  const double tt = std::max(t, p.risk_time_floor_s);
  const double x = d_safe_i / dd;
  // q = 4, p = 1 (all published tunings) without std::pow.
  if (p.q == 4.0 && p.p == 1.0) {
    const double x2 = x * x;
    return x2 * x2 / tt;
  }
  return std::pow(x, p.q) / std::pow(tt, p.p);
}

IntervalCpa interval_cpa(double r0n, double r0e, double r1n, double r1e) {
  const double dn = r1n - r0n, de = r1e - r0e;
  const double l2 = dn * dn + de * de;
  double s = 0.0;
  if (l2 > 0) s = std::clamp(-(r0n * dn + r0e * de) / l2, 0.0, 1.0);
  const double mn = r0n + s * dn, me = r0e + s * de;
  return {s, std::sqrt(mn * mn + me * me)};
}

double effort_cost(const Params& p, double chi_m, double u_m, double chi_last, double u_last) {
  const double du = 1.0 - u_m;
  const double dpl = u_last - u_m;
  const double dchi = chi_m - chi_last;
  const double k_chi = chi_m > 0 ? p.k_chi_sb : p.k_chi_p;
  const double k_dchi = dchi > 0 ? p.k_dchi_sb : p.k_dchi_p;
  double f = p.k_p * du * du + k_chi * chi_m * chi_m + p.k_dp * dpl * dpl + k_dchi * dchi * dchi;
  if (chi_last == 0.0 && chi_m != 0.0 && std::abs(chi_m) < p.min_apparent_offset_rad)
    f += p.k_apparent;
  return f;
}

double grounding_risk(const Params& p, double d_land, double t) {
  if (!(d_land <= p.d_ground_m)) return 0.0;
  const double dd = std::max(d_land, p.risk_dist_floor_m);
  const double tt = std::max(t, p.risk_time_floor_s);
  return p.k_ground * std::pow(p.d_ground_m / dd, p.q_ground) / std::pow(tt, p.p);
}

namespace {
double seg_dist(double pn, double pe, double an, double ae, double bn, double be) {
  const double dn = bn - an, de = be - ae;
  const double l2 = dn * dn + de * de;
  double s = 0;
  if (l2 > 0) s = std::clamp(((pn - an) * dn + (pe - ae) * de) / l2, 0.0, 1.0);
  return std::hypot(pn - (an + s * dn), pe - (ae + s * de));
}
double orient(double an, double ae, double bn, double be, double cn, double ce) {
  return (bn - an) * (ce - ae) - (be - ae) * (cn - an);
}
}  // namespace

GroundingMap::GroundingMap(std::vector<std::vector<std::array<double, 2>>> polygons) {
  for (size_t i = 0; i < polygons.size(); ++i) {
    auto& v = polygons[i];
    if (v.size() < 3)
      throw std::invalid_argument("grounding polygon " + std::to_string(i) +
                                  " has fewer than 3 vertices");
    Poly p{std::move(v), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};
    for (auto& q : p.v) {
      if (!std::isfinite(q[0]) || !std::isfinite(q[1]))
        throw std::invalid_argument("grounding polygon " + std::to_string(i) +
                                    " has a non-finite vertex");
      p.min_n = std::min(p.min_n, q[0]);
      p.max_n = std::max(p.max_n, q[0]);
      p.min_e = std::min(p.min_e, q[1]);
      p.max_e = std::max(p.max_e, q[1]);
    }
    polys_.push_back(std::move(p));
  }
}

double GroundingMap::distance(double n, double e, double limit) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Poly& p : polys_) {
    if (n < p.min_n - limit || n > p.max_n + limit || e < p.min_e - limit || e > p.max_e + limit)
      continue;
    bool inside = false;
    const size_t m = p.v.size();
    for (size_t i = 0, j = m - 1; i < m; j = i++) {
      const auto& a = p.v[i];
      const auto& b = p.v[j];
      if ((a[1] > e) != (b[1] > e) && n < (b[0] - a[0]) * (e - a[1]) / (b[1] - a[1]) + a[0])
        inside = !inside;
      best = std::min(best, seg_dist(n, e, a[0], a[1], b[0], b[1]));
    }
    if (inside) return 0.0;
  }
  return best;
}

bool GroundingMap::crosses(double an, double ae, double bn, double be) const {
  for (const Poly& p : polys_) {
    if (std::max(an, bn) < p.min_n || std::min(an, bn) > p.max_n || std::max(ae, be) < p.min_e ||
        std::min(ae, be) > p.max_e)
      continue;
    const size_t m = p.v.size();
    for (size_t i = 0, j = m - 1; i < m; j = i++) {
      const auto& c = p.v[j];
      const auto& d = p.v[i];
      const double o1 = orient(an, ae, bn, be, c[0], c[1]);
      const double o2 = orient(an, ae, bn, be, d[0], d[1]);
      const double o3 = orient(c[0], c[1], d[0], d[1], an, ae);
      const double o4 = orient(c[0], c[1], d[0], d[1], bn, be);
      if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0))) return true;
    }
  }
  return false;
}

}  // namespace pelorus::sbmpc

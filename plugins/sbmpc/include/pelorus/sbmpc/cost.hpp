// The individual SB-MPC cost terms of H^k (paper eq. 3) as free functions, so
// each can be tested against hand-computed numbers; Sbmpc composes them.
//
//   c_i  = K_coll |v_s - v_i|^2                                 (collision cost)
//   R_i  = (d_safe_i / max(d, d_floor))^q / max(t, t_floor)^p    if d <= d_safe_i, else 0
//   f    = K_P (1-u)^2 + K_CHI_{SB|P} chi^2 + K_DP (u_last-u)^2 + K_DCHI_{SB|P} (chi-chi_last)^2
//          + K_app [chi_last = 0 and 0 < |chi| < chi_app]
//   g    = G max_t (d_g / max(d_land, d_floor))^q_g / max(t, t_floor)^p  if d_land <= d_g
//
// with d_safe_i = d_safe + L_i/2, t measured from the decision time, chi in radians
// (positive = starboard, NED). Distances and times come from the exact closest point
// of the piecewise-linear relative trajectory inside each T_s interval, so a fast
// crossing cannot slip between two cost samples.
#pragma once

#include <array>
#include <vector>

#include "pelorus/sbmpc/params.hpp"

namespace pelorus::sbmpc {

inline double collision_cost(const Params& p, double rel_speed_sq) {
  return p.k_coll * rel_speed_sq;
}

double collision_risk(const Params& p, double d, double t, double d_safe_i);

/// Closest point of r(s) = r0 + s (r1 - r0), s in [0, 1].
struct IntervalCpa {
  double s = 0;  ///< fraction of the interval
  double d = 0;  ///< distance at s
};
IntervalCpa interval_cpa(double r0n, double r0e, double r1n, double r1e);

double effort_cost(const Params& p, double chi_m, double u_m, double chi_last, double u_last);

/// Land / no-go polygons (NED, metres) with bounding boxes for fast rejection.
class GroundingMap {
 public:
  GroundingMap() = default;
  /// Each polygon: simple, >= 3 vertices, not closed (first != last).
  explicit GroundingMap(std::vector<std::vector<std::array<double, 2>>> polygons);
  bool empty() const { return polys_.empty(); }
  /// Distance to the nearest polygon, 0 inside one, +inf beyond `limit` (fast path).
  double distance(double n, double e, double limit) const;
  /// True if segment a-b crosses any polygon edge.
  bool crosses(double an, double ae, double bn, double be) const;

 private:
  struct Poly {
    std::vector<std::array<double, 2>> v;
    double min_n, max_n, min_e, max_e;
  };
  std::vector<Poly> polys_;
};

double grounding_risk(const Params& p, double d_land, double t);

}  // namespace pelorus::sbmpc

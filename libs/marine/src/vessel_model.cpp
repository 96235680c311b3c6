// 3-DOF vessel dynamics (see vessel_model.hpp for the equations and frames).
#include "pelorus/marine/vessel_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pelorus/marine/angles.hpp"
#include "rotation.hpp"

namespace pelorus::marine {

GroundVelocity ground_velocity(const VesselState& s) {
  const double c = std::cos(s.heading), sn = std::sin(s.heading);
  GroundVelocity g;
  g.v_north = s.u * c - s.v * sn;
  g.v_east = s.u * sn + s.v * c;
  g.speed = std::hypot(g.v_north, g.v_east);
  g.course = g.speed > 0.0 ? std::atan2(g.v_east, g.v_north) : wrap_to_pi(s.heading);
  return g;
}

VesselModel::VesselModel(const VesselParams& p) {
  validate_vessel_params(p,
                         p.source.empty() ? (p.name.empty() ? "VesselParams" : p.name) : p.source);
  m_ = p.mass_kg;
  iz_ = p.inertia_z_kgm2;
  xg_ = p.cg_x_m;
  xud_ = p.X_udot;
  yvd_ = p.Y_vdot;
  // C_A and M_A assume the symmetric Y_rdot = N_vdot (Fossen); average if a file
  // gives both, which keeps M positive definite and energy bookkeeping exact.
  yrd_ = 0.5 * (p.Y_rdot + p.N_vdot);
  nrd_ = p.N_rdot;
  xu_ = p.X_u;
  yv_ = p.Y_v;
  yr_ = p.Y_r;
  nv_ = p.N_v;
  nr_ = p.N_r;
  xuu_ = p.X_uu;
  yvv_ = p.Y_vv;
  nrr_ = p.N_rr;
  xuuu_ = p.X_uuu;
  yvvv_ = p.Y_vvv;
  nrrr_ = p.N_rrr;

  // Coriolis (rigid body + added mass) collected per product of velocities, for the
  // no-current form of derivative() and for coriolis_damping():
  //   X += cx_vr v r + cx_rr r^2,  Y += cy_ur u r,  N += cn_ur u r + cn_uv u v.
  cx_vr_ = m_ - yvd_;
  cx_rr_ = m_ * xg_ - yrd_;
  cy_ur_ = -(m_ - xud_);
  cn_ur_ = -(m_ * xg_ - yrd_);
  cn_uv_ = -(xud_ - yvd_);

  m11_ = m_ - xud_;
  m22_ = m_ - yvd_;
  m23_ = m_ * xg_ - yrd_;
  m33_ = iz_ - nrd_;
  inv_m11_ = 1.0 / m11_;
  const double det = m22_ * m33_ - m23_ * m23_;
  inv22_ = m33_ / det;
  inv23_ = -m23_ / det;
  inv33_ = m22_ / det;

  surge_force_min_ = p.surge_force_min_n;
  surge_force_max_ = p.surge_force_max_n;
  sway_force_min_ = p.sway_force_min_n;
  sway_force_max_ = p.sway_force_max_n;
  yaw_actuation_ = p.yaw_actuation;
  rudder_lever_ = p.rudder_lever_m;
  if (yaw_actuation_ == YawActuation::kRudderLever) {
    // Report the moment range the rudder can produce, so callers need not care.
    const double a = rudder_lever_ * sway_force_min_, b = rudder_lever_ * sway_force_max_;
    yaw_moment_min_ = std::min(a, b);
    yaw_moment_max_ = std::max(a, b);
  } else {
    yaw_moment_min_ = p.yaw_moment_min_nm;
    yaw_moment_max_ = p.yaw_moment_max_nm;
  }
  length_ = p.length_m;
  width_ = p.width_m;
  // The predictor's steady-state test needs these on every call; bisection is too
  // slow to repeat there.
  max_surge_ = steady_surge_speed(surge_force_max_);
  min_surge_ = steady_surge_speed(surge_force_min_);
}

Tau VesselModel::saturate(const Tau& tau) const {
  Tau out;
  out.surge_n = std::clamp(tau.surge_n, surge_force_min_, surge_force_max_);
  out.sway_n = std::clamp(tau.sway_n, sway_force_min_, sway_force_max_);
  if (yaw_actuation_ == YawActuation::kRudderLever) {
    out.yaw_nm = rudder_lever_ * out.sway_n;
  } else {
    out.yaw_nm = std::clamp(tau.yaw_nm, yaw_moment_min_, yaw_moment_max_);
  }
  // NaN commands must not poison the state: clamp lets NaN through, so map it to 0.
  if (std::isnan(out.surge_n)) out.surge_n = 0.0;
  if (std::isnan(out.sway_n)) out.sway_n = 0.0;
  if (std::isnan(out.yaw_nm)) out.yaw_nm = 0.0;
  return out;
}

Tau VesselModel::coriolis_damping(double u, double v, double r) const {
  // C_RB(nu) nu + C_A(nu) nu + D(nu) nu, all with the same (water-relative) nu, in
  // the collected form of derivative() (coefficients combined once in the constructor).
  Tau t;
  t.surge_n =
      -(cx_vr_ * v * r + cx_rr_ * r * r + xu_ * u + xuu_ * std::abs(u) * u + xuuu_ * u * u * u);
  t.sway_n = -(cy_ur_ * u * r + yv_ * v + yr_ * r + yvv_ * std::abs(v) * v + yvvv_ * v * v * v);
  t.yaw_nm = -(cn_ur_ * u * r + cn_uv_ * u * v + nv_ * v + nr_ * r + nrr_ * std::abs(r) * r +
               nrrr_ * r * r * r);
  return t;
}

StateDerivative VesselModel::derivative(const VesselState& s, const Tau& tau,
                                        const Current& c) const {
  return derivative(s, tau, c, std::cos(s.heading), std::sin(s.heading));
}

StateDerivative VesselModel::derivative(const VesselState& s, const Tau& tau, const Current& c,
                                        double cp, double sp) const {
  StateDerivative d;
  d.north = s.u * cp - s.v * sp;
  d.east = s.u * sp + s.v * cp;
  d.heading = s.r;

  const double r = s.r;
  // No current: nu_r = nu, so the whole hydrodynamic + Coriolis term is the one the
  // speed controller cancels; one expression for both keeps them bit-consistent and
  // lets the predictor evaluate it once per RK4 stage (derivative_cd).
  if (c.north_mps == 0.0 && c.east_mps == 0.0)
    return derivative_cd(s, tau, coriolis_damping(s.u, s.v, r), cp, sp);

  double fx = tau.surge_n, fy = tau.sway_n, fn = tau.yaw_nm;
  // Rigid-body Coriolis acts on the ground velocity nu ...
  fx -= -m_ * (xg_ * s.r + s.v) * s.r;
  fy -= m_ * s.u * s.r;
  fn -= m_ * xg_ * s.u * s.r;

  // ... hydrodynamics (added-mass Coriolis, damping) on the water-relative nu_r.
  double ur = s.u, vr = s.v;
  if (c.north_mps != 0.0 || c.east_mps != 0.0) {
    const double uc = c.north_mps * cp + c.east_mps * sp;
    const double vc = -c.north_mps * sp + c.east_mps * cp;
    ur -= uc;
    vr -= vc;
    // A constant NED current rotates in the body frame: nu_c_dot = (r vc, -r uc, 0).
    // M_A nu_r_dot = M_A nu_dot - M_A nu_c_dot, so M_A nu_c_dot moves to the right side.
    const double ucd = s.r * vc, vcd = -s.r * uc;
    fx += -xud_ * ucd;
    fy += -yvd_ * vcd;
    fn += -yrd_ * vcd;
  }
  fx -= (yvd_ * vr + yrd_ * r) * r;
  fy -= -xud_ * ur * r;
  fn -= (xud_ - yvd_) * ur * vr - yrd_ * ur * r;
  fx += xu_ * ur + xuu_ * std::abs(ur) * ur + xuuu_ * ur * ur * ur;
  fy += yv_ * vr + yr_ * r + yvv_ * std::abs(vr) * vr + yvvv_ * vr * vr * vr;
  fn += nv_ * vr + nr_ * r + nrr_ * std::abs(r) * r + nrrr_ * r * r * r;

  d.u = inv_m11_ * fx;
  d.v = inv22_ * fy + inv23_ * fn;
  d.r = inv23_ * fy + inv33_ * fn;
  return d;
}

StateDerivative VesselModel::derivative_cd(const VesselState& s, const Tau& tau, const Tau& cd,
                                           double cp, double sp) const {
  StateDerivative d;
  d.north = s.u * cp - s.v * sp;
  d.east = s.u * sp + s.v * cp;
  d.heading = s.r;
  const double fx = tau.surge_n - cd.surge_n;
  const double fy = tau.sway_n - cd.sway_n;
  const double fn = tau.yaw_nm - cd.yaw_nm;
  d.u = inv_m11_ * fx;
  d.v = inv22_ * fy + inv23_ * fn;
  d.r = inv23_ * fy + inv33_ * fn;
  return d;
}

namespace {
VesselState add_scaled(const VesselState& s, const StateDerivative& d, double h) {
  return VesselState{s.north + h * d.north, s.east + h * d.east, s.heading + h * d.heading,
                     s.u + h * d.u,         s.v + h * d.v,       s.r + h * d.r};
}
}  // namespace

void VesselModel::step(VesselState& s, const Tau& tau, double dt, const Current& c) const {
  const Tau t = saturate(tau);
  const double c1 = std::cos(s.heading), s1 = std::sin(s.heading);
  double c2, s2, c3, s3, c4, s4;
  const StateDerivative k1 = derivative(s, t, c, c1, s1);
  detail::rotate(c1, s1, 0.5 * dt * k1.heading, c2, s2);
  const StateDerivative k2 = derivative(add_scaled(s, k1, 0.5 * dt), t, c, c2, s2);
  detail::rotate(c1, s1, 0.5 * dt * k2.heading, c3, s3);
  const StateDerivative k3 = derivative(add_scaled(s, k2, 0.5 * dt), t, c, c3, s3);
  detail::rotate(c1, s1, dt * k3.heading, c4, s4);
  const StateDerivative k4 = derivative(add_scaled(s, k3, dt), t, c, c4, s4);
  const double h6 = dt / 6.0;
  s.north += h6 * (k1.north + 2.0 * (k2.north + k3.north) + k4.north);
  s.east += h6 * (k1.east + 2.0 * (k2.east + k3.east) + k4.east);
  s.heading =
      wrap_to_pi(s.heading + h6 * (k1.heading + 2.0 * (k2.heading + k3.heading) + k4.heading));
  s.u += h6 * (k1.u + 2.0 * (k2.u + k3.u) + k4.u);
  s.v += h6 * (k1.v + 2.0 * (k2.v + k3.v) + k4.v);
  s.r += h6 * (k1.r + 2.0 * (k2.r + k3.r) + k4.r);
}

void VesselModel::advance(VesselState& s, const Tau& tau, double duration, double max_dt,
                          const Current& c) const {
  if (!(duration > 0.0) || !(max_dt > 0.0)) return;
  const double n = std::ceil(duration / max_dt - 1e-9);
  const int steps = static_cast<int>(std::max(1.0, n));
  const double h = duration / steps;
  for (int i = 0; i < steps; ++i) step(s, tau, h, c);
}

double VesselModel::steady_surge_speed(double fx) const {
  // d(u) = -(X_u u + X_uu |u| u + X_uuu u^3) is odd and strictly increasing
  // (validated signs), so bisection on [0, hi] always converges.
  if (fx == 0.0) return 0.0;
  const double target = std::abs(fx);
  auto d = [&](double u) { return -(xu_ * u + xuu_ * u * u + xuuu_ * u * u * u); };
  double hi = 1.0;
  while (d(hi) < target) {
    hi *= 2.0;
    if (hi > 1e6)
      return fx > 0 ? std::numeric_limits<double>::infinity()
                    : -std::numeric_limits<double>::infinity();
  }
  double lo = 0.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (d(mid) < target ? lo : hi) = mid;
  }
  const double u = 0.5 * (lo + hi);
  return fx > 0 ? u : -u;
}

}  // namespace pelorus::marine

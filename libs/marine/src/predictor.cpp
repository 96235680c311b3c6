// Own-ship prediction for SB-MPC (see predictor.hpp).
#include "pelorus/marine/predictor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "pelorus/marine/angles.hpp"
#include "rotation.hpp"

namespace pelorus::marine {
namespace {

struct Steps {
  long total = 0;    // integration steps over the horizon
  long per_out = 1;  // integration steps between output samples
};

Steps steps_for(const PredictionConfig& cfg) {
  Steps s;
  if (!(cfg.dt > 0.0) || !(cfg.horizon >= 0.0) || !std::isfinite(cfg.horizon)) return s;
  s.total = std::lround(std::floor(cfg.horizon / cfg.dt + 1e-9));
  s.per_out = std::max(1L, std::lround(cfg.output_interval / cfg.dt));
  return s;
}

inline void write(PredictionSample& o, double t, const VesselState& s, double c, double sn) {
  o.t = t;
  o.north = s.north;
  o.east = s.east;
  o.heading = s.heading;
  o.v_north = s.u * c - s.v * sn;
  o.v_east = s.u * sn + s.v * c;
  o.speed = std::hypot(o.v_north, o.v_east);
  o.course = o.speed > 0.0 ? std::atan2(o.v_east, o.v_north) : s.heading;
}

using detail::rotate;

inline VesselState stage_state(const VesselState& s, const StateDerivative& d, double h) {
  return VesselState{s.north + h * d.north, s.east + h * d.east, s.heading + h * d.heading,
                     s.u + h * d.u,         s.v + h * d.v,       s.r + h * d.r};
}

// Law + model at one RK4 stage. Fused (no current, autopilot built for this model):
// the Coriolis + damping term the speed controller cancels is the model's own, so it
// is evaluated once for both (bit-identical to the separate calls).
template <bool kFused>
inline StateDerivative stage(const VesselModel& model, const Autopilot& ap, const VesselState& x,
                             double c, double sn, double psi_c, double u_c, const Current& cur,
                             AutopilotDiagnostics* d) {
  if constexpr (kFused) {
    const Tau cd = model.coriolis_damping(x.u, x.v, x.r);
    return model.derivative_cd(x, ap.force_cd(x, psi_c, u_c, cd, d), cd, c, sn);
  } else {
    return model.derivative(x, ap.force(x, psi_c, u_c, d), cur, c, sn);
  }
}

// One RK4 step of the closed loop (law evaluated at each stage). c/sn hold
// cos/sin of s.heading on entry and are propagated to the new heading.
template <bool kFused>
[[gnu::flatten]] inline void closed_loop_rk4(const VesselModel& model, const Autopilot& ap,
                                             VesselState& s, double& c, double& sn, double psi_c,
                                             double u_c, double h, const Current& cur,
                                             AutopilotDiagnostics* d0) {
  const StateDerivative k1 = stage<kFused>(model, ap, s, c, sn, psi_c, u_c, cur, d0);
  double c2, s2, c3, s3, c4, s4;
  const VesselState x2 = stage_state(s, k1, 0.5 * h);
  rotate(c, sn, 0.5 * h * k1.heading, c2, s2);
  const StateDerivative k2 = stage<kFused>(model, ap, x2, c2, s2, psi_c, u_c, cur, nullptr);
  const VesselState x3 = stage_state(s, k2, 0.5 * h);
  rotate(c, sn, 0.5 * h * k2.heading, c3, s3);
  const StateDerivative k3 = stage<kFused>(model, ap, x3, c3, s3, psi_c, u_c, cur, nullptr);
  const VesselState x4 = stage_state(s, k3, h);
  rotate(c, sn, h * k3.heading, c4, s4);
  const StateDerivative k4 = stage<kFused>(model, ap, x4, c4, s4, psi_c, u_c, cur, nullptr);
  const double h6 = h / 6.0;
  const double dpsi = h6 * (k1.heading + 2.0 * (k2.heading + k3.heading) + k4.heading);
  s.north += h6 * (k1.north + 2.0 * (k2.north + k3.north) + k4.north);
  s.east += h6 * (k1.east + 2.0 * (k2.east + k3.east) + k4.east);
  s.heading = wrap_to_pi(s.heading + dpsi);
  s.u += h6 * (k1.u + 2.0 * (k2.u + k3.u) + k4.u);
  s.v += h6 * (k1.v + 2.0 * (k2.v + k3.v) + k4.v);
  s.r += h6 * (k1.r + 2.0 * (k2.r + k3.r) + k4.r);
  // The series is exact to ~1e-11 per step; the caller re-synchronises with an
  // exact sin/cos at every output sample, so no per-step renormalisation.
  double cn, snn;
  rotate(c, sn, dpsi, cn, snn);
  c = cn;
  sn = snn;
}

int substeps_for(const Autopilot& ap, double dt) {
  const AutopilotGains& g = ap.gains();
  const double lam = std::max({g.kp_psi * g.kd_psi, std::sqrt(g.kp_psi), g.kp_u, 1e-9});
  return std::max(1, static_cast<int>(std::ceil(dt * lam / 2.5 - 1e-9)));
}

// What the guidance gives for one state: the desired course/speed, and the course
// over ground the closed loop settles at under them (for the steady-state path).
struct RefSample {
  double course = 0.0;  // chi_d
  double speed = 0.0;   // u_d
  double steady_course = 0.0;
  bool at_equilibrium = false;  // the guidance itself is settled (LOS cross-track)
  // LOS on a leg (not finished): the geometry the quasi-steady phase needs.
  bool on_leg = false;
  std::uint32_t leg = 0;
  double path_course = 0.0;  // alpha_k
  double cross_track = 0.0;  // e
};

// The LOS quasi-steady phase: the command it belongs to (a leg and a speed).
struct Quasi {
  bool on = false;
  std::uint32_t leg = 0;
  double u_c = 0.0, u = 0.0;
};

// True if the fast states follow the present LOS command as they do in the quasi-steady
// phase: surge at u_eq, the course over ground on the command (a residual sway and crab
// filter, which decay together over ~100 s, shift only the heading), and the yaw rate at
// the rate the command turns with the present motion,
//   d/dt atan(-e / lookahead) = -lookahead / (lookahead^2 + e^2) * e_dot.
inline bool near_quasi(const SteadyStateConfig& ss, const VesselState& s, double c, double sn,
                       const RefSample& r, double chi_c, double u_eq, double lookahead) {
  if (!r.on_leg || !(s.u > 0.0) || std::abs(s.u - u_eq) > ss.surge_mps ||
      std::abs(s.v) > ss.quasi_sway_mps)
    return false;
  const double vn = s.u * c - s.v * sn, ve = s.u * sn + s.v * c;
  if (std::abs(angle_diff(std::atan2(ve, vn), chi_c)) > ss.quasi_course_rad) return false;
  const double e_dot = -vn * std::sin(r.path_course) + ve * std::cos(r.path_course);
  const double rate = -lookahead / (lookahead * lookahead + r.cross_track * r.cross_track) * e_dot;
  return std::abs(s.r - rate) <= ss.quasi_yaw_rate_radps;
}

// The frozen equilibrium of the steady-state path.
struct Frozen {
  bool on = false;
  double chi_c = 0.0, u_c = 0.0;  // command it belongs to
  double course = 0.0, u = 0.0;   // steady course over ground = heading, surge
  double c = 1.0, sn = 0.0;       // cos/sin(course)
};

inline void write_frozen(PredictionSample& o, double t, const VesselState& s, const Frozen& f) {
  o.t = t;
  o.north = s.north;
  o.east = s.east;
  o.heading = f.course;
  o.v_north = f.u * f.c;
  o.v_east = f.u * f.sn;
  o.speed = std::abs(f.u);
  o.course = f.u < 0.0 ? wrap_to_pi(f.course + kPi) : f.course;
}

// True if the closed loop is within the tolerances of the equilibrium of the present
// command: then the rest of the transient moves the ship by less than the documented
// bound, and the state can be put at the equilibrium itself.
inline bool near_equilibrium(const SteadyStateConfig& ss, const Autopilot& ap, const VesselState& s,
                             const RefSample& r, double u_eq) {
  return r.at_equilibrium && std::abs(s.u - u_eq) <= ss.surge_mps && std::abs(s.v) <= ss.sway_mps &&
         std::abs(s.r) <= ss.yaw_rate_radps && std::abs(s.u * ap.crab()) <= ss.crab_mps &&
         std::abs(angle_diff(s.heading, r.steady_course)) <= ss.heading_rad;
}

// One loop for both guidance modes; `ref` fills a RefSample for the state.
// kConstantRef: the reference does not depend on the state (course hold), so once
// settled the rest of the horizon is the straight line.
// lookahead > 0: LOS guidance with that lookahead distance (quasi-steady phase allowed).
template <bool kConstantRef, class Ref>
std::size_t run(const VesselModel& model, Autopilot ap, const VesselState& initial, double chi_m,
                double u_m, const PredictionConfig& cfg, std::span<PredictionSample> out,
                double lookahead, Ref&& ref) {
  const Steps st = steps_for(cfg);
  const std::size_t cap = std::min(prediction_sample_count(cfg), out.size());
  if (cap == 0) return 0;
  VesselState s = initial;
  s.heading = wrap_to_pi(s.heading);
  double c = std::cos(s.heading), sn = std::sin(s.heading);
  std::size_t k = 0;
  write(out[k++], 0.0, s, c, sn);
  const int sub = cfg.zero_order_hold ? 1 : substeps_for(ap, cfg.dt);
  const double h = cfg.dt / sub;
  // The equilibrium used below (sway 0, heading = course over ground, crab 0) holds
  // without current and without integral action only.
  const AutopilotGains& g = ap.gains();
  const bool integrators = g.ki_u > 0.0 || g.ki_psi > 0.0;  // else nothing to advance
  const bool no_current = cfg.current.north_mps == 0.0 && cfg.current.east_mps == 0.0;
  const bool fused = no_current && ap.model() == model;
  const bool steady_ok = cfg.steady.enabled && !cfg.zero_order_hold && no_current && !integrators;
  const bool quasi_ok = !kConstantRef && steady_ok && cfg.steady.quasi_steady && lookahead > 0.0;
  Frozen fz;
  Quasi qs;
  for (long i = 1; i <= st.total && k < cap; ++i) {
    RefSample r;
    ref(s, r);
    const double chi_c = r.course + chi_m, u_c = r.speed * u_m;
    if (steady_ok) {
      const double u_eq = std::clamp(u_c, model.min_surge_speed(), model.max_surge_speed());
      if (u_eq == 0.0) {
        // At rest the guidance input (the position) no longer changes: the equilibrium
        // heading is the commanded course whatever the cross-track error.
        r.steady_course = chi_c;
        r.at_equilibrium = true;
      }
      if (fz.on && !(r.at_equilibrium && std::abs(angle_diff(chi_c, fz.chi_c)) <= 1e-9 &&
                     std::abs(u_c - fz.u_c) <= 1e-9 &&
                     std::abs(angle_diff(r.steady_course, fz.course)) <= 1e-9)) {
        // The reference changed (next leg, end of path): integrate again, starting
        // from the equilibrium state.
        fz.on = false;
      }
      if (!fz.on && near_equilibrium(cfg.steady, ap, s, r, u_eq)) {
        fz.on = true;
        fz.chi_c = chi_c;
        fz.u_c = u_c;
        fz.course = wrap_to_pi(r.steady_course);
        fz.u = u_eq;
        fz.c = std::cos(fz.course);
        fz.sn = std::sin(fz.course);
        qs.on = false;
        s.heading = fz.course;
        s.u = u_eq;
        s.v = 0.0;
        s.r = 0.0;
        c = fz.c;
        sn = fz.sn;
        ap.set_crab(0.0);
        if constexpr (kConstantRef) {
          const double t0 = static_cast<double>(i - 1) * cfg.dt;
          const double n0 = s.north, e0 = s.east;
          for (; k < cap; ++k) {
            const double t = static_cast<double>(static_cast<long>(k) * st.per_out) * cfg.dt;
            s.north = n0 + fz.u * fz.c * (t - t0);
            s.east = e0 + fz.u * fz.sn * (t - t0);
            write_frozen(out[k], t, s, fz);
          }
          return k;
        }
      }
    }
    if (quasi_ok && !fz.on) {
      const double u_eq = std::clamp(u_c, model.min_surge_speed(), model.max_surge_speed());
      if (qs.on && !(r.on_leg && r.leg == qs.leg && std::abs(u_c - qs.u_c) <= 1e-9)) {
        // Next leg or end of the path: the command jumps, so integrate again from the
        // (fast-settled) state.
        qs.on = false;
      }
      if (!qs.on && u_eq != 0.0 && near_quasi(cfg.steady, s, c, sn, r, chi_c, u_eq, lookahead)) {
        qs.on = true;
        qs.leg = r.leg;
        qs.u_c = u_c;
        qs.u = u_eq;
        s.u = u_eq;
        s.v = 0.0;
        s.r = 0.0;
        ap.set_crab(0.0);
      }
    }
    if (fz.on) {
      s.north += fz.u * fz.c * cfg.dt;
      s.east += fz.u * fz.sn * cfg.dt;
    } else if (qs.on) {
      // The heading is on the command held over the step (the fast loop settles within
      // ~1 s of a command change that is small here: the command turns slowly).
      s.heading = wrap_to_pi(chi_c);
      c = std::cos(s.heading);
      sn = std::sin(s.heading);
      s.north += qs.u * c * cfg.dt;
      s.east += qs.u * sn * cfg.dt;
    } else if (cfg.zero_order_hold) {
      const Tau tau = ap.compute(s, chi_c, u_c, cfg.dt);
      model.step(s, tau, cfg.dt, cfg.current);
      c = std::cos(s.heading);
      sn = std::sin(s.heading);
    } else {
      // Slow autopilot states (crab filter, integrators) advance once per step;
      // the fast PD law is re-evaluated inside the integrator.
      const double psi_c = wrap_to_pi(chi_c - ap.update_crab(s, cfg.dt));
      for (int j = 0; j < sub; ++j) {
        if (integrators) {
          AutopilotDiagnostics d;
          closed_loop_rk4<false>(model, ap, s, c, sn, psi_c, u_c, h, cfg.current, &d);
          ap.update_integrators(d, h);
        } else if (fused) {
          closed_loop_rk4<true>(model, ap, s, c, sn, psi_c, u_c, h, cfg.current, nullptr);
        } else {
          closed_loop_rk4<false>(model, ap, s, c, sn, psi_c, u_c, h, cfg.current, nullptr);
        }
      }
    }
    if (i % st.per_out == 0) {
      const double t = static_cast<double>(i) * cfg.dt;
      if (fz.on) {
        write_frozen(out[k++], t, s, fz);
      } else {
        // Re-synchronise the propagated rotation exactly at every output sample.
        c = std::cos(s.heading);
        sn = std::sin(s.heading);
        write(out[k++], t, s, c, sn);
      }
    }
  }
  return k;
}

}  // namespace

std::size_t prediction_sample_count(const PredictionConfig& cfg) {
  if (!(cfg.dt > 0.0) || !(cfg.horizon >= 0.0) || !std::isfinite(cfg.horizon)) return 0;
  const Steps st = steps_for(cfg);
  return static_cast<std::size_t>(st.total / st.per_out) + 1;
}

std::size_t predict_own_ship(const VesselModel& model, const Autopilot& autopilot,
                             const VesselState& initial, const LosGuidance& guidance,
                             double course_offset_rad, double speed_factor,
                             const PredictionConfig& cfg, std::span<PredictionSample> out) {
  LosState ls = guidance.state();
  // LOS equilibrium on a leg: course over ground = path course, which needs
  // atan(-e / lookahead) = -chi_m, i.e. e* = lookahead tan(chi_m); none for |chi_m| >= 90 deg.
  const bool has_eq = std::abs(course_offset_rad) < 0.5 * kPi - 1e-3;
  const double e_star = has_eq ? guidance.params().lookahead_m * std::tan(course_offset_rad) : 0.0;
  const double e_tol = cfg.steady.cross_track_m;
  return run<false>(model, autopilot, initial, course_offset_rad, speed_factor, cfg, out,
                    guidance.params().lookahead_m, [&](const VesselState& s, RefSample& o) {
                      const Reference r = guidance.evaluate(ls, s.north, s.east);
                      o.course = r.course;
                      o.speed = r.speed;
                      if (r.finished) {
                        // Course hold on the last leg's direction.
                        o.steady_course = r.course + course_offset_rad;
                        o.at_equilibrium = true;
                      } else {
                        o.steady_course = r.path_course;
                        o.at_equilibrium = has_eq && std::abs(r.cross_track - e_star) <= e_tol;
                        o.on_leg = true;
                        o.leg = r.leg;
                        o.path_course = r.path_course;
                        o.cross_track = r.cross_track;
                      }
                    });
}

std::size_t predict_own_ship_course_hold(const VesselModel& model, const Autopilot& autopilot,
                                         const VesselState& initial, double course_d,
                                         double speed_d, double course_offset_rad,
                                         double speed_factor, const PredictionConfig& cfg,
                                         std::span<PredictionSample> out) {
  return run<true>(model, autopilot, initial, course_offset_rad, speed_factor, cfg, out, 0.0,
                   [&](const VesselState&, RefSample& o) {
                     o.course = course_d;
                     o.speed = speed_d;
                     o.steady_course = course_d + course_offset_rad;
                     o.at_equilibrium = true;
                   });
}

}  // namespace pelorus::marine

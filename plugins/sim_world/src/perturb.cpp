#include "perturb.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pelorus/marine/angles.hpp"
#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/vessel_model.hpp"

namespace pelorus::sim_world {

namespace sc = pelorus::scenario;
using marine::wrap_to_pi;

namespace {

uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// xoshiro-free and library-independent: splitmix64 as a counter-based stream.
struct Stream {
  uint64_t state;
  // [-1, 1), the same bits on every standard library.
  double sym() {
    state = splitmix(state);
    return (static_cast<double>(state >> 11) * 0x1.0p-53) * 2.0 - 1.0;
  }
  double unit() { return 0.5 * (sym() + 1.0); }  // [0, 1)
};

struct Vec {
  double n, e;
};
Vec rot(Vec v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.n - s * v.e, s * v.n + c * v.e};
}

// The direction the vessel sails at the start: towards its first route point (routes copied
// from colav-simulator start with a course that can differ from the route by ~20 deg, and
// the route is what it follows), else its start course.
Vec nominal_direction(const sc::Vessel& v) {
  for (const sc::Waypoint& w : v.behaviour.waypoints) {
    const double dn = w.north_m - v.start.north_m, de = w.east_m - v.start.east_m;
    const double d = std::hypot(dn, de);
    if (d > 1.0) return {dn / d, de / d};
  }
  return {std::cos(v.start.course_rad), std::sin(v.start.course_rad)};
}

// Speed over ground along `course` that the own ship settles at when its autopilot (built
// on the nominal vessel file, as on board) asks for `speed` and the simulated hull has
// `hull` with `thrust_gain` force per command, in `current`: an own ship asked for more than
// it can sail goes at the hull's top speed, and a feedback-linearising speed loop built on
// the wrong model settles off its command.
double settled_progress(const marine::VesselParams& nominal, const marine::VesselParams& hull,
                        double thrust_gain, double speed, double course, Vec current) {
  const marine::VesselModel model(hull);
  marine::Autopilot ap(nominal);
  marine::VesselState st;
  st.heading = course;
  st.u = speed;
  const marine::Current c{current.n, current.e};
  constexpr double h = 0.1;
  double along = 0.0;
  int n = 0;
  for (int k = 0; k < 2400; ++k) {  // 240 s; the last 120 s are averaged
    marine::Tau tau = ap.compute(st, course, speed, h);
    tau.surge_n *= thrust_gain;
    tau.sway_n *= thrust_gain;
    tau.yaw_nm *= thrust_gain;
    const double n0 = st.north, e0 = st.east;
    model.step(st, tau, h, c);
    if (k >= 1200) {
      along += ((st.north - n0) * std::cos(course) + (st.east - e0) * std::sin(course)) / h;
      ++n;
    }
  }
  return along / n;
}

}  // namespace

PerturbDraw perturb(sc::Scenario& s, marine::VesselParams& own, const PerturbConfig& cfg) {
  PerturbDraw d;
  d.seed = cfg.seed;
  for (const sc::Vessel& v : s.vessels) d.vessels.push_back({v.name});
  if (cfg.seed == 0) return d;
  const PerturbBounds& b = cfg.bounds;
  // Independent of the node seed of the noise generators: a perturbed world with the same
  // sensor noise stream is another world, not another draw of the noise. Everything is
  // drawn first, always in this order and number.
  Stream rng{splitmix(cfg.seed ^ 0x50455254555242ull)};
  struct Four {
    double dchi, du, dc, dt;
  };
  std::vector<Four> per_vessel(s.vessels.size());
  for (Four& f : per_vessel) {
    f.dchi = b.course_rad * rng.sym();
    f.du = b.speed_frac * rng.sym();
    f.dc = b.cross_track_m * rng.sym();
    f.dt = b.timing_s * rng.sym();
  }
  const double dpsi = b.own_heading_rad * rng.sym();
  const double dm = b.mismatch_frac * rng.sym();
  const double dd = b.mismatch_frac * rng.sym();
  const double dT = b.mismatch_frac * rng.sym();
  const double cur = b.current_max_mps * rng.unit();
  const double cur_dir = 2.0 * marine::kPi * rng.unit();

  // ---- own hull (the simulated one; the vessel file stays nominal) and current
  const marine::VesselParams nominal = own;
  d.mass_frac = dm;
  d.damping_frac = dd;
  d.thrust_frac = dT;
  const double m = 1.0 + dm, k = 1.0 + dd, t = 1.0 + dT;
  own.mass_kg *= m;
  own.inertia_z_kgm2 *= m;
  own.X_udot *= m;
  own.Y_vdot *= m;
  own.Y_rdot *= m;
  own.N_vdot *= m;
  own.N_rdot *= m;
  for (double* c : {&own.X_u, &own.Y_v, &own.Y_r, &own.N_v, &own.N_r, &own.X_uu, &own.Y_vv,
                    &own.N_rr, &own.X_uuu, &own.Y_vvv, &own.N_rrr})
    *c *= k;
  for (double* c : {&own.surge_force_min_n, &own.surge_force_max_n, &own.sway_force_min_n,
                    &own.sway_force_max_n, &own.yaw_moment_min_nm, &own.yaw_moment_max_nm})
    *c *= t;
  d.current_north_mps = cur * std::cos(cur_dir);
  d.current_east_mps = cur * std::sin(cur_dir);
  const Vec cur0{s.environment.current_north_mps, s.environment.current_east_mps};
  s.environment.current_north_mps += d.current_north_mps;
  s.environment.current_east_mps += d.current_east_mps;
  const Vec cur1{s.environment.current_north_mps, s.environment.current_east_mps};

  // Own ship's nominal straight-line progress (what it can sail of its mission speed, plus
  // the current along its course): the reference of each vessel's CPA point. The mismatch and
  // the added current change that progress (an own ship asked for more than it can sail goes
  // at its top speed, which the mismatch changes); each vessel's plan is moved along the own
  // track by the difference, so that an encounter keeps its time and stays an encounter and
  // only the drawn timing and cross-track offset move its CPA.
  const sc::StartState& os = s.own_ship.start;
  const Vec p_own{os.north_m, os.east_m};
  const Vec d_own{std::cos(os.course_rad), std::sin(os.course_rad)};
  const double asked = s.own_mission.empty() ? os.speed_mps : s.own_mission.front().speed_mps;
  double along0 = asked, along1 = asked;
  if (cfg.geometry && !s.vessels.empty() && asked > 0.0) {
    along0 = settled_progress(nominal, nominal, 1.0, asked, os.course_rad, cur0);
    along1 = settled_progress(nominal, own, t, asked, os.course_rad, cur1);
  }
  const Vec v_own{along0 * d_own.n, along0 * d_own.e};

  for (size_t i = 0; i < s.vessels.size(); ++i) {
    if (!cfg.geometry) break;
    sc::Vessel& v = s.vessels[i];
    PerturbDraw::VesselDraw& vd = d.vessels[i];
    const auto [dchi, du, dc, dt] = per_vessel[i];
    vd.course_rad = dchi;
    vd.speed_frac = du;
    vd.cross_track_m = dc;
    vd.timing_s = dt;

    const Vec dir = nominal_direction(v);
    const double u0 = v.start.speed_mps;
    const Vec p0{v.start.north_m, v.start.east_m};
    const Vec vel{dir.n * u0, dir.e * u0};
    const Vec dp{p0.n - p_own.n, p0.e - p_own.e}, dv{vel.n - v_own.n, vel.e - v_own.e};
    const double dv2 = dv.n * dv.n + dv.e * dv.e;
    double tcpa = dv2 > 1e-12 ? -(dp.n * dv.n + dp.e * dv.e) / dv2 : 0.0;
    tcpa = std::clamp(tcpa, 0.0, s.duration_s);
    const Vec pivot{p0.n + vel.n * tcpa, p0.e + vel.e * tcpa};
    vd.pivot_north_m = pivot.n;
    vd.pivot_east_m = pivot.e;
    vd.pivot_t_s = tcpa;

    const Vec dir2 = rot(dir, dchi);
    const Vec stbd{-dir2.e, dir2.n};
    const double f = 1.0 + du;
    // Rigid motion of the plan: rotate about the CPA point, shift across the new course and
    // along the own track to where the own ship now is at that time.
    const double own_shift = (along1 - along0) * tcpa;
    const Vec shift{dc * stbd.n + own_shift * d_own.n, dc * stbd.e + own_shift * d_own.e};
    auto move = [&](double& n, double& e) {
      const Vec r = rot({n - pivot.n, e - pivot.e}, dchi);
      n = pivot.n + r.n + shift.n;
      e = pivot.e + r.e + shift.e;
    };
    for (sc::Waypoint& w : v.behaviour.waypoints) {
      move(w.north_m, w.east_m);
      w.speed_mps *= f;
    }
    const double arrive = tcpa + dt;  // when it reaches the (moved) CPA point
    // Scheduled changes keep their timing relative to the vessel's arrival at that point.
    for (sc::Manoeuvre& mv : v.behaviour.manoeuvres) {
      mv.t_s = std::max(0.0, mv.t_s + arrive - tcpa);
      if (mv.course_rad) mv.course_rad = wrap_to_pi(*mv.course_rad + dchi);
      if (mv.speed_mps) *mv.speed_mps *= f;
    }
    // The start slides along the new course so that the vessel reaches the moved CPA point
    // at `arrive` at its new speed (a dynamic vessel also drifts with the current).
    double sog = u0 * f;
    if (!v.params_file.empty()) sog += (cur1.n - cur0.n) * dir2.n + (cur1.e - cur0.e) * dir2.e;
    const double back = sog * arrive;
    v.start.north_m = pivot.n + shift.n - dir2.n * back;
    v.start.east_m = pivot.e + shift.e - dir2.e * back;
    v.start.course_rad = wrap_to_pi(v.start.course_rad + dchi);
    v.start.heading_rad = wrap_to_pi(v.start.heading_rad + dchi);
    v.start.speed_mps = u0 * f;
    // A start slid forward must not send the vessel back to route points now behind it.
    auto& wps = v.behaviour.waypoints;
    while (wps.size() > 1) {
      const double ahead = (wps.front().north_m - v.start.north_m) * dir2.n +
                           (wps.front().east_m - v.start.east_m) * dir2.e;
      if (ahead >= 1.0) break;
      wps.erase(wps.begin());
    }
  }

  if (cfg.geometry) {
    d.own_heading_rad = dpsi;
    s.own_ship.start.heading_rad = wrap_to_pi(s.own_ship.start.heading_rad + dpsi);
    s.own_ship.start.course_rad = wrap_to_pi(s.own_ship.start.course_rad + dpsi);
  }
  return d;
}

nlohmann::ordered_json PerturbDraw::to_json() const {
  constexpr double deg = 180.0 / marine::kPi;
  nlohmann::ordered_json o;
  o["seed"] = seed;
  o["own_heading_deg"] = own_heading_rad * deg;
  o["mass_frac"] = mass_frac;
  o["damping_frac"] = damping_frac;
  o["thrust_frac"] = thrust_frac;
  o["current_added_north_mps"] = current_north_mps;
  o["current_added_east_mps"] = current_east_mps;
  o["vessels"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < vessels.size(); ++i) {
    const VesselDraw& v = vessels[i];
    o["vessels"].push_back({{"id", i + 1},
                            {"course_deg", v.course_rad * deg},
                            {"speed_frac", v.speed_frac},
                            {"cross_track_m", v.cross_track_m},
                            {"timing_s", v.timing_s},
                            {"pivot_north_m", v.pivot_north_m},
                            {"pivot_east_m", v.pivot_east_m},
                            {"pivot_t_s", v.pivot_t_s}});
  }
  return o;
}

}  // namespace pelorus::sim_world

#include "pelorus/sbmpc/sbmpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "pelorus/marine/angles.hpp"

namespace pelorus::sbmpc {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("sbmpc: parameter '") + field + "' " + what);
}
bool fin(double v) {
  return std::isfinite(v);
}

}  // namespace

int obstacle_branches(const Params& p, double speed, double course, double sigma_u,
                      double sigma_chi, Branch out[9]) {
  if (p.branches == 1) {
    out[0] = {speed, course};
    return 1;
  }
  const double su = std::min(sigma_u, p.sigma_u_max_mps);
  const double sc = std::min(sigma_chi, p.sigma_chi_max_rad);
  const double us[3] = {std::max(0.0, speed - p.u_br1_mps - su), speed, speed + p.u_br2_mps + su};
  // NED: + is starboard, so chi_br2 (the larger, 5 deg) widens towards starboard, the
  // side a COLREGs-abiding obstacle is expected to turn to.
  const double cs[3] = {course - p.chi_br1_rad - sc, course, course + p.chi_br2_rad + sc};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) out[a * 3 + c] = {us[a], cs[c]};
  return 9;
}

void validate(const Params& p) {
  require(fin(p.sample_time_s) && p.sample_time_s > 0, "sample_time_s", "must be > 0");
  require(fin(p.horizon_s) && p.horizon_s >= p.sample_time_s, "horizon_s",
          "must be >= sample_time_s");
  require(fin(p.own_dt_s) && p.own_dt_s > 0 && p.own_dt_s <= p.sample_time_s, "own_dt_s",
          "must be in (0, sample_time_s]");
  require(!p.course_offsets_rad.empty(), "course_offsets", "must not be empty");
  for (double c : p.course_offsets_rad)
    require(fin(c) && std::abs(c) <= kPi, "course_offsets", "must be within +-180 deg");
  require(!p.speed_factors.empty(), "speed_factors", "must not be empty");
  for (double u : p.speed_factors)
    require(fin(u) && u >= 0 && u <= 2, "speed_factors", "must be within [0, 2]");
  require(fin(p.d_safe_m) && p.d_safe_m > 0, "d_safe_m", "must be > 0");
  require(fin(p.d_close_m) && p.d_close_m > p.d_safe_m, "d_close_m", "must be > d_safe_m");
  require(fin(p.d_init_m) && p.d_init_m > 0, "d_init_m", "must be > 0");
  require(fin(p.d_init_hysteresis_m) && p.d_init_hysteresis_m >= 0, "d_init_hysteresis_m",
          "must be >= 0");
  require(fin(p.k_coll) && p.k_coll >= 0, "k_coll", "must be >= 0");
  require(fin(p.p) && p.p >= 0, "p", "must be >= 0");
  require(fin(p.q) && p.q >= 0, "q", "must be >= 0");
  require(fin(p.risk_time_floor_s) && p.risk_time_floor_s > 0, "risk_time_floor_s", "must be > 0");
  require(fin(p.risk_dist_floor_m) && p.risk_dist_floor_m > 0, "risk_dist_floor_m", "must be > 0");
  require(fin(p.kappa) && p.kappa >= 0, "kappa", "must be >= 0");
  require(fin(p.kappa_tc) && p.kappa_tc >= 0, "kappa_tc", "must be >= 0");
  require(fin(p.kappa_so) && p.kappa_so >= 0, "kappa_so", "must be >= 0");
  // Angles are radians; a value above pi almost certainly is degrees by mistake.
  for (double a : {p.phi_ah_rad, p.phi_ot_rad, p.phi_ho_rad, p.phi_cr_rad, p.abaft_beam_rad})
    require(fin(a) && a > 0 && a < kPi, "phi_*", "must be an angle in (0, pi) radians");
  require(fin(p.min_obstacle_speed_mps) && p.min_obstacle_speed_mps >= 0, "min_obstacle_speed_mps",
          "must be >= 0");
  require(fin(p.stand_on_range_m) && p.stand_on_range_m >= 0, "stand_on_range_m", "must be >= 0");
  require(fin(p.stand_on_collision_weight) && p.stand_on_collision_weight >= 0 &&
              p.stand_on_collision_weight <= 1,
          "stand_on_collision_weight", "must be in [0, 1]");
  for (double k : {p.k_p, p.k_dp, p.k_chi_sb, p.k_chi_p, p.k_dchi_sb, p.k_dchi_p})
    require(fin(k) && k >= 0, "k_* (effort)", "must be >= 0");
  require(fin(p.k_apparent) && p.k_apparent >= 0, "k_apparent", "must be >= 0");
  require(fin(p.min_apparent_offset_rad) && p.min_apparent_offset_rad >= 0 &&
              p.min_apparent_offset_rad <= kPi / 2,
          "min_apparent_offset", "must be in [0, 90] deg");
  require(fin(p.k_ground) && p.k_ground >= 0, "k_ground", "must be >= 0");
  require(fin(p.d_ground_m) && p.d_ground_m > 0, "d_ground_m", "must be > 0");
  require(fin(p.q_ground) && p.q_ground >= 0, "q_ground", "must be >= 0");
  require(p.branches == 1 || p.branches == 9, "branches", "must be 1 or 9");
  require(fin(p.u_br1_mps) && p.u_br1_mps >= 0, "u_br1_mps", "must be >= 0");
  require(fin(p.u_br2_mps) && p.u_br2_mps >= 0, "u_br2_mps", "must be >= 0");
  require(fin(p.chi_br1_rad) && p.chi_br1_rad >= 0 && p.chi_br1_rad < kPi / 2, "chi_br1",
          "must be in [0, 90) deg");
  require(fin(p.chi_br2_rad) && p.chi_br2_rad >= 0 && p.chi_br2_rad < kPi / 2, "chi_br2",
          "must be in [0, 90) deg");
  require(fin(p.sigma_u_max_mps) && p.sigma_u_max_mps >= 0, "sigma_u_max_mps", "must be >= 0");
  require(fin(p.sigma_chi_max_rad) && p.sigma_chi_max_rad >= 0 && p.sigma_chi_max_rad < kPi / 2,
          "sigma_chi_max", "must be in [0, 90) deg");
  require(fin(p.min_age_s) && p.min_age_s >= 0, "min_age_s", "must be >= 0");
  require(p.threads >= 1 && p.threads <= 64, "threads", "must be in [1, 64]");
}

Sbmpc::Sbmpc(const Params& params, const marine::VesselParams& vessel)
    : p_((validate(params), params)), th_(p_), model_(vessel), autopilot_(vessel) {
  pcfg_.dt = p_.own_dt_s;
  pcfg_.horizon = p_.horizon_s;
  pcfg_.output_interval = p_.sample_time_s;
  pcfg_.steady.enabled = p_.own_steady_state;
  n_ = marine::prediction_sample_count(pcfg_);
  // The grid order is the tie-break order's fallback only; see choose below.
  for (double u : p_.speed_factors)
    for (double c : p_.course_offsets_rad) {
      if (c == 0.0 && u == 1.0) nominal_ = static_cast<int>(beh_.size());
      beh_.push_back({c, u});
    }
  const size_t nb = beh_.size();
  for (auto* v : {&on_, &oe_, &ovn_, &ove_, &odn_, &ode_, &osp_}) v->assign(nb * n_, 0.0);
  scratch_.resize(nb * n_);
  gcost_.assign(nb, 0.0);
  fcost_.assign(nb, 0.0);
}

void Sbmpc::sort_diag() {
  std::stable_sort(out_.obstacles.begin(), out_.obstacles.end(),
                   [](const ObstacleDiag& a, const ObstacleDiag& b) { return a.id < b.id; });
}

void Sbmpc::reset() {
  latched_.clear();
  so_ended_.clear();
  chi_last_ = 0;
  u_last_ = 1;
  active_ = false;
}

void Sbmpc::predict(size_t k, const DecisionInput& in) {
  std::span<marine::PredictionSample> out(scratch_.data() + k * n_, n_);
  // Stop behaviours and every behaviour once settled take libs/marine's steady-state
  // path (pcfg_.steady), so no special case here.
  size_t got = 0;
  if (in.los && !in.los->empty())
    got = marine::predict_own_ship(model_, autopilot_, in.own, *in.los, beh_[k].chi, beh_[k].u,
                                   pcfg_, out);
  else
    got =
        marine::predict_own_ship_course_hold(model_, autopilot_, in.own, in.hold.course_rad,
                                             in.hold.speed_mps, beh_[k].chi, beh_[k].u, pcfg_, out);
  const size_t base = k * n_;
  double last_heading = std::numeric_limits<double>::quiet_NaN(), ch = 1, sh = 0;
  for (size_t j = 0; j < n_; ++j) {
    const marine::PredictionSample& s = out[std::min(j, got ? got - 1 : 0)];
    on_[base + j] = s.north;
    oe_[base + j] = s.east;
    ovn_[base + j] = s.v_north;
    ove_[base + j] = s.v_east;
    osp_[base + j] = s.speed;
    // Direction of motion for the COLREGs geometry: course over ground (the unit
    // velocity), or the heading when nearly stopped (the course of a drifting hull is
    // noise); a settled prediction repeats the heading, so its sin/cos are reused.
    if (s.speed > 0.25) {
      odn_[base + j] = s.v_north / s.speed;
      ode_[base + j] = s.v_east / s.speed;
    } else {
      if (s.heading != last_heading) {
        last_heading = s.heading;
        ch = std::cos(s.heading);
        sh = std::sin(s.heading);
      }
      odn_[base + j] = ch;
      ode_[base + j] = sh;
    }
  }
  // Effort and grounding depend only on the behaviour.
  fcost_[k] = effort_cost(p_, beh_[k].chi, beh_[k].u, chi_last_, u_last_);
  double g = 0;
  if (!ground_.empty()) {
    for (size_t j = 1; j < n_; ++j) {
      const double t = double(j) * p_.sample_time_s;
      double d = ground_.distance(on_[base + j], oe_[base + j], p_.d_ground_m);
      if (ground_.crosses(on_[base + j - 1], oe_[base + j - 1], on_[base + j], oe_[base + j]))
        d = 0;
      g = std::max(g, grounding_risk(p_, d, t));
    }
  }
  gcost_[k] = g;
}

void Sbmpc::evaluate(size_t k) {
  const size_t base = k * n_;
  const double* on = &on_[base];
  const double* oe = &oe_[base];
  const double* odn = &odn_[base];
  const double* ode = &ode_[base];
  const double* osp = &osp_[base];
  const double ts = p_.sample_time_s;
  const double inv_ts2 = 1.0 / (ts * ts);
  const double dclose2 = p_.d_close_m * p_.d_close_m;
  const double chi = beh_[k].chi;
  const size_t no = pre_.size();
  for (size_t i = 0; i < no; ++i) {
    const Pre& o = pre_[i];
    Acc a{0, 0, 0, 0};
    for (int b = 0; b < o.nb; ++b) {
      const double vn = o.vn[b], ve = o.ve[b];
      double r0n = o.n0 - on[0], r0e = o.e0 - oe[0];
      double d0sq = r0n * r0n + r0e * r0e;
      const bool cull = o.cull_ok[b];
      for (size_t j = 1; j < n_; ++j) {
        const double t = double(j) * ts;
        const double r1n = o.n0 + vn * t - on[j];
        const double r1e = o.e0 + ve * t - oe[j];
        const double d1sq = r1n * r1n + r1e * r1e;
        if (cull && d1sq > dclose2 && d0sq > dclose2) {
          // Both ends outside d_close and the chord too short to reach d_safe_i.
          r0n = r1n;
          r0e = r1e;
          d0sq = d1sq;
          continue;
        }
        double c = 0;
        // Closest point inside the interval (relative motion is linear between samples).
        const double dn = r1n - r0n, de = r1e - r0e;
        const double l2 = dn * dn + de * de;
        double s = 0;
        if (l2 > 0) s = std::clamp(-(r0n * dn + r0e * de) / l2, 0.0, 1.0);
        const double mn = r0n + s * dn, me = r0e + s * de;
        const double dmin_sq = mn * mn + me * me;
        if (dmin_sq <= o.d_safe_sq) {
          const double risk =
              collision_risk(p_, std::sqrt(dmin_sq), (double(j - 1) + s) * ts, o.d_safe);
          // Mean relative velocity over the interval = chord / T_s.
          c = o.l * o.w_coll * collision_cost(p_, l2 * inv_ts2) * risk;
        }
        double mu = 0, tau = 0;
        if (d1sq < dclose2) {
          const OwnKinematics own{odn[j], ode[j], osp[j]};
          const Relative rel{r1n, r1e, vn, ve, o.sp[b]};
          const EncounterFlags f = encounter_flags_fast(th_, own, rel, std::sqrt(d1sq));
          if (colregs_violation(f)) mu = p_.kappa;
          if (transition(o.s0, o.sb0, f, chi, chi_last_)) tau = p_.kappa_tc;
        }
        const double h = c + mu + tau;
        if (h > a.total) a.total = h;
        if (c > a.coll) a.coll = c;
        if (mu > a.colregs) a.colregs = mu;
        if (tau > a.trans) a.trans = tau;
        r0n = r1n;
        r0e = r1e;
        d0sq = d1sq;
      }
    }
    // Stand-on term is constant over time, so it adds after the max.
    const bool manoeuvre = beh_[k].chi != 0.0 || beh_[k].u != 1.0;
    if (o.stand_on && manoeuvre) {
      a.total += o.mu_so;
      a.colregs = std::max(a.colregs, o.mu_so);
    }
    acc_[k * no + i] = a;
  }
}

void Sbmpc::run_all(const DecisionInput& in) {
  const size_t nb = beh_.size();
  auto work = [&](size_t first, size_t stride) {
    for (size_t k = first; k < nb; k += stride) {
      if (!(nominal_done_ && int(k) == nominal_)) predict(k, in);
      evaluate(k);
    }
  };
  const size_t nt = std::min<size_t>(static_cast<size_t>(p_.threads), nb);
  if (nt <= 1) {
    work(0, 1);
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(nt - 1);
  for (size_t t = 1; t < nt; ++t) pool.emplace_back(work, t, nt);
  work(0, nt);
  for (auto& th : pool) th.join();
}

const Decision& Sbmpc::decide(const DecisionInput& in) {
  const marine::VesselState& s = in.own;
  if (!fin(s.north) || !fin(s.east) || !fin(s.heading) || !fin(s.u) || !fin(s.v) || !fin(s.r))
    throw std::invalid_argument("sbmpc: own-ship state is not finite");
  out_.warnings.clear();
  out_.behaviours.clear();
  out_.obstacles.clear();

  // ---- sanitise and order the obstacles (order must never matter) -----------------
  std::vector<ObstacleInput> obs;
  obs.reserve(in.obstacles.size());
  for (ObstacleInput o : in.obstacles) {
    if (!fin(o.north_m) || !fin(o.east_m) || !fin(o.speed_mps) || !fin(o.course_rad)) {
      out_.warnings.push_back("obstacle " + std::to_string(o.id) +
                              " rejected: non-finite position, speed or course");
      continue;
    }
    if (o.speed_mps < 0) {
      out_.warnings.push_back("obstacle " + std::to_string(o.id) + " negative speed: reversed");
      o.speed_mps = -o.speed_mps;
      o.course_rad += kPi;
    }
    if (!fin(o.length_m) || o.length_m < 0) {
      out_.warnings.push_back("obstacle " + std::to_string(o.id) + " length invalid: using 0");
      o.length_m = 0;
    }
    if (!fin(o.sigma_speed_mps) || o.sigma_speed_mps < 0) o.sigma_speed_mps = p_.sigma_u_max_mps;
    if (!fin(o.sigma_course_rad) || o.sigma_course_rad < 0)
      o.sigma_course_rad = p_.sigma_chi_max_rad;
    if (!fin(o.loss_factor) || o.loss_factor < 0 || o.loss_factor > 1) {
      out_.warnings.push_back("obstacle " + std::to_string(o.id) + " loss factor " +
                              std::to_string(o.loss_factor) + " clamped to [0, 1]");
      o.loss_factor = fin(o.loss_factor) ? std::clamp(o.loss_factor, 0.0, 1.0) : 1.0;
    }
    obs.push_back(o);
  }
  std::sort(obs.begin(), obs.end(), [](const ObstacleInput& a, const ObstacleInput& b) {
    if (a.id != b.id) return a.id < b.id;
    if (a.north_m != b.north_m) return a.north_m < b.north_m;
    return a.east_m < b.east_m;
  });

  // ---- activation: the closest of ALL obstacles, with hysteresis -------------------
  double r_min = std::numeric_limits<double>::infinity();
  for (const auto& o : obs)
    if (o.age_s >= p_.min_age_s)
      r_min = std::min(r_min, std::hypot(o.north_m - s.north, o.east_m - s.east));
  if (!active_ && r_min < p_.d_init_m) active_ = true;
  if (active_ && !(r_min <= p_.d_init_m + p_.d_init_hysteresis_m)) active_ = false;

  // ---- own kinematics now, situations at t0 -----------------------------------------
  const marine::GroundVelocity gv = marine::ground_velocity(s);
  const double dir0 = gv.speed > 0.25 ? gv.course : s.heading;
  const OwnKinematics own0{std::cos(dir0), std::sin(dir0), gv.speed};
  pre_.clear();
  young_.clear();
  for (const auto& o : obs) {
    if (!(o.age_s >= p_.min_age_s)) {
      young_.push_back(o);
      continue;
    }
    Pre pr{};
    pr.id = o.id;
    pr.l = o.loss_factor;
    pr.n0 = o.north_m;
    pr.e0 = o.east_m;
    pr.d_safe = p_.d_safe_m + 0.5 * o.length_m;
    pr.d_safe_sq = pr.d_safe * pr.d_safe;
    const double vn = o.speed_mps * std::cos(o.course_rad),
                 ve = o.speed_mps * std::sin(o.course_rad);
    const Relative rel0{o.north_m - s.north, o.east_m - s.east, vn, ve, o.speed_mps};
    if (passed(p_, own0, rel0)) {
      pr.s0 = Situation::kNone;
      latched_.erase(o.id);
    } else if (auto it = latched_.find(o.id); it != latched_.end()) {
      pr.s0 = it->second;
    } else {
      pr.s0 = classify(p_, own0, rel0);
      if (pr.s0 != Situation::kNone && active_) latched_[o.id] = pr.s0;
    }
    pr.sb0 = encounter_flags(p_, own0, rel0).starboard;
    const double range0 = std::hypot(rel0.r_n, rel0.r_e);
    // Rule 17 candidates; decided below once the nominal own trajectory is known.
    pr.range0 = range0;
    pr.so_candidate = p_.stand_on_range_m > 0 &&
                      (pr.s0 == Situation::kCrossingFromPort || pr.s0 == Situation::kOvertaken) &&
                      !so_ended_.count(o.id);
    pr.stand_on = pr.so_candidate && range0 > p_.stand_on_range_m;
    pr.w_coll = 1.0;
    pr.mu_so = p_.kappa_so;
    Branch br[9];
    pr.nb =
        obstacle_branches(p_, o.speed_mps, o.course_rad, o.sigma_speed_mps, o.sigma_course_rad, br);
    for (int b = 0; b < pr.nb; ++b) {
      pr.vn[b] = br[b].speed_mps * std::cos(br[b].course_rad);
      pr.ve[b] = br[b].speed_mps * std::sin(br[b].course_rad);
      pr.sp[b] = br[b].speed_mps;
    }
    pre_.push_back(pr);
  }

  for (const auto& o : young_) {
    ObstacleDiag d;
    d.id = o.id;
    d.range_m = std::hypot(o.north_m - s.north, o.east_m - s.east);
    d.bearing_rad = std::atan2(o.east_m - s.east, o.north_m - s.north);
    d.loss_factor = o.loss_factor;
    d.young = true;
    d.cpa_m = std::numeric_limits<double>::infinity();
    out_.obstacles.push_back(d);
  }

  // Forget roles of obstacles no longer listed.
  for (auto it = latched_.begin(); it != latched_.end();) {
    bool present = false;
    for (const auto& pr : pre_) present |= pr.id == it->first;
    it = present ? std::next(it) : latched_.erase(it);
  }

  for (auto it = so_ended_.begin(); it != so_ended_.end();) {
    bool present = false;
    for (const auto& pr : pre_) present |= pr.id == *it && pr.s0 != Situation::kNone;
    it = present ? std::next(it) : so_ended_.erase(it);
  }

  if (!active_) {
    so_ended_.clear();
    latched_.clear();
    chi_last_ = 0;
    u_last_ = 1;
    out_.active = false;
    out_.chosen = nominal_;
    out_.course_offset_rad = 0;
    out_.speed_factor = 1;
    for (const auto& pr : pre_) {
      ObstacleDiag d;
      d.id = pr.id;
      d.situation = pr.s0;
      d.range_m = std::hypot(pr.n0 - s.north, pr.e0 - s.east);
      d.bearing_rad = std::atan2(pr.e0 - s.east, pr.n0 - s.north);
      d.loss_factor = pr.l;
      d.stand_on = pr.stand_on;
      d.cpa_m = std::numeric_limits<double>::infinity();
      out_.obstacles.push_back(d);
    }
    sort_diag();
    return out_;
  }

  // The skip test in evaluate() is exact only if no interval chord can reach d_safe_i
  // from outside d_close: chord <= (|v_i| + max own speed) T_s.
  const double u_own_max = std::max(model_.max_surge_speed(), gv.speed) * 1.2 + 1.0;
  for (auto& pr : pre_)
    for (int b = 0; b < pr.nb; ++b) {
      const double chord = (pr.sp[b] + u_own_max) * p_.sample_time_s;
      pr.cull_ok[b] = chord * chord <= 4.0 * (p_.d_close_m * p_.d_close_m - pr.d_safe_sq);
    }

  // Rule 17 (stand-on): the give-way vessel is expected to act. Keep course and speed
  // while it is far, or while its present motion (nominal branch) already passes clear of
  // our nominal trajectory (behaviour (0, 1), predicted first). Judging by our nominal
  // plan, not our current manoeuvre, matters: a manoeuvre that clears would otherwise
  // switch the role back on and the plan would chatter. Once a stand-on ends for an
  // obstacle it stays ended for the encounter.
  nominal_done_ = false;
  if (nominal_ >= 0) {
    predict(size_t(nominal_), in);
    nominal_done_ = true;
  }
  for (auto& pr : pre_) {
    if (pr.so_candidate && !pr.stand_on && nominal_done_) {
      const size_t base = size_t(nominal_) * n_;
      const int nom = pr.nb == 9 ? 4 : 0;
      double cpa = std::numeric_limits<double>::infinity();
      double r0n = pr.n0 - on_[base], r0e = pr.e0 - oe_[base];
      for (size_t j = 1; j < n_; ++j) {
        const double t = double(j) * p_.sample_time_s;
        const double r1n = pr.n0 + pr.vn[nom] * t - on_[base + j];
        const double r1e = pr.e0 + pr.ve[nom] * t - oe_[base + j];
        cpa = std::min(cpa, interval_cpa(r0n, r0e, r1n, r1e).d);
        r0n = r1n;
        r0e = r1e;
      }
      pr.stand_on = cpa > pr.d_safe;
    }
    if (pr.so_candidate && !pr.stand_on) so_ended_.insert(pr.id);
    pr.w_coll = pr.stand_on ? p_.stand_on_collision_weight : 1.0;
  }

  acc_.resize(beh_.size() * pre_.size());
  run_all(in);

  // ---- serial reduction in behaviour order: deterministic whatever the threads -----
  const size_t no = pre_.size();
  out_.behaviours.resize(beh_.size());
  for (size_t k = 0; k < beh_.size(); ++k) {
    BehaviourCost& bc = out_.behaviours[k];
    bc = BehaviourCost{};
    bc.course_offset_rad = beh_[k].chi;
    bc.speed_factor = beh_[k].u;
    double worst = 0;
    for (size_t i = 0; i < no; ++i) {
      const Acc& a = acc_[k * no + i];
      // Strictly greater: on a tie the lower id (obstacles are sorted) is reported.
      if (a.total > worst) {
        worst = a.total;
        bc.worst_obstacle = pre_[i].id;
        bc.worst_valid = true;
      }
      bc.collision = std::max(bc.collision, a.coll);
      bc.colregs = std::max(bc.colregs, a.colregs);
      bc.transitional = std::max(bc.transitional, a.trans);
    }
    bc.effort = fcost_[k];
    bc.grounding = gcost_[k];
    bc.total = worst + bc.effort + bc.grounding;
  }
  auto better = [&](size_t a, size_t b) {
    const BehaviourCost& x = out_.behaviours[a];
    const BehaviourCost& y = out_.behaviours[b];
    if (x.total != y.total) return x.total < y.total;
    const double ax = std::abs(x.course_offset_rad), ay = std::abs(y.course_offset_rad);
    if (ax != ay) return ax < ay;
    if ((x.course_offset_rad >= 0) != (y.course_offset_rad >= 0)) return x.course_offset_rad >= 0;
    return x.speed_factor > y.speed_factor;
  };
  size_t best = 0;
  for (size_t k = 1; k < beh_.size(); ++k) {
    if (!std::isfinite(out_.behaviours[k].total)) continue;
    if (!std::isfinite(out_.behaviours[best].total) || better(k, best)) best = k;
  }
  if (!std::isfinite(out_.behaviours[best].total)) {
    // Cannot happen with sanitised inputs; documented fallback: keep the last one.
    out_.warnings.push_back("all behaviour costs non-finite: keeping the last command");
    out_.active = true;
    out_.course_offset_rad = chi_last_;
    out_.speed_factor = u_last_;
    out_.chosen = -1;
    return out_;
  }
  out_.active = true;
  out_.chosen = static_cast<int>(best);
  out_.course_offset_rad = beh_[best].chi;
  out_.speed_factor = beh_[best].u;

  // Per-obstacle diagnostics for the chosen behaviour: nominal-branch CPA over the
  // whole horizon (interval-exact).
  const size_t base = best * n_;
  for (size_t i = 0; i < no; ++i) {
    const Pre& pr = pre_[i];
    ObstacleDiag d;
    d.id = pr.id;
    d.situation = pr.s0;
    d.branches = static_cast<uint32_t>(pr.nb);
    d.range_m = std::hypot(pr.n0 - s.north, pr.e0 - s.east);
    d.bearing_rad = std::atan2(pr.e0 - s.east, pr.n0 - s.north);
    d.cost = acc_[best * no + i].total;
    d.loss_factor = pr.l;
    d.stand_on = pr.stand_on;
    const int nom = pr.nb == 9 ? 4 : 0;
    double cpa = std::numeric_limits<double>::infinity(), tcpa = 0;
    double r0n = pr.n0 - on_[base], r0e = pr.e0 - oe_[base];
    for (size_t j = 1; j < n_; ++j) {
      const double t = double(j) * p_.sample_time_s;
      const double r1n = pr.n0 + pr.vn[nom] * t - on_[base + j];
      const double r1e = pr.e0 + pr.ve[nom] * t - oe_[base + j];
      const IntervalCpa c = interval_cpa(r0n, r0e, r1n, r1e);
      if (c.d < cpa) {
        cpa = c.d;
        tcpa = (double(j - 1) + c.s) * p_.sample_time_s;
      }
      r0n = r1n;
      r0e = r1e;
    }
    d.cpa_m = cpa;
    d.tcpa_s = tcpa;
    out_.obstacles.push_back(d);
  }
  sort_diag();
  chi_last_ = out_.course_offset_rad;
  u_last_ = out_.speed_factor;
  return out_;
}

}  // namespace pelorus::sbmpc

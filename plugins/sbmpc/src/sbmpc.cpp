#include "pelorus/sbmpc/sbmpc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "pelorus/marine/angles.hpp"
#include "pelorus/sbmpc/cost_kernel.hpp"

namespace pelorus::sbmpc {
namespace {

void require(bool ok, const char* field, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("sbmpc: parameter '") + field + "' " + what);
}
bool fin(double v) {
  return std::isfinite(v);
}

// Bounding boxes of samples 4w .. 4w+4 (clipped) of one trajectory, per box block w
// (cost_kernel.hpp); out holds 4 arrays of `stride`.
void block_boxes(const double* n, const double* e, size_t count, double* out, size_t stride) {
  const size_t nblk = kernel::box_blocks(count);
  for (size_t w = 0; w < nblk; ++w) {
    const size_t a = kernel::kBoxIntervals * w;
    const size_t b = std::min(a + kernel::kBoxIntervals, count - 1);
    double lo_n = n[a], hi_n = n[a], lo_e = e[a], hi_e = e[a];
    for (size_t j = a + 1; j <= b; ++j) {
      lo_n = std::min(lo_n, n[j]);
      hi_n = std::max(hi_n, n[j]);
      lo_e = std::min(lo_e, e[j]);
      hi_e = std::max(hi_e, e[j]);
    }
    out[w] = lo_n;
    out[stride + w] = hi_n;
    out[2 * stride + w] = lo_e;
    out[3 * stride + w] = hi_e;
  }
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
  require(fin(p.stand_on_tcpa_s) && p.stand_on_tcpa_s >= 0, "stand_on_tcpa_s", "must be >= 0");
  require(fin(p.successor_gate_m) && p.successor_gate_m >= 0, "successor_gate_m", "must be >= 0");
  require(fin(p.give_way_action_tcpa_s) && p.give_way_action_tcpa_s >= 0, "give_way_action_tcpa_s",
          "must be >= 0");
  require(fin(p.switch_margin) && p.switch_margin >= 0, "switch_margin", "must be >= 0");
  require(fin(p.best_aid_margin_m) && p.best_aid_margin_m >= 0, "best_aid_margin_m",
          "must be >= 0");
  require(p.threads >= 1 && p.threads <= 64, "threads", "must be in [1, 64]");
}

Sbmpc::Sbmpc(const Params& params, const marine::VesselParams& vessel)
    : p_((validate(params), params)), th_(p_), model_(vessel), autopilot_(vessel) {
  pcfg_.dt = p_.own_dt_s;
  pcfg_.horizon = p_.horizon_s;
  pcfg_.output_interval = p_.sample_time_s;
  pcfg_.steady.enabled = p_.own_steady_state;
  pcfg_.steady.quasi_steady = p_.own_quasi_steady;
  n_ = marine::prediction_sample_count(pcfg_);
  // The grid order is the tie-break order's fallback only; see choose below.
  for (double u : p_.speed_factors)
    for (double c : p_.course_offsets_rad) {
      if (c == 0.0 && u == 1.0) nominal_ = static_cast<int>(beh_.size());
      beh_.push_back({c, u});
    }
  const size_t nb = beh_.size();
  // Padded: the cost kernel reads whole lanes past a behaviour's last sample.
  for (auto* v : {&on_, &oe_, &ovn_, &ove_, &odn_, &ode_, &osp_})
    v->assign(nb * n_ + kernel::kPad, 0.0);
  scratch_.resize(nb * n_);
  boxstride_ = kernel::box_stride(n_);
  obox_.assign(4 * nb * boxstride_, 0.0);
  gcost_.assign(nb, 0.0);
  fcost_.assign(nb, 0.0);
  set_cost_kernel(CostKernel::kAuto);
}

bool Sbmpc::set_cost_kernel(CostKernel k) {
  if (k == CostKernel::kAuto)
    k = kernel::have_avx2()   ? CostKernel::kAvx2
        : kernel::have_sse2() ? CostKernel::kSse2
                              : CostKernel::kPortable;
  switch (k) {
    case CostKernel::kReference:
      kfn_ = nullptr;
      break;
    case CostKernel::kPortable:
      kfn_ = kernel::obstacle_cost_scalar;
      break;
    case CostKernel::kSse2:
      if (!kernel::have_sse2()) return false;
      kfn_ = kernel::obstacle_cost_sse2;
      break;
    case CostKernel::kAvx2:
      if (!kernel::have_avx2()) return false;
      kfn_ = kernel::obstacle_cost_avx2;
      break;
    default:
      return false;
  }
  kernel_ = k;
  return true;
}

void Sbmpc::sort_diag() {
  std::stable_sort(out_.obstacles.begin(), out_.obstacles.end(),
                   [](const ObstacleDiag& a, const ObstacleDiag& b) { return a.id < b.id; });
}

const char* to_string(DecisionMode m) {
  switch (m) {
    case DecisionMode::kInactive:
      return "inactive";
    case DecisionMode::kCost:
      return "cost";
    case DecisionMode::kHeld:
      return "held";
    case DecisionMode::kCommitted:
      return "committed";
    case DecisionMode::kCourseChange:
      return "course-change";
    case DecisionMode::kEmergency:
      return "emergency";
    case DecisionMode::kStandOn:
      return "stand-on";
    case DecisionMode::kRequired:
      return "action-required";
  }
  return "?";
}

int Sbmpc::find_behaviour(double chi, double u) const {
  for (size_t k = 0; k < beh_.size(); ++k)
    if (beh_[k].chi == chi && beh_[k].u == u) return static_cast<int>(k);
  return -1;
}

void Sbmpc::reset() {
  latched_.clear();
  doubt_sb_.clear();
  so_ended_.clear();
  inside_.clear();
  committed_ = false;
  commit_k_ = -1;
  commit_ids_.clear();
  commit_watch_.clear();
  side_ = 0;
  chi_last_ = 0;
  u_last_ = 1;
  active_ = false;
  seen_.clear();
  superseded_.clear();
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
  if (kfn_) block_boxes(&on_[base], &oe_[base], n_, &obox_[4 * k * boxstride_], boxstride_);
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

namespace {

// Collision term of one interval inside d_safe_i for the cost kernel: the same
// expression as in evaluate_reference, with lw = l_i * (keep ? w_coll : 1).
struct CollisionCtx {
  const Params* p;
  double lw, inv_ts2, ts, d_safe;
};
void add_collision(void* ctx, kernel::BranchAcc& acc, size_t j, double s, double l2, double dmin_sq,
                   double mu, double tau) {
  const CollisionCtx& cx = *static_cast<const CollisionCtx*>(ctx);
  const double dmin = std::sqrt(dmin_sq);
  const double risk = collision_risk(*cx.p, dmin, (double(j - 1) + s) * cx.ts, cx.d_safe);
  const double c = cx.lw * collision_cost(*cx.p, l2 * cx.inv_ts2) * risk;
  const double h = c + mu + tau;
  if (h > acc.total) acc.total = h;
  if (c > acc.coll) acc.coll = c;
}

}  // namespace

// The cost loop of evaluate_reference, one call of the kernel per (obstacle, branch).
void Sbmpc::evaluate(size_t k) {
  if (!kfn_) {
    evaluate_reference(k);
    return;
  }
  const size_t base = k * n_;
  const double ts = p_.sample_time_s;
  const double chi = beh_[k].chi;
  const size_t no = pre_.size();
  const bool keep = int(k) == nominal_;
  const double inf = std::numeric_limits<double>::infinity();
  kernel::ObstacleIn in{};
  in.on = &on_[base];
  in.oe = &oe_[base];
  in.odn = &odn_[base];
  in.ode = &ode_[base];
  in.osp = &osp_[base];
  const double* ob = &obox_[4 * k * boxstride_];
  in.olo_n = ob;
  in.ohi_n = ob + boxstride_;
  in.olo_e = ob + 2 * boxstride_;
  in.ohi_e = ob + 3 * boxstride_;
  in.n = n_;
  in.dclose2 = p_.d_close_m * p_.d_close_m;
  in.ts = ts;
  // Boxes farther apart than d_close + 1 cm: every sample beyond d_close even after the
  // rounding of the relative position and its square (~1e-10 m at these ranges).
  in.box_thr = (p_.d_close_m + 0.01) * (p_.d_close_m + 0.01);
  in.cos_ah = th_.cos_ah;
  in.cos_abaft = th_.cos_abaft;
  in.collision = add_collision;
  for (size_t i = 0; i < no; ++i) {
    const Pre& o = pre_[i];
    kernel::BranchAcc acc{0, 0, 0, 0, inf, inf, 0};
    // As in evaluate_reference: no COLREGs obligation while standing on or once passed.
    const double w_rule = o.stand_on || o.passed0 ? 0.0 : 1.0;
    CollisionCtx cx{&p_, o.l * (keep ? o.w_coll : 1.0), 1.0 / (ts * ts), ts, o.d_safe};
    in.ctx = &cx;
    in.d_safe_sq = o.d_safe_sq;
    in.branch = &kbr_[9 * i];
    in.branches = o.nb;
    in.nominal = o.nb == 9 ? 4 : 0;
    in.rules = w_rule > 0.0;
    in.mu = w_rule * p_.kappa;
    in.tau = w_rule * p_.kappa_tc;
    // transition() reduced to the side of the obstacle at the sample.
    switch (o.s0) {
      case Situation::kOvertaking:
      case Situation::kOvertaken:
        in.trans_mode = o.sb0 ? kernel::kPort : kernel::kStarboard;
        break;
      case Situation::kCrossingFromStarboard:
        in.trans_mode = chi < chi_last_ ? kernel::kStarboard : kernel::kNever;
        break;
      case Situation::kHeadOn:
        in.trans_mode = !o.sb0 ? kernel::kStarboard : kernel::kNever;
        break;
      default:
        in.trans_mode = kernel::kNever;
    }
    kfn_(in, acc);
    Acc a{acc.total,
          acc.coll,
          acc.colregs,
          acc.trans,
          std::sqrt(acc.cpa_all_sq),
          std::sqrt(acc.cpa_nom_sq),
          acc.tcpa_nom};
    const bool manoeuvre = beh_[k].chi != 0.0 || beh_[k].u != 1.0;
    if (o.stand_on && manoeuvre) {
      a.total += o.mu_so;
      a.colregs = std::max(a.colregs, o.mu_so);
    }
    acc_[k * no + i] = a;
  }
}

void Sbmpc::evaluate_reference(size_t k) {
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
  const bool keep = int(k) == nominal_;
  for (size_t i = 0; i < no; ++i) {
    const Pre& o = pre_[i];
    const double inf = std::numeric_limits<double>::infinity();
    Acc a{0, 0, 0, 0, inf, inf, 0};
    // Closest approaches are tracked squared (sqrt is monotonic and correctly rounded, so
    // the root of the minimum is the minimum of the roots) and rooted once at the end.
    double cpa_all_sq = inf, cpa_nom_sq = inf;
    const int nom_b = o.nb == 9 ? 4 : 0;
    // Rule 17(a)(i): while standing on, the obstacle's give-way is expected, so it adds
    // nothing to keeping course and speed (and kappa_so to everything else, below).
    // A passed obstacle (range opening, outside d_safe) has no COLREGs obligation left:
    // without this, a vessel that crossed ahead from port and is now on our starboard bow
    // satisfied Johansen's "SB and CR" predicate and a port turn was bought to shed kappa.
    const double w_rule = o.stand_on || o.passed0 ? 0.0 : 1.0;
    // A jump needs the range beyond d_close + one step.
    double step_skip_sq[9];
    for (int b = 0; b < o.nb; ++b)
      step_skip_sq[b] = (p_.d_close_m + o.step[b]) * (p_.d_close_m + o.step[b]);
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
          // Both ends outside d_close and the chord too short to reach d_safe_i. The range
          // changes by at most o.step[b] per sample, so the next m samples are outside
          // d_close too and their intervals would be skipped here as well: jump over them
          // (the first interval evaluated again is the same as without the jump).
          if (d1sq > step_skip_sq[b]) {
            const double x = (std::sqrt(d1sq) - p_.d_close_m) / o.step[b];
            size_t m = static_cast<size_t>(x);
            if (double(m) >= x && m > 0) --m;
            if (m > 0) {
              j = std::min(j + m, n_ - 1);
              const double tj = double(j) * ts;
              r0n = o.n0 + vn * tj - on[j];
              r0e = o.e0 + ve * tj - oe[j];
              d0sq = r0n * r0n + r0e * r0e;
              continue;
            }
          }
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
        if (dmin_sq < cpa_all_sq) cpa_all_sq = dmin_sq;
        if (b == nom_b && dmin_sq < cpa_nom_sq) {
          cpa_nom_sq = dmin_sq;
          a.tcpa_nom = (double(j - 1) + s) * ts;
        }
        if (dmin_sq <= o.d_safe_sq) {
          const double dmin = std::sqrt(dmin_sq);
          const double risk = collision_risk(p_, dmin, (double(j - 1) + s) * ts, o.d_safe);
          // Mean relative velocity over the interval = chord / T_s.
          // A stand-on vessel's collision cost is waived only for keeping course and speed
          // (its give-way is expected against that); a manoeuvre made for another reason
          // must not steer into it.
          c = o.l * (keep ? o.w_coll : 1.0) * collision_cost(p_, l2 * inv_ts2) * risk;
        }
        double mu = 0, tau = 0;
        // With w_rule = 0 both terms are 0 whatever the predicates say.
        if (w_rule > 0.0 && d1sq < dclose2) {
          const OwnKinematics own{odn[j], ode[j], osp[j]};
          const Relative rel{r1n, r1e, vn, ve, o.sp[b]};
          const EncounterFlags f = encounter_flags_fast(th_, own, rel, std::sqrt(d1sq));
          if (colregs_violation(f)) mu = w_rule * p_.kappa;
          if (transition(o.s0, o.sb0, f, chi, chi_last_)) tau = w_rule * p_.kappa_tc;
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
    a.cpa_all = std::sqrt(cpa_all_sq);
    a.cpa_nom = std::sqrt(cpa_nom_sq);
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

  // ---- d_init gate per obstacle: considered once inside d_init, until beyond d_init +
  // hysteresis again (a track first seen far away, e.g. a false one at 5 km, has no say
  // until it is as close as a vessel that activates the planner) --------------------
  std::vector<ObstacleInput> far;
  if (p_.gate_obstacles_at_d_init) {
    std::set<uint64_t> present;
    std::vector<ObstacleInput> near;
    near.reserve(obs.size());
    for (const auto& o : obs) {
      present.insert(o.id);
      const double rng = std::hypot(o.north_m - s.north, o.east_m - s.east);
      if (o.age_s >= p_.min_age_s && rng < p_.d_init_m) inside_.insert(o.id);
      if (!(rng <= p_.d_init_m + p_.d_init_hysteresis_m)) inside_.erase(o.id);
      if (o.age_s >= p_.min_age_s && !inside_.count(o.id))
        far.push_back(o);
      else
        near.push_back(o);
    }
    for (auto it = inside_.begin(); it != inside_.end();)
      it = present.count(*it) ? std::next(it) : inside_.erase(it);
    obs.swap(near);
  }

  // ---- track continuity: a new id where a considered track was lost is the same vessel
  // (the radar tracker re-initiates a track after missed scans; the old one is kept lost
  // by the obstacle manager). Without this the new id released the commitment, got a
  // fresh role and lifted the single-vessel no-reversal filter.
  superseded_.clear();
  if (p_.successor_gate_m > 0 && !seen_.empty()) {
    for (const auto& o : obs) {
      if (!(o.age_s >= p_.min_age_s) || seen_.count(o.id)) continue;
      uint64_t pred = 0;
      bool found = false;
      double best = p_.successor_gate_m;
      for (const auto& [id, sn] : seen_) {
        const ObstacleInput* now = nullptr;
        for (const auto& q : obs)
          if (q.id == id) now = &q;
        if (now && !(now->loss_factor < 1.0)) continue;  // still tracked: another vessel
        const double d = now ? std::hypot(o.north_m - now->north_m, o.east_m - now->east_m)
                             : std::hypot(o.north_m - sn.n, o.east_m - sn.e);
        if (d < best) {
          best = d;
          pred = id;
          found = true;
        }
      }
      if (!found) continue;
      superseded_.insert(pred);
      if (auto it = latched_.find(pred); it != latched_.end() && !latched_.count(o.id))
        latched_[o.id] = it->second;
      if (doubt_sb_.count(pred)) doubt_sb_.insert(o.id);
      if (so_ended_.count(pred)) so_ended_.insert(o.id);
      if (commit_ids_.count(pred)) commit_ids_.insert(o.id);
      if (commit_watch_.count(pred)) commit_watch_.insert(o.id);
    }
  }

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
  // Passed on the path (passed_on_path): a vessel the range to which opens only because we
  // are turned away from it is not passed -- back on the path the range closes again. Own
  // ship on behaviour (0, 1) (predicted once, here or below), obstacle straight on: not
  // passed if that brings it inside d_safe_i later than one sample time. (Any closing
  // inside d_close instead held 90 deg offsets for minutes after a crossing vessel was
  // clear, dev MS through the radar chain.)
  nominal_done_ = false;
  auto closes_on_path = [&](double n0, double e0, double vn, double ve, double d_safe) {
    if (nominal_ < 0) return false;
    if (!nominal_done_) {
      predict(size_t(nominal_), in);
      nominal_done_ = true;
    }
    const size_t base = size_t(nominal_) * n_;
    double r0n = n0 - on_[base], r0e = e0 - oe_[base];
    for (size_t j = 1; j < n_; ++j) {
      const double t = double(j) * p_.sample_time_s;
      const double r1n = n0 + vn * t - on_[base + j], r1e = e0 + ve * t - oe_[base + j];
      const IntervalCpa c = interval_cpa(r0n, r0e, r1n, r1e);
      if ((double(j - 1) + c.s) * p_.sample_time_s > p_.sample_time_s && c.d < d_safe) return true;
      r0n = r1n;
      r0e = r1e;
    }
    return false;
  };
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
    pr.passed0 = passed(p_, own0, rel0);
    if (pr.passed0 && p_.passed_on_path && active_ &&
        closes_on_path(o.north_m, o.east_m, vn, ve, p_.d_safe_m + 0.5 * o.length_m))
      pr.passed0 = false;
    if (pr.passed0) {
      pr.s0 = Situation::kNone;
      latched_.erase(o.id);
      doubt_sb_.erase(o.id);
    } else if (auto it = latched_.find(o.id); it != latched_.end()) {
      pr.s0 = it->second;
      pr.doubt_sb0 = doubt_sb_.count(o.id) > 0;
    } else {
      pr.s0 = classify(p_, own0, rel0);
      pr.doubt_sb0 =
          pr.s0 == Situation::kOvertaking && overtaking_in_doubt_starboard(p_, own0, rel0);
      if (pr.s0 != Situation::kNone && active_) {
        latched_[o.id] = pr.s0;
        if (pr.doubt_sb0) doubt_sb_.insert(o.id);
      }
    }
    pr.sb0 = encounter_flags(p_, own0, rel0).starboard;
    const double range0 = std::hypot(rel0.r_n, rel0.r_e);
    pr.range_rate0 = range0 > 0 ? (rel0.r_n * (vn - own0.dir_n * own0.speed) +
                                   rel0.r_e * (ve - own0.dir_e * own0.speed)) /
                                      range0
                                : -1.0;
    // Rule 17 candidates; decided below once the nominal own trajectory is known.
    pr.range0 = range0;
    pr.so_candidate = p_.stand_on_range_m > 0 &&
                      (pr.s0 == Situation::kCrossingFromPort || pr.s0 == Situation::kOvertaken) &&
                      !so_ended_.count(o.id);
    pr.stand_on = pr.so_candidate;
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

  seen_.clear();
  for (const auto& pr : pre_) seen_[pr.id] = {pr.n0, pr.e0};

  // Obstacles not in the optimisation (beyond d_init, or too young) are still reported.
  auto unconsidered = [&](const auto& o) {
    ObstacleDiag d;
    d.id = o.id;
    d.range_m = std::hypot(o.north_m - s.north, o.east_m - s.east);
    d.bearing_rad = std::atan2(o.east_m - s.east, o.north_m - s.north);
    d.loss_factor = o.loss_factor;
    d.cpa_m = std::numeric_limits<double>::infinity();
    return d;
  };
  for (const auto& o : far) {
    ObstacleDiag d = unconsidered(o);
    d.far = true;
    out_.obstacles.push_back(d);
  }
  for (const auto& o : young_) {
    ObstacleDiag d = unconsidered(o);
    d.young = true;
    out_.obstacles.push_back(d);
  }

  // Forget roles of obstacles no longer listed.
  for (auto it = latched_.begin(); it != latched_.end();) {
    bool present = false;
    for (const auto& pr : pre_) present |= pr.id == it->first;
    it = present ? std::next(it) : latched_.erase(it);
  }
  for (auto it = doubt_sb_.begin(); it != doubt_sb_.end();)
    it = latched_.count(*it) ? std::next(it) : doubt_sb_.erase(it);

  for (auto it = so_ended_.begin(); it != so_ended_.end();) {
    bool present = false;
    for (const auto& pr : pre_) present |= pr.id == *it && pr.s0 != Situation::kNone;
    it = present ? std::next(it) : so_ended_.erase(it);
  }

  if (!active_) {
    so_ended_.clear();
    latched_.clear();
    doubt_sb_.clear();
    committed_ = false;
    commit_k_ = -1;
    side_ = 0;
    out_.mode = DecisionMode::kInactive;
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
      pr.step[b] = chord * (1.0 + 1e-9);  // rounding margin: only ever skips less
    }
  // Obstacle positions along each branch, as evaluate_reference computes them per sample.
  if (kfn_) {
    bstride_ = n_ + kernel::kPad;
    const size_t need = pre_.size() * 9 * bstride_;
    if (bn_.size() < need) {
      bn_.resize(need, 0.0);
      be_.resize(need, 0.0);
    }
    if (bbox_.size() < pre_.size() * 9 * 4 * boxstride_)
      bbox_.resize(pre_.size() * 9 * 4 * boxstride_, 0.0);
    if (kbr_.size() < pre_.size() * 9) kbr_.resize(pre_.size() * 9);
    for (size_t i = 0; i < pre_.size(); ++i) {
      const Pre& pr = pre_[i];
      for (int b = 0; b < pr.nb; ++b) {
        double* bn = &bn_[(9 * i + size_t(b)) * bstride_];
        double* be = &be_[(9 * i + size_t(b)) * bstride_];
        bn[0] = pr.n0;
        be[0] = pr.e0;
        for (size_t j = 1; j < n_; ++j) {
          const double t = double(j) * p_.sample_time_s;
          bn[j] = pr.n0 + pr.vn[b] * t;
          be[j] = pr.e0 + pr.ve[b] * t;
        }
        for (size_t j = n_; j < bstride_; ++j) bn[j] = be[j] = 0.0;
        double* bb = &bbox_[4 * (9 * i + size_t(b)) * boxstride_];
        block_boxes(bn, be, n_, bb, boxstride_);
        kernel::Branch& kb = kbr_[9 * i + size_t(b)];
        kb.bn = bn;
        kb.be = be;
        kb.lo_n = bb;
        kb.hi_n = bb + boxstride_;
        kb.lo_e = bb + 2 * boxstride_;
        kb.hi_e = bb + 3 * boxstride_;
        kb.vn = pr.vn[b];
        kb.ve = pr.ve[b];
        kb.sp = pr.sp[b];
        // The thresholds as encounter_flags_fast computes them.
        kb.ho_thr = -th_.cos_ho * pr.sp[b];
        kb.cr_thr = th_.cos_cr * pr.sp[b];
        kb.ot_thr = th_.cos_ot * pr.sp[b];
        kb.moving = pr.sp[b] > th_.min_speed;
        kb.cull = pr.cull_ok[b];
      }
    }
  }

  // Every obstacle's closest approach when both keep their present motion: obstacle on
  // its nominal branch, own ship on behaviour (0, 1), predicted first.
  if (nominal_ >= 0 && !nominal_done_) {
    predict(size_t(nominal_), in);
    nominal_done_ = true;
  }
  bool give_way_risk = false;
  for (auto& pr : pre_) {
    pr.cpa_nom0 = std::numeric_limits<double>::infinity();
    pr.tcpa_nom0 = 0;
    pr.tin_nom0 = pr.range0 <= pr.d_safe ? 0.0 : std::numeric_limits<double>::infinity();
    pr.t_act0 = 0;
    if (!nominal_done_) continue;
    const size_t base = size_t(nominal_) * n_;
    const int nom = pr.nb == 9 ? 4 : 0;
    double r0n = pr.n0 - on_[base], r0e = pr.e0 - oe_[base];
    for (size_t j = 1; j < n_; ++j) {
      const double t = double(j) * p_.sample_time_s;
      const double r1n = pr.n0 + pr.vn[nom] * t - on_[base + j];
      const double r1e = pr.e0 + pr.ve[nom] * t - oe_[base + j];
      const IntervalCpa c = interval_cpa(r0n, r0e, r1n, r1e);
      if (c.d < pr.cpa_nom0) {
        pr.cpa_nom0 = c.d;
        pr.tcpa_nom0 = (double(j - 1) + c.s) * p_.sample_time_s;
      }
      if (!std::isfinite(pr.tin_nom0) && c.d < pr.d_safe) {
        // Smallest s in [0, c.s] with |r0 + s (r1 - r0)| = d_safe_i (r0 is outside).
        const double dn = r1n - r0n, de = r1e - r0e;
        const double a = dn * dn + de * de, b = 2 * (r0n * dn + r0e * de);
        const double cc = r0n * r0n + r0e * r0e - pr.d_safe_sq;
        double si = 0;
        if (a > 0 && cc > 0)
          si = std::clamp((-b - std::sqrt(std::max(0.0, b * b - 4 * a * cc))) / (2 * a), 0.0, c.s);
        pr.tin_nom0 = (double(j - 1) + si) * p_.sample_time_s;
      }
      r0n = r1n;
      r0e = r1e;
    }
    pr.t_act0 = p_.stand_on_time_to_dsafe ? pr.tin_nom0 : pr.tcpa_nom0;
    const bool give_way_role = pr.s0 == Situation::kHeadOn ||
                               pr.s0 == Situation::kCrossingFromStarboard ||
                               pr.s0 == Situation::kOvertaking;
    if (give_way_role && pr.cpa_nom0 < pr.d_safe) give_way_risk = true;
  }

  // Rule 17 (stand-on): keep course and speed until the give-way vessel's action is
  // evidently insufficient (17(a)(ii)): present motions give a CPA inside d_safe_i, the
  // range is at most stand_on_range_m and the time to that CPA at most stand_on_tcpa_s.
  // Judged against our nominal plan, not our current manoeuvre (else the role switches on
  // and off and the plan chatters). Once ended, ended for the encounter. A give-way
  // obligation with risk towards another vessel suspends every stand-on for this decision
  // (Rule 17 does not forbid what another rule requires).
  for (auto& pr : pre_) {
    if (pr.so_candidate) {
      const bool insufficient = nominal_done_
                                    ? (pr.range0 <= p_.stand_on_range_m &&
                                       pr.cpa_nom0 < pr.d_safe && pr.t_act0 <= p_.stand_on_tcpa_s)
                                    : pr.range0 <= p_.stand_on_range_m;
      if (insufficient) {
        pr.stand_on = false;
        so_ended_.insert(pr.id);
      }
    }
    if (give_way_risk) pr.stand_on = false;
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
  const size_t best = choose(own0);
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
  if (side_ == 0 && chi_last_ != 0.0) side_ = chi_last_ > 0 ? 1 : -1;
  return out_;
}

size_t Sbmpc::choose(const OwnKinematics& own0) {
  (void)own0;
  const size_t nb = beh_.size(), no = pre_.size();
  const auto& bc = out_.behaviours;
  auto better = [&](size_t a, size_t b) {
    const BehaviourCost& x = bc[a];
    const BehaviourCost& y = bc[b];
    if (x.total != y.total) return x.total < y.total;
    const double ax = std::abs(x.course_offset_rad), ay = std::abs(y.course_offset_rad);
    if (ax != ay) return ax < ay;
    if ((x.course_offset_rad >= 0) != (y.course_offset_rad >= 0)) return x.course_offset_rad >= 0;
    return x.speed_factor > y.speed_factor;
  };
  auto argmin = [&](auto allowed) -> int {
    int best = -1;
    for (size_t k = 0; k < nb; ++k) {
      if (!std::isfinite(bc[k].total) || !allowed(k)) continue;
      if (best < 0 || better(k, size_t(best))) best = static_cast<int>(k);
    }
    return best;
  };
  auto min_cpa_nom = [&](size_t k) {
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < no; ++i) d = std::min(d, acc_[k * no + i].cpa_nom - pre_[i].d_safe);
    return d;
  };
  // Available = clear of land and of every obstacle by d_safe_i: on every branch, or on the
  // nominal branch only.
  auto clear = [&](size_t k, bool every_branch = true) {
    if (bc[k].grounding > 0) return false;
    for (size_t i = 0; i < no; ++i) {
      const Acc& a = acc_[k * no + i];
      if ((every_branch ? a.cpa_all : a.cpa_nom) < pre_[i].d_safe) return false;
    }
    return true;
  };
  // Roles present: give way to someone; to a head-on or crossing-from-starboard vessel
  // (then the give-way action is to starboard, Rules 14, 15).
  bool give_way = false, starboard_rule = false;
  for (const auto& pr : pre_) {
    if (pr.s0 == Situation::kHeadOn || pr.s0 == Situation::kCrossingFromStarboard)
      give_way = starboard_rule = true;
    if (pr.s0 == Situation::kOvertaking) give_way = true;
    // Our Rule 13(c) doubt band toward a vessel on the starboard side: to her it is a
    // crossing she stands on, so the side of our give-way action is that of Rule 15
    // (pass astern, alter to starboard), not the free side of an overtaking.
    if (pr.s0 == Situation::kOvertaking && pr.doubt_sb0 && p_.doubt_overtaking_starboard)
      starboard_rule = true;
  }
  // A vessel with no role (a fine-angle one whose straight-line CPA is outside d_safe, so
  // the classifier gives it none) can still make keeping course costly through its
  // uncertainty branches; the action taken for it is a give-way action too (Rule 8(b):
  // readily apparent; Rules 14-16 in open water: to starboard), unless we stand on for
  // someone (then Rule 17 decides).
  if (p_.course_change_no_role && nominal_ >= 0) {
    bool standing = false, no_role_risk = false;
    for (size_t i = 0; i < no; ++i) {
      standing |= pre_[i].stand_on;
      no_role_risk |= pre_[i].s0 == Situation::kNone && !pre_[i].passed0 &&
                      acc_[size_t(nominal_) * no + i].coll > 0;
    }
    if (no_role_risk && !standing) give_way = starboard_rule = true;
  }

  // Single-vessel encounter: at most one obstacle that matters -- a role, or a cost or a
  // CPA inside d_safe_i under keep-course. A second, irrelevant track (a false one from
  // clutter, a vessel far abeam) must not lift the no-reversal filter.
  size_t relevant = 0;
  for (size_t i = 0; i < no; ++i)
    relevant += !superseded_.count(pre_[i].id) &&
                (pre_[i].s0 != Situation::kNone || pre_[i].cpa_nom0 < pre_[i].d_safe ||
                 (nominal_ >= 0 && acc_[size_t(nominal_) * no + i].total > 0));
  const bool single = relevant <= 1;

  // ---- Rule 17(b) / 8(e): inside d_safe_i with the range closing -------------------
  if (p_.emergency) {
    bool emergency = false;
    for (const auto& pr : pre_) emergency |= pr.range0 < pr.d_safe && pr.range_rate0 < 0;
    if (emergency) {
      // Hard over to starboard, or (single vessel, a manoeuvre to port already begun) hard
      // over to that side: reversing the turn in the last moments swings the stern and
      // bow across the other vessel's path (and is the side reversal the encounter must
      // not have). Stopping keeps the same side restriction.
      const int side = single && side_ != 0 ? side_ : 1;
      double chi_hard = side > 0 ? -kPi : kPi;
      for (const auto& b : beh_)
        chi_hard = side > 0 ? std::max(chi_hard, b.chi) : std::min(chi_hard, b.chi);
      auto same_side = [&](double c) {
        return !single || side_ == 0 || c == 0.0 || (c > 0) == (side_ > 0);
      };
      int best = -1;
      double best_d = -std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < nb; ++k) {
        if (!std::isfinite(bc[k].total) ||
            !(beh_[k].chi == chi_hard || (beh_[k].u == 0.0 && same_side(beh_[k].chi))))
          continue;
        const double d = min_cpa_nom(k);
        if (best < 0 || d > best_d || (d == best_d && better(k, size_t(best)))) {
          best = static_cast<int>(k);
          best_d = d;
        }
      }
      if (best >= 0) {
        committed_ = false;
        out_.mode = DecisionMode::kEmergency;
        return size_t(best);
      }
    }
  }

  // ---- filters: no side reversal against a single vessel; Rule 17(c) -----------------
  bool port_ban = false;
  if (p_.stand_on_no_port)
    for (const auto& pr : pre_)
      port_ban |= (pr.s0 == Situation::kCrossingFromPort || pr.s0 == Situation::kOvertaken) &&
                  !pr.sb0 && pr.range0 < p_.d_close_m;
  auto allowed = [&](size_t k) {
    const double c = beh_[k].chi;
    if (single && side_ != 0 && c != 0.0 && (c > 0) != (side_ > 0)) return false;
    if (port_ban && c < 0) return false;
    return true;
  };

  // ---- Rule 17(a)(i): keep the present course and speed for an approaching give-way
  // vessel (also the offset of a manoeuvre made for another vessel: returning to the path
  // is a course change too), as long as it stays clear of every obstacle ----------------
  const int last_k = find_behaviour(chi_last_, u_last_);
  bool standing_on = false;
  for (const auto& pr : pre_) standing_on |= pr.stand_on && pr.range_rate0 < 0;
  if (standing_on && last_k >= 0 && std::isfinite(bc[size_t(last_k)].total) &&
      bc[size_t(last_k)].grounding == 0) {
    bool clear_last = true;
    for (size_t i = 0; i < no; ++i)
      clear_last &= !(acc_[size_t(last_k) * no + i].cpa_nom < pre_[i].d_safe);
    if (clear_last) {
      out_.mode = DecisionMode::kStandOn;
      return size_t(last_k);
    }
  }

  // ---- commitment --------------------------------------------------------------------
  bool passed_release = false;
  if (p_.commit && committed_ && commit_k_ >= 0) {
    const size_t ck = size_t(commit_k_);
    bool release = !std::isfinite(bc[ck].total) || bc[ck].grounding > 0;
    // A new vessel releases it if it matters: a role, a CPA inside d_safe_i or a cost
    // under keep-course or under the committed plan (a false track far abeam does not).
    for (size_t i = 0; i < no; ++i)
      release |= !commit_ids_.count(pre_[i].id) &&
                 (pre_[i].s0 != Situation::kNone || pre_[i].cpa_nom0 < pre_[i].d_safe ||
                  (nominal_ >= 0 && acc_[size_t(nominal_) * no + i].total > 0) ||
                  acc_[ck * no + i].total > 0);
    for (size_t i = 0; i < no; ++i)
      release |= acc_[ck * no + i].cpa_nom < pre_[i].d_safe;  // the plan no longer clears
    bool all_passed = true;
    for (uint64_t id : commit_watch_)
      for (const auto& pr : pre_)
        if (pr.id == id &&
            !(pr.range_rate0 > 0 && pr.range0 > p_.d_safe_m && (pr.passed0 || !p_.passed_on_path)))
          all_passed = false;
    if (all_passed) {
      release = true;
      passed_release = true;
    }
    if (!release) {
      out_.mode = DecisionMode::kCommitted;
      return ck;
    }
    committed_ = false;
  }

  // ---- return to the path in one step -------------------------------------------------
  // Once every vessel the manoeuvre was held for is passed, the effort on course changes
  // (K_DCHI) made argmin H step back 75 -> 30 -> 15 -> 0 deg over three decisions, three
  // switches the autopilot cannot even follow; when keeping course and speed is clear of
  // every obstacle (every branch) and of land and costs nothing for any obstacle, return.
  if (passed_release && p_.return_direct && nominal_ >= 0 && clear(size_t(nominal_))) {
    bool costless = true;
    for (size_t i = 0; i < no; ++i) costless &= acc_[size_t(nominal_) * no + i].total == 0.0;
    if (costless) {
      out_.mode = DecisionMode::kCost;
      return size_t(nominal_);
    }
  }

  int best = argmin(allowed);
  if (best < 0) best = argmin([](size_t) { return true; });
  if (best < 0) return nominal_ >= 0 ? size_t(nominal_) : 0;
  out_.mode = DecisionMode::kCost;

  // ---- hysteresis against the previous manoeuvre --------------------------------------
  const int last = find_behaviour(chi_last_, u_last_);
  if (!passed_release && last >= 0 && last != best && is_manoeuvre(size_t(last)) &&
      allowed(size_t(last)) && std::isfinite(bc[size_t(last)].total) &&
      bc[size_t(last)].total - bc[size_t(best)].total <= p_.switch_margin) {
    best = last;
    out_.mode = DecisionMode::kHeld;
  }

  // ---- give-way by a readily apparent course change (Rules 8, 14, 15, 16) -------------
  if (p_.course_change_first && is_manoeuvre(size_t(best))) {
    const double c = beh_[size_t(best)].chi, u = beh_[size_t(best)].u;
    const bool first = chi_last_ == 0.0 && u_last_ == 1.0;
    const bool not_course =
        u < 1.0 || (first && std::abs(c) < p_.min_apparent_offset_rad) || (starboard_rule && c < 0);
    if (give_way && not_course) {
      auto apparent = [&](size_t k) {
        const double ck = beh_[k].chi;
        return allowed(k) && beh_[k].u == 1.0 &&
               std::abs(ck) >= p_.min_apparent_offset_rad - 1e-9 && (!starboard_rule || ck > 0);
      };
      int alt = argmin([&](size_t k) { return apparent(k) && clear(k); });
      // A fast vessel from fine on the starboard bow: no course change clears every
      // uncertainty branch, but one that clears its expected motion is still the readily
      // apparent action the rules ask for (a halving of speed is not).
      if (alt < 0) alt = argmin([&](size_t k) { return apparent(k) && clear(k, false); });
      // A faster vessel from near or abaft the starboard beam: no full-speed course change
      // clears it, but the same course change with a large speed reduction lets it pass
      // ahead and is still readily apparent (Rule 8(b), (e)); only when that is not
      // available either is the action speed alone.
      if (alt < 0 && p_.course_change_slow) {
        auto apparent_slow = [&](size_t k) {
          const double ck = beh_[k].chi, uk = beh_[k].u;
          return allowed(k) && uk < 1.0 && uk >= 0.5 &&
                 std::abs(ck) >= p_.min_apparent_offset_rad - 1e-9 && (!starboard_rule || ck > 0);
        };
        alt = argmin([&](size_t k) { return apparent_slow(k) && clear(k); });
        if (alt < 0) alt = argmin([&](size_t k) { return apparent_slow(k) && clear(k, false); });
      }
      if (alt >= 0) {
        best = alt;
        out_.mode = DecisionMode::kCourseChange;
      } else if (c == 0.0 && u > 0.5) {
        // No course change available: a speed-only action, but a large one (>= 50 %).
        const int slow = argmin([&](size_t k) { return beh_[k].chi == 0.0 && beh_[k].u <= 0.5; });
        if (slow >= 0) best = slow;
      }
    }
  }

  // ---- action required (Rules 8(d), 17(a)(ii)) ---------------------------------------------
  // The collision cost grows with the squared relative speed and falls with the time to the
  // event, so for a slowly closing vessel (being overtaken, overtaking) it can stay below the
  // effort of a course change until the vessel is inside d_safe. At the action point the
  // plan must pass at d_safe_i whenever one of the grid does.
  if (p_.action_required) {
    std::vector<size_t> req;
    for (size_t i = 0; i < no; ++i) {
      const Pre& pr = pre_[i];
      // Give way by turning to starboard: early and substantial action (Rule 16), so a
      // longer time limit than the stand-on vessel's Rule 17(a)(ii) point.
      const bool starboard_give_way =
          pr.s0 == Situation::kHeadOn || pr.s0 == Situation::kCrossingFromStarboard;
      const double t_limit = starboard_give_way
                                 ? std::max(p_.stand_on_tcpa_s, p_.give_way_action_tcpa_s)
                                 : p_.stand_on_tcpa_s;
      if (!pr.stand_on && nominal_done_ && pr.range_rate0 < 0 && pr.range0 <= p_.stand_on_range_m &&
          pr.cpa_nom0 < pr.d_safe && pr.t_act0 <= t_limit)
        req.push_back(i);
      // After the vessels a manoeuvre was held for are passed, the return to the path must
      // not bring one back inside d_safe (else return and re-avoid alternate).
      else if (passed_release && acc_[size_t(best) * no + i].cpa_nom < pr.d_safe)
        req.push_back(i);
    }
    auto passes = [&](size_t k) {
      if (bc[k].grounding > 0 || !std::isfinite(bc[k].total)) return false;
      for (size_t i : req)
        if (acc_[k * no + i].cpa_nom < pre_[i].d_safe) return false;
      return true;
    };
    if (!req.empty() && !passes(size_t(best))) {
      // To starboard (or by speed) when a starboard-rule vessel is present and such a plan
      // passes.
      int alt = -1;
      // The give-way action is a readily apparent course change to starboard (Rules 8(b),
      // 14-16): at full speed, then with the speed reduced, before a speed-only plan.
      if (starboard_rule && give_way && p_.course_change_first) {
        auto apparent_sb = [&](size_t k, bool full) {
          return allowed(k) && passes(k) && beh_[k].chi >= p_.min_apparent_offset_rad - 1e-9 &&
                 (full ? beh_[k].u == 1.0 : beh_[k].u >= 0.5);
        };
        alt = argmin([&](size_t k) { return apparent_sb(k, true); });
        if (alt < 0 && p_.course_change_slow)
          alt = argmin([&](size_t k) { return apparent_sb(k, false); });
      }
      if (alt < 0 && starboard_rule)
        alt = argmin([&](size_t k) { return allowed(k) && passes(k) && beh_[k].chi >= 0.0; });
      if (alt < 0) alt = argmin([&](size_t k) { return allowed(k) && passes(k); });
      // Safety over the side filters (17(c), no reversal) when only the other side clears.
      if (alt < 0) alt = argmin(passes);
      // Rule 17(b): no plan of the grid passes at d_safe_i, so collision cannot be avoided
      // by the give-way vessel's action alone nor by ours within the safety radius; take
      // the action that best aids to avoid it: the largest nominal CPA to those vessels
      // (side filters first, then without them), unless the cost-best plan is within
      // best_aid_margin_m of it.
      if (alt < 0 && p_.best_aid) {
        auto req_cpa = [&](size_t k) {
          double d = std::numeric_limits<double>::infinity();
          for (size_t i : req) d = std::min(d, acc_[k * no + i].cpa_nom - pre_[i].d_safe);
          return d;
        };
        auto widest = [&](auto ok) {
          int w = -1;
          double wd = -std::numeric_limits<double>::infinity();
          for (size_t k = 0; k < nb; ++k) {
            if (!std::isfinite(bc[k].total) || bc[k].grounding > 0 || !ok(k)) continue;
            const double d = req_cpa(k);
            if (w < 0 || d > wd || (d == wd && better(k, size_t(w)))) {
              w = static_cast<int>(k);
              wd = d;
            }
          }
          return w;
        };
        int w = widest(allowed);
        if (w < 0) w = widest([](size_t) { return true; });
        if (w >= 0 && req_cpa(size_t(w)) > req_cpa(size_t(best)) + p_.best_aid_margin_m) alt = w;
      }
      if (alt >= 0) {
        best = alt;
        out_.mode = DecisionMode::kRequired;
      }
    }
  }

  // ---- commit to a manoeuvre ------------------------------------------------------------
  if (p_.commit && is_manoeuvre(size_t(best))) {
    committed_ = true;
    commit_k_ = best;
    commit_ids_.clear();
    commit_watch_.clear();
    for (size_t i = 0; i < no; ++i) {
      commit_ids_.insert(pre_[i].id);
      const bool costly = nominal_ >= 0 && acc_[size_t(nominal_) * no + i].total > 0;
      if (costly || pre_[i].cpa_nom0 < pre_[i].d_safe) commit_watch_.insert(pre_[i].id);
    }
    if (commit_watch_.empty() && bc[size_t(best)].worst_valid)
      commit_watch_.insert(bc[size_t(best)].worst_obstacle);
    if (commit_watch_.empty()) commit_watch_ = commit_ids_;
  } else {
    committed_ = false;
  }
  return size_t(best);
}

}  // namespace pelorus::sbmpc

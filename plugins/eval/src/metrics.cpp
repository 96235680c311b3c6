#include "pelorus/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace pelorus::eval {

double wrap_pi(double a) {
  if (!std::isfinite(a)) return a;
  a = std::fmod(a + kPi, 2 * kPi);
  if (a < 0) a += 2 * kPi;
  return a - kPi;
}

const char* situation_name(Situation s) {
  switch (s) {
    case Situation::kNone:
      return "none";
    case Situation::kHeadOn:
      return "head_on";
    case Situation::kCrossingGiveWay:
      return "crossing_give_way";
    case Situation::kCrossingStandOn:
      return "crossing_stand_on";
    case Situation::kOvertaking:
      return "overtaking";
    case Situation::kOvertaken:
      return "overtaken";
  }
  return "none";
}

RelativeGeometry relative_geometry(const VesselState& own, const VesselState& obs) {
  RelativeGeometry g;
  double dn = obs.north_m - own.north_m, de = obs.east_m - own.east_m;
  g.range_m = std::hypot(dn, de);
  g.beta_rad = wrap_pi(std::atan2(de, dn) - own.heading_rad);
  g.alpha_rad = wrap_pi(std::atan2(-de, -dn) - obs.heading_rad);
  return g;
}

Situation classify(const VesselState& own, const VesselState& obs, const MetricParams& p) {
  RelativeGeometry g = relative_geometry(own, obs);
  // Only an approaching pair is an encounter; a pair already opening needs no rule.
  double dn = obs.north_m - own.north_m, de = obs.east_m - own.east_m;
  double dvn = obs.v_north_mps - own.v_north_mps, dve = obs.v_east_mps - own.v_east_mps;
  if (dn * dvn + de * dve >= 0) return Situation::kNone;
  const double abaft = 112.5 * kDeg;  // 22.5 deg abaft the beam, COLREGs rule 13(b)
  double b = g.beta_rad, a = g.alpha_rad;
  if (std::fabs(b) < p.theta_ho_rad && std::fabs(a) < p.theta_ho_rad) return Situation::kHeadOn;
  if (std::fabs(a) > abaft && std::fabs(b) < p.theta_ot_rad && own.speed_mps > obs.speed_mps)
    return Situation::kOvertaking;
  if (std::fabs(b) > abaft && std::fabs(a) < p.theta_ot_rad && obs.speed_mps > own.speed_mps)
    return Situation::kOvertaken;
  if (b > p.theta_cr_rad && b < abaft) return Situation::kCrossingGiveWay;
  if (b <= p.theta_cr_rad && b > -abaft) return Situation::kCrossingStandOn;
  return Situation::kNone;
}

bool hulls_overlap(const VesselState& a, double la, double wa, const VesselState& b, double lb,
                   double wb) {
  struct Box {
    double cn, ce, un, ue, vn, ve, hl, hw;
  };
  auto box = [](const VesselState& s, double l, double w) {
    double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
    // u along the bow, v to starboard (NED: east is +90 deg from north).
    return Box{s.north_m, s.east_m, c, sn, -sn, c, std::max(0.0, l) / 2, std::max(0.0, w) / 2};
  };
  Box A = box(a, la, wa), B = box(b, lb, wb);
  double dn = B.cn - A.cn, de = B.ce - A.ce;
  const double axes[4][2] = {{A.un, A.ue}, {A.vn, A.ve}, {B.un, B.ue}, {B.vn, B.ve}};
  for (const auto& ax : axes) {
    auto rad = [&](const Box& X) {
      return X.hl * std::fabs(X.un * ax[0] + X.ue * ax[1]) +
             X.hw * std::fabs(X.vn * ax[0] + X.ve * ax[1]);
    };
    if (std::fabs(dn * ax[0] + de * ax[1]) > rad(A) + rad(B)) return false;
  }
  return true;
}

namespace {

double seg_dist(double pn, double pe, const std::array<double, 2>& a,
                const std::array<double, 2>& b) {
  const double dn = b[0] - a[0], de = b[1] - a[1];
  const double l2 = dn * dn + de * de;
  double t = 0;
  if (l2 > 0) t = std::clamp(((pn - a[0]) * dn + (pe - a[1]) * de) / l2, 0.0, 1.0);
  return std::hypot(pn - (a[0] + t * dn), pe - (a[1] + t * de));
}

double orient(const std::array<double, 2>& a, const std::array<double, 2>& b,
              const std::array<double, 2>& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

bool segments_cross(const std::array<double, 2>& a, const std::array<double, 2>& b,
                    const std::array<double, 2>& c, const std::array<double, 2>& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0));
}

bool inside(const std::vector<std::array<double, 2>>& poly, double n, double e) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a[1] > e) != (b[1] > e) && n < (b[0] - a[0]) * (e - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

}  // namespace

double hull_to_polygon_distance(const VesselState& s, double length_m, double width_m,
                                const std::vector<std::array<double, 2>>& poly) {
  if (poly.size() < 3) return std::numeric_limits<double>::infinity();
  const double c = std::cos(s.heading_rad), sn = std::sin(s.heading_rad);
  const double hl = std::max(0.0, length_m) / 2, hw = std::max(0.0, width_m) / 2;
  // Corners bow-starboard, bow-port, stern-port, stern-starboard (u along the bow, v to starboard).
  std::array<std::array<double, 2>, 4> hull;
  const double us[4] = {hl, hl, -hl, -hl}, vs[4] = {hw, -hw, -hw, hw};
  for (int k = 0; k < 4; ++k)
    hull[k] = {s.north_m + us[k] * c - vs[k] * sn, s.east_m + us[k] * sn + vs[k] * c};
  // Two polygons, one convex, are apart iff no corner is inside the other, no land vertex is
  // inside the hull and no edges cross; then the distance is a vertex-to-edge distance.
  for (const auto& h : hull)
    if (inside(poly, h[0], h[1])) return 0.0;
  auto in_hull = [&](const std::array<double, 2>& p) {
    const double dn = p[0] - s.north_m, de = p[1] - s.east_m;
    return std::fabs(dn * c + de * sn) <= hl && std::fabs(-dn * sn + de * c) <= hw;
  };
  double best = std::numeric_limits<double>::infinity();
  const size_t m = poly.size();
  for (size_t i = 0, j = m - 1; i < m; j = i++) {
    const auto& a = poly[j];
    const auto& b = poly[i];
    if (in_hull(b)) return 0.0;
    for (int k = 0; k < 4; ++k) {
      const auto& h0 = hull[k];
      const auto& h1 = hull[(k + 1) % 4];
      if (segments_cross(a, b, h0, h1)) return 0.0;
      best = std::min(best, seg_dist(h0[0], h0[1], a, b));
      best = std::min(best, seg_dist(b[0], b[1], h0, h1));
    }
  }
  return best;
}

LandMetrics land_metrics(const Trajectory& own, const std::vector<LandPolygon>& land) {
  LandMetrics r;
  r.present = false;
  for (const auto& p : land) r.present = r.present || p.vertices.size() >= 3;
  if (!r.present) return r;
  struct Bounds {
    double n0, n1, e0, e1;
  };
  std::vector<Bounds> bounds;
  for (const auto& p : land) {
    Bounds b{1e300, -1e300, 1e300, -1e300};
    for (const auto& v : p.vertices) {
      b.n0 = std::min(b.n0, v[0]);
      b.n1 = std::max(b.n1, v[0]);
      b.e0 = std::min(b.e0, v[1]);
      b.e1 = std::max(b.e1, v[1]);
    }
    bounds.push_back(b);
  }
  const double half_diag = 0.5 * std::hypot(own.info.length_m, own.info.width_m);
  r.min_distance_m = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < own.states.size(); ++k) {
    const VesselState& s = own.states[k];
    // A polygon whose bounding box is farther than the best distance so far cannot be closer.
    double d = std::numeric_limits<double>::infinity();
    size_t which = 0;
    for (size_t i = 0; i < land.size(); ++i) {
      const Bounds& b = bounds[i];
      const double gap_n = std::max({b.n0 - s.north_m, s.north_m - b.n1, 0.0});
      const double gap_e = std::max({b.e0 - s.east_m, s.east_m - b.e1, 0.0});
      if (std::hypot(gap_n, gap_e) - half_diag >= d) continue;
      const double di =
          hull_to_polygon_distance(s, own.info.length_m, own.info.width_m, land[i].vertices);
      if (di < d) d = di, which = i;
      if (d == 0) break;
    }
    if (d < r.min_distance_m) {
      r.min_distance_m = d;
      r.min_distance_time_s = own.t_s[k];
    }
    if (d == 0 && !r.grounding) {
      r.grounding = true;
      r.grounding_time_s = own.t_s[k];
      r.grounding_area = land[which].name;
    }
  }
  if (!std::isfinite(r.min_distance_m)) r.min_distance_m = 0;
  return r;
}

double range_score(double r, double r_min, double r_nm, double r_col, const MetricParams& p) {
  if (r >= r_min) return 1.0;
  if (r >= r_nm) return 1.0 - p.gamma_nm * (r_min - r) / std::max(1e-9, r_min - r_nm);
  if (r >= r_col)
    return std::max(0.0,
                    1.0 - p.gamma_nm - p.gamma_col * (r_nm - r) / std::max(1e-9, r_nm - r_col));
  return 0.0;
}

const Trajectory* find_own_ship(const std::vector<Trajectory>& vessels) {
  for (const auto& v : vessels)
    if (v.info.own_ship) return &v;
  for (const auto& v : vessels)
    if (v.info.id == 0) return &v;
  return nullptr;
}

size_t nearest_sample(const std::vector<double>& ts, double t) {
  if (ts.empty()) return 0;
  auto it = std::lower_bound(ts.begin(), ts.end(), t);
  if (it == ts.end()) return ts.size() - 1;
  size_t i = size_t(it - ts.begin());
  if (i > 0 && std::fabs(ts[i - 1] - t) <= std::fabs(ts[i] - t)) return i - 1;
  return i;
}

namespace {

bool is_manoeuvre(const ColavSample& c, const MetricParams& p) {
  return std::fabs(c.course_offset_rad) >= p.manoeuvre_course_rad - 1e-12 ||
         c.speed_factor < 1.0 - p.manoeuvre_speed_factor_eps;
}

// When a manoeuvre is already under way as an obstacle comes within
// r_detect (typically for another vessel), the geometry at that moment is the
// manoeuvre's, not the encounter's: classify from the last instant before the
// ongoing manoeuvre began.
double classification_time(double t_detect, const std::vector<ColavSample>& cmds,
                           const MetricParams& p) {
  size_t i = 0;
  while (i < cmds.size() && cmds[i].t_s <= t_detect) ++i;
  if (i == 0 || !is_manoeuvre(cmds[i - 1], p)) return t_detect;
  size_t k = i - 1;
  while (k > 0 && is_manoeuvre(cmds[k - 1], p)) --k;
  return k > 0 ? cmds[k - 1].t_s : cmds[k].t_s;
}

double clamp01(double x) {
  return std::min(1.0, std::max(0.0, x));
}

// Extremes of the own ship's course and speed change over [t0, t1], relative
// to the state at t0. Course changes are signed (starboard positive).
struct Change {
  double starboard_rad = 0, port_rad = 0, speed_frac = 0;
  double max_abs_rad() const { return std::max(starboard_rad, port_rad); }
};
Change change_over(const Trajectory& own, double t0, double t1, double only_outside_range = -1,
                   const Trajectory* obs = nullptr) {
  Change c;
  if (own.t_s.empty()) return c;
  size_t i0 = nearest_sample(own.t_s, t0);
  const VesselState& ref = own.states[i0];
  for (size_t i = i0; i < own.t_s.size() && own.t_s[i] <= t1 + 1e-9; ++i) {
    if (obs && only_outside_range > 0) {
      size_t j = nearest_sample(obs->t_s, own.t_s[i]);
      const auto& o = obs->states[j];
      if (std::hypot(o.north_m - own.states[i].north_m, o.east_m - own.states[i].east_m) <=
          only_outside_range)
        continue;
    }
    double d = wrap_pi(own.states[i].course_rad - ref.course_rad);
    c.starboard_rad = std::max(c.starboard_rad, d);
    c.port_rad = std::max(c.port_rad, -d);
    if (ref.speed_mps > 0.1)
      c.speed_frac = std::max(c.speed_frac,
                              std::fabs(own.states[i].speed_mps - ref.speed_mps) / ref.speed_mps);
  }
  return c;
}

// Course and speed changes made only in the samples where `counts` holds:
// each step's change is accumulated only if both its ends count, so a course
// taken up earlier (for another vessel) and then held adds nothing.
template <class Pred>
Change change_where(const Trajectory& own, double t0, double t1, Pred counts) {
  Change c;
  if (own.t_s.empty()) return c;
  size_t i0 = nearest_sample(own.t_s, t0);
  double ref_speed = own.states[i0].speed_mps;
  double acc_chi = 0, acc_u = 0;
  for (size_t i = i0 + 1; i < own.t_s.size() && own.t_s[i] <= t1 + 1e-9; ++i) {
    if (!counts(i - 1) || !counts(i)) continue;
    acc_chi += wrap_pi(own.states[i].course_rad - own.states[i - 1].course_rad);
    acc_u += own.states[i].speed_mps - own.states[i - 1].speed_mps;
    c.starboard_rad = std::max(c.starboard_rad, acc_chi);
    c.port_rad = std::max(c.port_rad, -acc_chi);
    if (ref_speed > 0.1) c.speed_frac = std::max(c.speed_frac, std::fabs(acc_u) / ref_speed);
  }
  return c;
}

double distance_at(const Trajectory& own, const Trajectory& obs, double t) {
  if (own.t_s.empty() || obs.t_s.empty()) return std::numeric_limits<double>::infinity();
  const auto& a = own.states[nearest_sample(own.t_s, t)];
  const auto& b = obs.states[nearest_sample(obs.t_s, t)];
  return std::hypot(a.north_m - b.north_m, a.east_m - b.east_m);
}

void take_min(std::optional<double>& acc, const std::optional<double>& v) {
  if (!v) return;
  acc = acc ? std::min(*acc, *v) : *v;
}

}  // namespace

FirstManoeuvre first_manoeuvre(const std::vector<ColavSample>& cmds, const MetricParams& p) {
  FirstManoeuvre f;
  for (const auto& c : cmds) {
    if (!is_manoeuvre(c, p)) continue;
    f.found = true;
    f.t_s = c.t_s;
    f.course_offset_rad = c.course_offset_rad;
    f.speed_factor = c.speed_factor;
    if (std::fabs(c.course_offset_rad) >= p.manoeuvre_course_rad - 1e-12)
      f.side = c.course_offset_rad > 0 ? "starboard" : "port";
    else
      f.side = "speed";
    return f;
  }
  return f;
}

Switching count_switching(const std::vector<ColavSample>& cmds, const MetricParams& p) {
  Switching s;
  int last_sign = 0;
  for (size_t i = 1; i < cmds.size(); ++i) {
    const auto& a = cmds[i - 1];
    const auto& b = cmds[i];
    if (std::fabs(wrap_pi(b.course_offset_rad - a.course_offset_rad)) > p.switch_course_eps_rad ||
        std::fabs(b.speed_factor - a.speed_factor) > p.switch_speed_eps)
      ++s.decisions_switched;
  }
  for (const auto& c : cmds) {
    int sign = c.course_offset_rad > p.switch_course_eps_rad    ? 1
               : c.course_offset_rad < -p.switch_course_eps_rad ? -1
                                                                : 0;
    if (sign == 0) continue;
    if (last_sign != 0 && sign != last_sign) ++s.side_reversals;
    last_sign = sign;
  }
  return s;
}

std::vector<Trajectory> trajectories(const std::vector<TruthFrame>& frames,
                                     const std::vector<VesselInfo>& infos) {
  std::map<uint32_t, Trajectory> by_id;
  for (const auto& info : infos) by_id[info.id].info = info;
  for (const auto& f : frames) {
    for (size_t k = 0; k < f.ids.size() && k < f.states.size(); ++k) {
      auto& tr = by_id[f.ids[k]];
      tr.info.id = f.ids[k];
      tr.t_s.push_back(f.t_s);
      tr.states.push_back(f.states[k]);
    }
  }
  std::vector<Trajectory> out;
  for (auto& [id, tr] : by_id) out.push_back(std::move(tr));
  return out;
}

RunMetrics compute_metrics(const std::vector<Trajectory>& vessels,
                           const std::vector<ColavSample>& cmds,
                           const std::vector<GuidanceSample>& guidance, const PathInfo& path,
                           const MetricParams& p) {
  RunMetrics m;
  m.d_safe_m = p.d_safe_m;
  m.min_distance_m = std::numeric_limits<double>::infinity();
  const Trajectory* own = find_own_ship(vessels);
  if (!own || own->t_s.empty()) throw std::runtime_error("no own-ship trajectory in the recording");
  m.duration_s = own->t_s.back() - own->t_s.front();
  m.manoeuvre = first_manoeuvre(cmds, p);
  m.switching = count_switching(cmds, p);

  const double r_min = p.r_min_factor * p.d_safe_m, r_nm = p.r_nm_factor * p.d_safe_m;
  // Give-way encounters [t_detect, t_cpa] per obstacle, for the stand-on score
  // of the others.
  std::map<uint32_t, std::pair<double, double>> give_way_of;
  for (const auto& obs : vessels) {
    if (&obs == own || obs.t_s.empty()) continue;
    double dmin = std::numeric_limits<double>::infinity(), t_cpa = 0, t_det = -1, t_cls = -1;
    Situation sit = Situation::kNone;
    for (size_t k = 0; k < obs.t_s.size(); ++k) {
      const auto& s = own->states[nearest_sample(own->t_s, obs.t_s[k])];
      double d = std::hypot(obs.states[k].north_m - s.north_m, obs.states[k].east_m - s.east_m);
      if (d < dmin) dmin = d, t_cpa = obs.t_s[k];
      if (t_det < 0 && d <= p.r_detect_m) {
        t_det = obs.t_s[k];
        t_cls = classification_time(t_det, cmds, p);
        sit = classify(own->states[nearest_sample(own->t_s, t_cls)],
                       obs.states[nearest_sample(obs.t_s, t_cls)], p);
      }
    }
    // From the start of the manoeuvre that answered it (t_cls backs up to it).
    if (sit == Situation::kHeadOn || sit == Situation::kCrossingGiveWay ||
        sit == Situation::kOvertaking)
      give_way_of[obs.info.id] = {t_cls, t_cpa};
  }
  for (const auto& obs : vessels) {
    if (&obs == own || obs.t_s.empty()) continue;
    std::vector<std::pair<double, double>> give_way;
    for (const auto& [id, iv] : give_way_of)
      if (id != obs.info.id) give_way.push_back(iv);
    ObstacleResult r;
    r.id = obs.info.id;
    r.name = obs.info.name;
    r.min_distance_m = std::numeric_limits<double>::infinity();
    const double r_col = 0.5 * (own->info.length_m + obs.info.length_m);
    size_t k_cpa = 0, k_det = 0;
    bool detected = false;
    // Truth frames carry every vessel, so the own ship's sample at the same
    // time is found by nearest time (identical in practice).
    std::vector<double> dist(obs.t_s.size());
    for (size_t k = 0; k < obs.t_s.size(); ++k) {
      const auto& o = obs.states[k];
      const auto& s = own->states[nearest_sample(own->t_s, obs.t_s[k])];
      double d = std::hypot(o.north_m - s.north_m, o.east_m - s.east_m);
      dist[k] = d;
      if (d < r.min_distance_m) {
        r.min_distance_m = d;
        k_cpa = k;
      }
      if (d < r_col) r.collision_circle = true;
      if (!r.collision &&
          d <= 0.5 * (std::hypot(own->info.length_m, own->info.width_m) +
                      std::hypot(obs.info.length_m, obs.info.width_m)) &&
          hulls_overlap(s, own->info.length_m, own->info.width_m, o, obs.info.length_m,
                        obs.info.width_m))
        r.collision = true;
      if (!detected && d <= p.r_detect_m) {
        detected = true;
        k_det = k;
      }
    }
    r.t_cpa_s = obs.t_s[k_cpa];
    const auto& own_cpa = own->states[nearest_sample(own->t_s, r.t_cpa_s)];
    RelativeGeometry g = relative_geometry(own_cpa, obs.states[k_cpa]);
    r.alpha_cpa_rad = g.alpha_rad;
    r.beta_cpa_rad = g.beta_rad;
    r.s_range = range_score(r.min_distance_m, r_min, r_nm, r_col, p);
    double fa = 1 - std::cos(std::min(std::fabs(g.alpha_rad), kPi / 2));
    double fb = 1 - std::cos(std::min(std::fabs(g.beta_rad), kPi / 2));
    r.s_pose = fa * fb;
    // A pass outside r_min is safe whatever the aspect; the pose term only
    // grades close passes (deviation from Woerner documented in the README).
    r.s_safety = r.min_distance_m >= r_min ? r.s_range : 0.5 * r.s_range + 0.5 * r.s_pose;

    if (detected) {
      r.t_detect_s = obs.t_s[k_det];
      double tc = classification_time(r.t_detect_s, cmds, p);
      r.t_classified_s = tc;
      r.situation = classify(own->states[nearest_sample(own->t_s, tc)],
                             obs.states[nearest_sample(obs.t_s, tc)], p);
    }
    // The manoeuvre that answers this obstacle: the first one at or after detection.
    std::optional<double> t_man;
    for (const auto& c : cmds)
      if (c.t_s >= (detected ? r.t_detect_s : 0.0) && is_manoeuvre(c, p)) {
        t_man = c.t_s;
        break;
      }
    if (t_man) r.range_at_manoeuvre_m = distance_at(*own, obs, *t_man);

    if (r.situation != Situation::kNone && r.t_cpa_s > r.t_detect_s) {
      const double r_det = std::min(p.r_detect_m, dist[k_det]);
      if (!t_man || *t_man > r.t_cpa_s)
        r.p_delay = 1.0;
      else if (r_det <= r.min_distance_m)
        r.p_delay = 0.0;
      else
        r.p_delay = clamp01((r_det - *r.range_at_manoeuvre_m) / (r_det - r.min_distance_m));
      Change ch = change_over(*own, r.t_detect_s, r.t_cpa_s);
      // Turning back to the path after a starboard avoidance is a port turn
      // relative to the course at detection, so the side of the avoidance is
      // judged on the commanded offsets (measured course only without them).
      double port_turn = ch.port_rad;
      if (!cmds.empty()) {
        port_turn = 0;
        for (const auto& c : cmds)
          if (c.t_s >= r.t_detect_s && c.t_s <= r.t_cpa_s)
            port_turn = std::max(port_turn, -c.course_offset_rad);
      }
      double x = ch.max_abs_rad() / p.apparent_course_rad;
      double u = ch.speed_frac / p.apparent_speed_frac;
      r.p_na = p.r_max_na * std::max(0.0, 1 - x * x) * std::max(0.0, 1 - u * u);
      double s16 = r.s_safety * (1 - r.p_delay) * (1 - r.p_na);
      switch (r.situation) {
        case Situation::kHeadOn: {
          // Our bearings are clockwise (port negative), so a port-to-port pass
          // has sin(alpha), sin(beta) near -1.
          double s_ptp = std::pow((1 - std::sin(g.alpha_rad)) / 2, 2) *
                         std::pow((1 - std::sin(g.beta_rad)) / 2, 2);
          double p_nsb = std::min(1.0, std::pow(port_turn / p.phi_port_lim_rad, 4));
          r.s14 = clamp01(1 - p.gamma_ho_nsb * p_nsb - p.gamma_ho_delay * r.p_delay -
                          p.gamma_ho_bearing * (1 - s_ptp)) *
                  (1 - r.p_na);
          r.s16 = s16;
          r.score = std::min(*r.s14, s16);
          break;
        }
        case Situation::kCrossingGiveWay: {
          double a = g.alpha_rad;
          // Passing ahead = forward of the crossing vessel's beam at CPA.
          double p_ahead = std::fabs(a) < kPi / 2 ? 1.0 : 0.0;
          r.s16 = s16;
          r.s15 = clamp01(s16 - p.gamma_ahead_cr * p_ahead);
          r.score = r.s15;
          break;
        }
        case Situation::kOvertaking: {
          double p_ahead = std::fabs(g.alpha_rad) < 45 * kDeg ? 1.0 : 0.0;
          r.s16 = s16;
          r.s13 = clamp01(s16 - p.gamma_ahead_ot * p_ahead);
          r.score = r.s13;
          break;
        }
        case Situation::kCrossingStandOn:
        case Situation::kOvertaken: {
          // Rule 17 binds outside close quarters, and not while the own ship
          // is giving way to another vessel (that manoeuvre is required).
          Change early = change_where(*own, r.t_detect_s, r.t_cpa_s, [&](size_t i) {
            double t = own->t_s[i];
            for (const auto& [a, b] : give_way)
              if (t >= a && t <= b) return false;
            return distance_at(*own, obs, t) > p.r_stand_on_m;
          });
          double p_dchi = std::min(1.0, early.max_abs_rad() / p.apparent_course_rad);
          double p_du = std::min(1.0, early.speed_frac / p.apparent_speed_frac);
          double p_port = (r.situation == Situation::kCrossingStandOn &&
                           port_turn > 0.5 * p.apparent_course_rad)
                              ? 1.0
                              : 0.0;
          r.s17 = clamp01(r.s_safety * (1 - p_dchi) * (1 - p_du) - p.gamma_port_17 * p_port);
          r.score = r.s17;
          break;
        }
        case Situation::kNone:
          break;
      }
    }
    if (r.collision) m.collision = true;
    if (r.collision_circle) m.collision_circle = true;
    if (r.min_distance_m < m.min_distance_m) {
      m.min_distance_m = r.min_distance_m;
      m.min_distance_obstacle = r.id;
      m.min_distance_time_s = r.t_cpa_s;
    }
    take_min(m.rule13, r.s13);
    take_min(m.rule14, r.s14);
    take_min(m.rule15, r.s15);
    take_min(m.rule16, r.s16);
    take_min(m.rule17, r.s17);
    take_min(m.colregs_score, r.score);
    m.obstacles.push_back(std::move(r));
  }
  m.min_distance_ratio = m.min_distance_m / p.d_safe_m;

  if (m.manoeuvre.found) {
    const double tm = m.manoeuvre.t_s;
    double best = std::numeric_limits<double>::infinity();
    const ObstacleResult* nearest_obs = nullptr;
    for (const auto& obs : vessels) {
      if (&obs == own) continue;
      double d = distance_at(*own, obs, tm);
      if (d < best) {
        best = d;
        for (const auto& r : m.obstacles)
          if (r.id == obs.info.id) nearest_obs = &r;
      }
    }
    if (std::isfinite(best)) m.range_at_manoeuvre_m = best;
    double t_end = tm + p.clarity_window_s;
    if (nearest_obs) t_end = std::max(t_end, nearest_obs->t_cpa_s);
    Change ch = change_over(*own, tm, t_end);
    m.manoeuvre_course_change_rad = ch.max_abs_rad();
    m.manoeuvre_speed_change_frac = ch.speed_frac;
    double max_off = 0;
    for (const auto& c : cmds)
      if (c.t_s >= tm && c.t_s <= t_end)
        max_off = std::max(max_off, std::fabs(c.course_offset_rad));
    m.manoeuvre_max_offset_rad = max_off;
    m.manoeuvre_clear = ch.max_abs_rad() >= p.apparent_course_rad - 1e-9 ||
                        ch.speed_frac >= p.apparent_speed_frac - 1e-9;
  }

  // Path deviation from the guidance's cross-track error; time lost as the
  // integral of the shortfall of progress along the path versus u_d.
  double sq = 0, lost = 0;
  bool any_progress = false;
  for (size_t i = 0; i < guidance.size(); ++i) {
    const auto& g = guidance[i];
    if (!std::isfinite(g.cross_track_m)) continue;
    m.path_deviation_m = std::max(m.path_deviation_m, std::fabs(g.cross_track_m));
    sq += g.cross_track_m * g.cross_track_m;
    if (i + 1 < guidance.size() && !g.finished && g.speed_mps > 0.1) {
      double dt = guidance[i + 1].t_s - g.t_s;
      if (dt <= 0 || dt > 60) continue;  // a gap in the recording is not sailing time
      const auto& s = own->states[nearest_sample(own->t_s, g.t_s)];
      double chi_path =
          g.leg < path.leg_course_rad.size() ? path.leg_course_rad[g.leg] : g.course_rad;
      double along = s.speed_mps * std::cos(wrap_pi(s.course_rad - chi_path));
      lost += (1 - along / g.speed_mps) * dt;
      any_progress = true;
    }
  }
  if (!guidance.empty()) m.path_deviation_rms_m = std::sqrt(sq / double(guidance.size()));
  if (any_progress) m.time_lost_s = lost;
  return m;
}

TrackingMetrics tracking_metrics(const std::vector<Trajectory>& vessels,
                                 const std::vector<TrackPoint>& tracks, const MetricParams& p,
                                 size_t track_messages) {
  TrackingMetrics t;
  if (tracks.empty() && track_messages == 0) return t;
  t.present = true;
  const Trajectory* own = nullptr;
  for (const auto& v : vessels)
    if (v.info.own_ship) own = &v;
  std::vector<const Trajectory*> obs;
  for (const auto& v : vessels)
    if (&v != own && !v.t_s.empty()) obs.push_back(&v);
  std::map<uint64_t, bool> confirmed;  // id -> ever associated
  std::vector<std::map<uint64_t, int>> ids_of(obs.size());
  std::vector<int> in_range(obs.size(), 0), tracked(obs.size(), 0);
  double sq = 0;
  int n_assoc = 0;
  // Tracks arrive grouped by scan time; process one scan at a time.
  for (size_t i = 0; i < tracks.size();) {
    size_t j = i;
    while (j < tracks.size() && tracks[j].t_s == tracks[i].t_s) ++j;
    const double ts = tracks[i].t_s;
    ++t.scans;
    std::vector<bool> got(obs.size(), false);
    for (size_t k = i; k < j; ++k) {
      const auto& tr = tracks[k];
      if (tr.status != 1) continue;
      confirmed.emplace(tr.id, false);
      double best = p.track_gate_m;
      int bi = -1;
      for (size_t o = 0; o < obs.size(); ++o) {
        const auto& s = obs[o]->states[nearest_sample(obs[o]->t_s, ts)];
        double d = std::hypot(s.north_m - tr.north_m, s.east_m - tr.east_m);
        if (d <= best) best = d, bi = int(o);
      }
      if (bi < 0) continue;
      confirmed[tr.id] = true;
      ids_of[size_t(bi)][tr.id]++;
      got[size_t(bi)] = true;
      sq += best * best;
      ++n_assoc;
    }
    for (size_t o = 0; o < obs.size(); ++o) {
      bool near = !own || distance_at(*own, *obs[o], ts) <= p.track_range_m;
      if (!near) continue;
      ++in_range[o];
      if (got[o]) ++tracked[o];
    }
    i = j;
  }
  // Scans without any track (nothing confirmed or preliminary) are scans too.
  t.scans = std::max(t.scans, int(track_messages));
  t.confirmed_tracks = int(confirmed.size());
  for (const auto& [id, assoc] : confirmed) t.false_tracks += assoc ? 0 : 1;
  if (n_assoc) t.position_rmse_m = std::sqrt(sq / n_assoc);
  double cov = 0;
  int n_cov = 0;
  for (size_t o = 0; o < obs.size(); ++o) {
    if (ids_of[o].size() > 1) t.id_switches += int(ids_of[o].size()) - 1;
    if (in_range[o]) cov += double(tracked[o]) / in_range[o], ++n_cov;
  }
  t.coverage = n_cov ? cov / n_cov : 0;
  return t;
}

namespace {
Json opt(const std::optional<double>& v) {
  return v ? Json(*v) : Json();
}
Json deg(const std::optional<double>& v) {
  return v ? Json(*v / kDeg) : Json();
}
}  // namespace

Json metrics_json(const RunMetrics& m) {
  Json j = Json::object();
  j.set("collision", m.collision);
  j.set("collision_circle", m.collision_circle);
  j.set("min_distance_m", m.min_distance_m);
  j.set("d_safe_m", m.d_safe_m);
  j.set("min_distance_ratio", m.min_distance_ratio);
  j.set("min_distance_obstacle", m.min_distance_obstacle ? Json(*m.min_distance_obstacle) : Json());
  j.set("min_distance_time_s", m.min_distance_time_s);
  j.set("grounding", m.land.grounding);
  j.set("min_distance_to_land_m", m.land.present ? Json(m.land.min_distance_m) : Json());
  j.set("min_distance_to_land_time_s", m.land.present ? Json(m.land.min_distance_time_s) : Json());
  j.set("grounding_time_s", opt(m.land.grounding_time_s));
  j.set("grounding_area", m.land.grounding ? Json(m.land.grounding_area) : Json());
  j.set("first_manoeuvre_time_s", m.manoeuvre.found ? Json(m.manoeuvre.t_s) : Json());
  j.set("first_manoeuvre_side", m.manoeuvre.side);
  j.set("first_manoeuvre_course_offset_deg",
        m.manoeuvre.found ? Json(m.manoeuvre.course_offset_rad / kDeg) : Json());
  j.set("first_manoeuvre_speed_factor",
        m.manoeuvre.found ? Json(m.manoeuvre.speed_factor) : Json());
  j.set("range_at_first_manoeuvre_m", opt(m.range_at_manoeuvre_m));
  j.set("manoeuvre_course_change_deg", deg(m.manoeuvre_course_change_rad));
  j.set("manoeuvre_speed_change_frac", opt(m.manoeuvre_speed_change_frac));
  j.set("manoeuvre_max_course_offset_deg", deg(m.manoeuvre_max_offset_rad));
  j.set("manoeuvre_clear", m.manoeuvre_clear ? Json(*m.manoeuvre_clear) : Json());
  j.set("colregs_score", opt(m.colregs_score));
  Json rules = Json::object();
  rules.set("13", opt(m.rule13));
  rules.set("14", opt(m.rule14));
  rules.set("15", opt(m.rule15));
  rules.set("16", opt(m.rule16));
  rules.set("17", opt(m.rule17));
  j.set("rule_scores", rules);
  j.set("path_deviation_m", m.path_deviation_m);
  j.set("path_deviation_rms_m", m.path_deviation_rms_m);
  j.set("time_lost_s", opt(m.time_lost_s));
  j.set("decisions_switched", m.switching.decisions_switched);
  j.set("side_reversals", m.switching.side_reversals);
  j.set("duration_s", m.duration_s);
  if (m.tracking.present) {
    Json t = Json::object();
    t.set("scans", m.tracking.scans);
    t.set("position_rmse_m", m.tracking.position_rmse_m);
    t.set("confirmed_tracks", m.tracking.confirmed_tracks);
    t.set("false_tracks", m.tracking.false_tracks);
    t.set("false_tracks_per_hour",
          m.duration_s > 0 ? Json(m.tracking.false_tracks * 3600.0 / m.duration_s) : Json());
    t.set("coverage", m.tracking.coverage);
    t.set("id_switches", m.tracking.id_switches);
    j.set("tracking", t);
  } else {
    j.set("tracking", Json());
  }
  Json obs = Json::array();
  for (const auto& r : m.obstacles) {
    Json o = Json::object();
    o.set("id", r.id);
    o.set("name", r.name);
    o.set("situation", situation_name(r.situation));
    o.set("min_distance_m", r.min_distance_m);
    o.set("t_cpa_s", r.t_cpa_s);
    o.set("collision", r.collision);
    o.set("collision_circle", r.collision_circle);
    o.set("t_detect_s", r.t_detect_s >= 0 ? Json(r.t_detect_s) : Json());
    o.set("t_classified_s", r.t_detect_s >= 0 ? Json(r.t_classified_s) : Json());
    o.set("range_at_manoeuvre_m", opt(r.range_at_manoeuvre_m));
    o.set("alpha_cpa_deg", r.alpha_cpa_rad / kDeg);
    o.set("beta_cpa_deg", r.beta_cpa_rad / kDeg);
    o.set("s_range", r.s_range);
    o.set("s_pose", r.s_pose);
    o.set("s_safety", r.s_safety);
    o.set("p_delay", r.p_delay);
    o.set("p_na", r.p_na);
    o.set("s13", opt(r.s13));
    o.set("s14", opt(r.s14));
    o.set("s15", opt(r.s15));
    o.set("s16", opt(r.s16));
    o.set("s17", opt(r.s17));
    o.set("score", opt(r.score));
    obs.push(std::move(o));
  }
  j.set("obstacles", obs);
  return j;
}

Json run_json(const RunIdentity& id, const RunMetrics* m) {
  Json j = Json::object();
  j.set("name", id.name);
  j.set("scenario", id.scenario);
  j.set("seed", id.seed);
  j.set("graph", id.graph);
  j.set("exit_code", id.exit_code);
  j.set("recording", id.recording);
  j.set("error", id.error.empty() ? Json() : Json(id.error));
  if (m) {
    Json mj = metrics_json(*m);
    for (const auto& [k, v] : mj.members()) j.set(k, v);
  } else {
    // A failed run keeps the schema: every required key, null where unknown.
    for (const auto& k : run_json_required_keys())
      if (!j.find(k)) j.set(k, Json());
  }
  return j;
}

const std::vector<std::string>& run_json_required_keys() {
  static const std::vector<std::string> k = {"scenario",
                                             "seed",
                                             "collision",
                                             "grounding",
                                             "min_distance_to_land_m",
                                             "min_distance_m",
                                             "d_safe_m",
                                             "first_manoeuvre_time_s",
                                             "first_manoeuvre_side",
                                             "colregs_score",
                                             "path_deviation_m",
                                             "min_distance_ratio",
                                             "range_at_first_manoeuvre_m",
                                             "manoeuvre_clear",
                                             "rule_scores",
                                             "time_lost_s",
                                             "decisions_switched",
                                             "side_reversals",
                                             "exit_code"};
  return k;
}

}  // namespace pelorus::eval

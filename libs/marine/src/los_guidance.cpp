// Lookahead LOS guidance (see los_guidance.hpp).
#include "pelorus/marine/los_guidance.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "pelorus/marine/angles.hpp"

namespace pelorus::marine {

// Leg geometry is precomputed once: evaluate() runs inside every SB-MPC
// prediction step, so it must not recompute square roots and atan2 per call.
struct LosGuidance::Path {
  struct Leg {
    double sn = 0, se = 0;  // start
    double en = 0, ee = 0;  // end
    double an = 1, ae = 0;  // unit direction (1, 0 for a zero-length leg)
    double len = 0;
    double alpha = 0;  // path-tangential angle
  };
  std::vector<Waypoint> wps;
  std::vector<Leg> legs;  // wps.size() - 1 entries (none for a single waypoint)

  static Leg make_leg(double sn, double se, double en, double ee) {
    Leg l;
    l.sn = sn;
    l.se = se;
    l.en = en;
    l.ee = ee;
    l.len = std::hypot(en - sn, ee - se);
    if (l.len > 0.0) {
      l.an = (en - sn) / l.len;
      l.ae = (ee - se) / l.len;
    }
    l.alpha = std::atan2(l.ae, l.an);
    return l;
  }
};

LosGuidance::LosGuidance(std::vector<Waypoint> waypoints, const LosParams& params)
    : params_(params) {
  if (waypoints.empty()) throw std::invalid_argument("LosGuidance: waypoint list is empty");
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& w = waypoints[i];
    if (!std::isfinite(w.north) || !std::isfinite(w.east) || !std::isfinite(w.speed))
      throw std::invalid_argument("LosGuidance: waypoint " + std::to_string(i) +
                                  " has a non-finite value");
    if (w.speed < 0.0)
      throw std::invalid_argument("LosGuidance: waypoint " + std::to_string(i) +
                                  " has a negative speed");
  }
  if (!(params.lookahead_m > 0.0) || !std::isfinite(params.lookahead_m))
    throw std::invalid_argument("LosGuidance: lookahead_m must be > 0");
  if (!(params.acceptance_radius_m >= 0.0) || !std::isfinite(params.acceptance_radius_m))
    throw std::invalid_argument("LosGuidance: acceptance_radius_m must be >= 0");
  if (!std::isfinite(params.speed_after_finish_mps))
    throw std::invalid_argument("LosGuidance: speed_after_finish_mps must be finite");
  auto path = std::make_shared<Path>();
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
    path->legs.push_back(Path::make_leg(waypoints[i].north, waypoints[i].east,
                                        waypoints[i + 1].north, waypoints[i + 1].east));
  path->wps = std::move(waypoints);
  path_ = std::move(path);
}

bool LosGuidance::empty() const {
  return !path_ || path_->wps.empty();
}

std::span<const Waypoint> LosGuidance::waypoints() const {
  if (!path_) return {};
  return {path_->wps.data(), path_->wps.size()};
}

void LosGuidance::reset(std::uint32_t leg) {
  state_ = LosState{};
  state_.leg = leg;
}

Reference LosGuidance::update(double north, double east) {
  return evaluate(state_, north, east);
}

Reference LosGuidance::evaluate(LosState& st, double north, double east) const {
  Reference ref;
  if (empty()) {
    ref.finished = true;
    return ref;
  }
  const Path& p = *path_;
  const std::size_t n = p.wps.size();
  const std::uint32_t last_leg = n == 1 ? 0u : static_cast<std::uint32_t>(n - 2);
  if (st.leg > last_leg) {
    st.leg = last_leg;
    st.finished = true;
  }
  Path::Leg single;
  if (n == 1) {
    if (!st.have_start) {
      st.have_start = true;
      st.start_north = north;
      st.start_east = east;
    }
    single = Path::make_leg(st.start_north, st.start_east, p.wps[0].north, p.wps[0].east);
  }
  const double r2 = params_.acceptance_radius_m * params_.acceptance_radius_m;
  const Path::Leg* leg = n == 1 ? &single : &p.legs[st.leg];
  // Switch legs; a loop because a ship may be inside several consecutive circles.
  while (!st.finished) {
    const double along = (north - leg->sn) * leg->an + (east - leg->se) * leg->ae;
    const double dn = leg->en - north, de = leg->ee - east;
    const bool reached =
        leg->len <= 0.0 || dn * dn + de * de <= r2 || (params_.switch_on_pass && along >= leg->len);
    if (!reached) break;
    if (st.leg >= last_leg) {
      st.finished = true;
    } else {
      ++st.leg;
      leg = &p.legs[st.leg];
    }
  }

  const std::size_t end_wp = n == 1 ? 0 : st.leg + 1;
  // A zero-length final leg has no direction; fall back to pointing at its end.
  const double alpha = leg->len > 0.0 ? leg->alpha : std::atan2(leg->ee - east, leg->en - north);
  ref.path_course = alpha;
  ref.along_track = (north - leg->sn) * leg->an + (east - leg->se) * leg->ae;
  ref.cross_track = -(north - leg->sn) * leg->ae + (east - leg->se) * leg->an;
  ref.leg = st.leg;
  ref.finished = st.finished;
  ref.speed = p.wps[end_wp].speed;
  if (st.finished) {
    ref.course = ref.path_course;
    if (params_.speed_after_finish_mps >= 0.0) ref.speed = params_.speed_after_finish_mps;
  } else {
    ref.course = wrap_to_pi(alpha + std::atan(-ref.cross_track / params_.lookahead_m));
  }
  return ref;
}

}  // namespace pelorus::marine

// Lookahead LOS guidance (see los_guidance.hpp).
#include "pelorus/marine/los_guidance.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "pelorus/marine/angles.hpp"

namespace pelorus::marine {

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
  waypoints_ = std::make_shared<const std::vector<Waypoint>>(std::move(waypoints));
}

std::span<const Waypoint> LosGuidance::waypoints() const {
  if (!waypoints_) return {};
  return {waypoints_->data(), waypoints_->size()};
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
  const std::vector<Waypoint>& wp = *waypoints_;
  const std::size_t n = wp.size();
  if (n == 1 && !st.have_start) {
    st.have_start = true;
    st.start_north = north;
    st.start_east = east;
  }
  const std::uint32_t last_leg = n == 1 ? 0u : static_cast<std::uint32_t>(n - 2);
  if (st.leg > last_leg) {
    st.leg = last_leg;
    st.finished = true;
  }

  double sn = 0, se = 0, en = 0, ee = 0, len = 0, an = 1, ae = 0;
  auto load = [&](std::uint32_t k) {
    if (n == 1) {
      sn = st.start_north;
      se = st.start_east;
      en = wp[0].north;
      ee = wp[0].east;
    } else {
      sn = wp[k].north;
      se = wp[k].east;
      en = wp[k + 1].north;
      ee = wp[k + 1].east;
    }
    len = std::hypot(en - sn, ee - se);
    if (len > 0.0) {
      an = (en - sn) / len;
      ae = (ee - se) / len;
    }
  };
  load(st.leg);
  // Switch legs; a loop because a ship may be inside several consecutive circles.
  while (!st.finished) {
    const double along = (north - sn) * an + (east - se) * ae;
    const bool reached = len <= 0.0 ||
                         std::hypot(en - north, ee - east) <= params_.acceptance_radius_m ||
                         (params_.switch_on_pass && along >= len);
    if (!reached) break;
    if (st.leg >= last_leg) {
      st.finished = true;
    } else {
      ++st.leg;
      load(st.leg);
    }
  }

  const std::size_t end_wp = n == 1 ? 0 : st.leg + 1;
  // A zero-length final leg has no direction; fall back to pointing at its end.
  double alpha = len > 0.0 ? std::atan2(ae, an) : std::atan2(ee - east, en - north);
  ref.path_course = wrap_to_pi(alpha);
  ref.along_track = (north - sn) * an + (east - se) * ae;
  ref.cross_track = -(north - sn) * ae + (east - se) * an;
  ref.leg = st.leg;
  ref.finished = st.finished;
  ref.speed = wp[end_wp].speed;
  if (st.finished) {
    ref.course = ref.path_course;
    if (params_.speed_after_finish_mps >= 0.0) ref.speed = params_.speed_after_finish_mps;
  } else {
    ref.course = wrap_to_pi(alpha + std::atan(-ref.cross_track / params_.lookahead_m));
  }
  return ref;
}

}  // namespace pelorus::marine

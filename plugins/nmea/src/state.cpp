#include "state.hpp"

#include <cmath>
#include <cstring>
#include <type_traits>
#include <variant>

namespace pelorus::nmea_plugin {

using namespace pelorus::nmea;

bool OwnShip::update(const NavSentence& s, int64_t now) {
  bool changed = false;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Gga>) {
          if (v.quality > 0 && v.lat_deg && v.lon_deg) {
            lat_ = *v.lat_deg;
            lon_ = *v.lon_deg;
            pos_ns_ = now;
            changed = true;
          }
        } else if constexpr (std::is_same_v<T, Rmc>) {
          if (v.valid && v.lat_deg && v.lon_deg) {
            lat_ = *v.lat_deg;
            lon_ = *v.lon_deg;
            pos_ns_ = now;
            changed = true;
          }
          if (v.valid && v.sog_kn) {
            sog_kn_ = *v.sog_kn;
            // Course is undefined when stopped; keep the last one then.
            if (v.cog_true_deg) cog_deg_ = *v.cog_true_deg;
            vel_ns_ = now;
            changed = true;
          }
          if (v.magnetic_variation_deg) variation_deg_ = v.magnetic_variation_deg;
        } else if constexpr (std::is_same_v<T, Gll>) {
          if (v.valid && v.lat_deg && v.lon_deg) {
            lat_ = *v.lat_deg;
            lon_ = *v.lon_deg;
            pos_ns_ = now;
            changed = true;
          }
        } else if constexpr (std::is_same_v<T, Vtg>) {
          if (v.sog_kn && v.mode != 'N') {
            sog_kn_ = *v.sog_kn;
            if (v.cog_true_deg) cog_deg_ = *v.cog_true_deg;
            vel_ns_ = now;
            changed = true;
          }
        } else if constexpr (std::is_same_v<T, Hdt>) {
          if (v.heading_true_deg) {
            heading_deg_ = *v.heading_true_deg;
            heading_ns_ = true_heading_ns_ = now;
            changed = true;
          }
        } else if constexpr (std::is_same_v<T, Ths>) {
          if (v.heading_true_deg && v.mode != 'V') {
            heading_deg_ = *v.heading_true_deg;
            heading_ns_ = true_heading_ns_ = now;
            changed = true;
          }
        } else if constexpr (std::is_same_v<T, Rot>) {
          if (v.valid && v.rate_deg_per_min) {
            rot_dpm_ = *v.rate_deg_per_min;
            rot_ns_ = now;
            changed = true;
          }
        } else if constexpr (std::is_same_v<T, Hdg>) {
          if (v.variation_deg) variation_deg_ = v.variation_deg;
          // A true heading (HDT/THS) always wins; magnetic only if allowed.
          if (opts_.use_magnetic_heading && v.heading_magnetic_deg &&
              !fresh(true_heading_ns_, now)) {
            double var = variation_deg_.value_or(opts_.magnetic_variation_deg);
            heading_deg_ = *v.heading_magnetic_deg + v.deviation_deg.value_or(0.0) + var;
            heading_ns_ = now;
            changed = true;
          }
        }
      },
      s);
  return changed;
}

pel_nav_state_t OwnShip::state(int64_t now) const {
  pel_nav_state_t m;
  std::memset(&m, 0, sizeof m);
  m.header.struct_size = sizeof m;
  m.header.stamp_ns = now;
  const double deg = LocalFrame::kDeg;
  if (fresh(pos_ns_, now)) {
    m.valid |= PEL_NAV_VALID_POSITION | PEL_NAV_VALID_LATLON;
    frame_.to_ned(lat_, lon_, m.north_m, m.east_m);
    m.lat_rad = lat_ * deg;
    m.lon_rad = lon_ * deg;
  }
  bool heading = fresh(heading_ns_, now);
  if (heading) {
    m.valid |= PEL_NAV_VALID_HEADING;
    m.heading_rad = wrap_pi(heading_deg_ * deg);
  }
  if (fresh(vel_ns_, now)) {
    m.valid |= PEL_NAV_VALID_VELOCITY;
    m.speed_mps = sog_kn_ * kKnot;
    m.course_rad = wrap_pi(cog_deg_ * deg);
    // Body-fixed velocity over ground from SOG/COG and heading (crab angle);
    // without a heading, assume the bow points along the course.
    double crab = heading ? wrap_pi(m.course_rad - m.heading_rad) : 0.0;
    m.surge_mps = m.speed_mps * std::cos(crab);
    m.sway_mps = m.speed_mps * std::sin(crab);
  }
  if (fresh(rot_ns_, now)) m.yaw_rate_radps = rot_dpm_ * deg / 60.0;
  return m;
}

bool AisTable::update(const Json& message, int64_t now) {
  AisSummary s = summarize(message);
  if (s.mmsi == 0) return false;
  if (nmea::member(message, "own_ship")) return false;  // VDO: our own transponder
  Entry& e = targets_[s.mmsi];
  pel_ais_target_t& t = e.t;
  t.mmsi = s.mmsi;
  const double deg = LocalFrame::kDeg;
  if (s.to_bow_m) {
    t.to_bow_m = *s.to_bow_m;
    t.to_stern_m = *s.to_stern_m;
    t.to_port_m = *s.to_port_m;
    t.to_starboard_m = *s.to_starboard_m;
    t.flags |= PEL_AIS_HAS_DIMENSIONS;
  }
  if (s.name) {
    std::memset(t.name, 0, sizeof t.name);
    std::strncpy(t.name, s.name->c_str(), sizeof t.name - 1);
  }
  if (!s.is_position || !s.lat_deg) return false;
  e.has_position = true;
  t.report_stamp_ns = now;
  if (opts_.fix_time_from_second) {
    const Json* sec = nmea::member(message, "second");
    if (sec && sec->is_number() && sec->get<int64_t>() >= 0 && sec->get<int64_t>() < 60) {
      // The fix is at most 59 s old: the last instant before `now` whose UTC
      // second matches.
      int64_t now_s = now / 1000000000LL;
      int64_t lag_s = ((now_s % 60) - sec->get<int64_t>() + 60) % 60;
      t.report_stamp_ns = (now_s - lag_s) * 1000000000LL;
    }
  }
  t.msg_type = static_cast<uint32_t>(s.type);
  t.lat_rad = *s.lat_deg * deg;
  t.lon_rad = *s.lon_deg * deg;
  frame_.to_ned(*s.lat_deg, *s.lon_deg, t.north_m, t.east_m);
  t.flags &= PEL_AIS_HAS_DIMENSIONS;
  if (s.sog_kn) {
    t.sog_mps = *s.sog_kn * kKnot;
    t.flags |= PEL_AIS_HAS_SPEED;
  }
  if (s.cog_deg) {
    t.cog_rad = wrap_pi(*s.cog_deg * deg);
    t.flags |= PEL_AIS_HAS_COURSE;
  }
  if (s.heading_deg) {
    t.heading_rad = wrap_pi(*s.heading_deg * deg);
    t.flags |= PEL_AIS_HAS_HEADING;
  }
  t.nav_status = static_cast<uint32_t>(s.nav_status.value_or(15));
  return true;
}

std::vector<pel_ais_target_t> AisTable::snapshot(int64_t now) {
  std::vector<pel_ais_target_t> out;
  for (auto it = targets_.begin(); it != targets_.end();) {
    const Entry& e = it->second;
    bool stale =
        e.has_position && static_cast<double>(now - e.t.report_stamp_ns) * 1e-9 > opts_.max_age_s;
    if (stale) {
      it = targets_.erase(it);
      continue;
    }
    if (e.has_position) out.push_back(e.t);
    ++it;
  }
  // Static-only entries (no position yet) stay so their dimensions are ready,
  // but are bounded so a static-data flood cannot grow the table without end.
  if (targets_.size() > 4096) {
    for (auto it = targets_.begin(); it != targets_.end() && targets_.size() > 4096;) {
      if (!it->second.has_position) {
        it = targets_.erase(it);
      } else {
        ++it;
      }
    }
  }
  return out;
}

}  // namespace pelorus::nmea_plugin

#include "delta.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

#include "pelorus/marine/angles.hpp"

namespace pelorus::signalk {
namespace {

using marine::wrap_to_2pi;
using marine::wrap_to_pi;

bool finite(double v) {
  return std::isfinite(v);
}

json make_delta(const std::string& context, int64_t stamp_ns, const EncodeOptions& o, json values) {
  json update = {{"$source", o.source_label}, {"values", std::move(values)}};
  if (o.timestamps) update["timestamp"] = iso8601(stamp_ns);
  return {{"context", context}, {"updates", json::array({std::move(update)})}};
}

json value(const std::string& path, json v) {
  return {{"path", path}, {"value", std::move(v)}};
}

bool add_position(json& values, const EncodeOptions& o, double north, double east) {
  double lat, lon;
  o.frame.to_latlon(north, east, lat, lon);
  if (!finite(lat) || !finite(lon) || std::fabs(lat) > 90) return false;
  values.push_back(value("navigation.position", {{"longitude", lon}, {"latitude", lat}}));
  return true;
}

const char* track_status(uint32_t s) {
  switch (s) {
    case PEL_TRACK_PRELIMINARY:
      return "acquiring";
    case PEL_TRACK_CONFIRMED:
      return "tracking";
    case PEL_TRACK_TERMINATED:
      return "lost";
    default:
      return "unknown";
  }
}

}  // namespace

std::string iso8601(int64_t unix_ns) {
  int64_t ms = unix_ns / 1000000;
  if (unix_ns < 0 && unix_ns % 1000000) --ms;
  std::time_t s = static_cast<std::time_t>(ms >= 0 ? ms / 1000 : (ms - 999) / 1000);
  int frac = static_cast<int>(ms - static_cast<int64_t>(s) * 1000);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, frac);
  return buf;
}

uint32_t fnv1a32(std::string_view s) {
  uint32_t h = 2166136261u;
  for (unsigned char c : s) h = (h ^ c) * 16777619u;
  return h;
}

std::string track_context(uint64_t track_id, uint32_t ns) {
  // Version-4 layout (the version and variant nibbles set) so that servers validating the
  // uuid form accept it; the rest is the namespace and the track id, not random.
  char buf[96];
  std::snprintf(buf, sizeof buf, "vessels.urn:mrn:signalk:uuid:%08x-%04x-4000-8000-%012llx", ns,
                static_cast<unsigned>((track_id >> 48) & 0xffff),
                static_cast<unsigned long long>(track_id & 0xffffffffffffull));
  return buf;
}

std::string ais_context(uint32_t mmsi) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "vessels.urn:mrn:imo:mmsi:%09u", mmsi);
  return buf;
}

std::optional<json> encode_own_ship(const pel_nav_state_t& n, int64_t stamp_ns,
                                    const EncodeOptions& o) {
  json v = json::array();
  if ((n.valid & PEL_NAV_VALID_POSITION) && finite(n.north_m) && finite(n.east_m))
    add_position(v, o, n.north_m, n.east_m);
  if ((n.valid & PEL_NAV_VALID_VELOCITY) && finite(n.course_rad) && finite(n.speed_mps)) {
    v.push_back(value("navigation.courseOverGroundTrue", wrap_to_2pi(n.course_rad)));
    v.push_back(value("navigation.speedOverGround", n.speed_mps));
  }
  if ((n.valid & PEL_NAV_VALID_HEADING) && finite(n.heading_rad))
    v.push_back(value("navigation.headingTrue", wrap_to_2pi(n.heading_rad)));
  if (n.valid && finite(n.yaw_rate_radps))
    v.push_back(value("navigation.rateOfTurn", n.yaw_rate_radps));
  if (v.empty()) return std::nullopt;
  return make_delta("vessels.self", stamp_ns, o, std::move(v));
}

std::optional<json> encode_track(const pel_track_t& t, const pel_nav_state_t* own, int64_t stamp_ns,
                                 const EncodeOptions& o) {
  for (double s : t.state)
    if (!finite(s)) return std::nullopt;
  json v = json::array();
  v.push_back(value("", {{"name", "Radar target " + std::to_string(t.id)}}));
  if (!add_position(v, o, t.state[0], t.state[1])) return std::nullopt;
  const double vn = t.state[2], ve = t.state[3];
  v.push_back(value("navigation.courseOverGroundTrue", wrap_to_2pi(std::atan2(ve, vn))));
  v.push_back(value("navigation.speedOverGround", std::hypot(vn, ve)));
  if (t.length_m > 0 && finite(t.length_m))
    v.push_back(value("design.length", {{"overall", t.length_m}}));
  v.push_back(value("pelorus.track.id", t.id));
  v.push_back(value("pelorus.track.status", track_status(t.status)));
  if (finite(t.existence)) v.push_back(value("pelorus.track.existence", t.existence));
  if (own && (own->valid & PEL_NAV_VALID_POSITION) && finite(own->north_m) && finite(own->east_m)) {
    const double dn = t.state[0] - own->north_m, de = t.state[1] - own->east_m;
    v.push_back(value("pelorus.track.range", std::hypot(dn, de)));
    v.push_back(value("pelorus.track.bearingTrue", wrap_to_2pi(std::atan2(de, dn))));
    double own_vn = 0, own_ve = 0;
    if ((own->valid & PEL_NAV_VALID_VELOCITY) && finite(own->course_rad) &&
        finite(own->speed_mps)) {
      own_vn = own->speed_mps * std::cos(own->course_rad);
      own_ve = own->speed_mps * std::sin(own->course_rad);
    }
    // Straight-line CPA of the two velocity vectors, as an ARPA (and the NMEA TTM) reports it.
    const double rvn = vn - own_vn, rve = ve - own_ve, v2 = rvn * rvn + rve * rve;
    double tcpa = 0, cpa = std::hypot(dn, de);
    if (v2 > 1e-6) {
      tcpa = -(dn * rvn + de * rve) / v2;
      cpa = std::hypot(dn + rvn * tcpa, de + rve * tcpa);
    }
    v.push_back(value("navigation.closestApproach", {{"distance", cpa}, {"timeTo", tcpa}}));
  }
  return make_delta(track_context(t.id, o.uuid_namespace), stamp_ns, o, std::move(v));
}

std::optional<json> encode_ais(const pel_ais_target_t& t, int64_t stamp_ns,
                               const EncodeOptions& o) {
  if (t.mmsi == 0 || !finite(t.lat_rad) || !finite(t.lon_rad)) return std::nullopt;
  json v = json::array();
  json root = {{"mmsi", std::to_string(t.mmsi)}};
  std::string name(t.name, strnlen(t.name, sizeof t.name));
  while (!name.empty() && (name.back() == ' ' || name.back() == '@')) name.pop_back();
  if (!name.empty()) root["name"] = name;
  v.push_back(value("", root));
  // The AIS position itself (not NED back to lat/lon): no conversion error on the way.
  const double deg = nmea::LocalFrame::kDeg;
  v.push_back(value("navigation.position",
                    {{"longitude", t.lon_rad / deg}, {"latitude", t.lat_rad / deg}}));
  if ((t.flags & PEL_AIS_HAS_COURSE) && finite(t.cog_rad))
    v.push_back(value("navigation.courseOverGroundTrue", wrap_to_2pi(t.cog_rad)));
  if ((t.flags & PEL_AIS_HAS_SPEED) && finite(t.sog_mps))
    v.push_back(value("navigation.speedOverGround", t.sog_mps));
  if ((t.flags & PEL_AIS_HAS_HEADING) && finite(t.heading_rad))
    v.push_back(value("navigation.headingTrue", wrap_to_2pi(t.heading_rad)));
  if (t.flags & PEL_AIS_HAS_DIMENSIONS) {
    const double len = t.to_bow_m + t.to_stern_m, beam = t.to_port_m + t.to_starboard_m;
    if (len > 0 && finite(len)) v.push_back(value("design.length", {{"overall", len}}));
    if (beam > 0 && finite(beam)) v.push_back(value("design.beam", beam));
  }
  return make_delta(ais_context(t.mmsi), stamp_ns, o, std::move(v));
}

json encode_colav(const pel_colav_command_t& c, int64_t stamp_ns, const EncodeOptions& o) {
  json v = json::array();
  v.push_back(value("pelorus.colav.active", c.active != 0));
  v.push_back(value("pelorus.colav.behaviour", c.behaviour));
  if (c.mode == PEL_COLAV_REFERENCES) {
    v.push_back(value("pelorus.colav.mode", "references"));
    if (finite(c.course_ref_rad))
      v.push_back(value("pelorus.colav.courseReference", wrap_to_2pi(c.course_ref_rad)));
    if (finite(c.speed_ref_mps))
      v.push_back(value("pelorus.colav.speedReference", c.speed_ref_mps));
  } else {
    v.push_back(value("pelorus.colav.mode", "offsets"));
    if (finite(c.course_offset_rad))
      v.push_back(value("pelorus.colav.courseOffset", wrap_to_pi(c.course_offset_rad)));
    if (finite(c.speed_factor)) v.push_back(value("pelorus.colav.speedFactor", c.speed_factor));
  }
  return make_delta("vessels.self", stamp_ns, o, std::move(v));
}

// ---- input

namespace {

bool number(const json& j, double& out) {
  if (!j.is_number()) return false;
  out = j.get<double>();
  return std::isfinite(out);
}

}  // namespace

Decoded decode(std::string_view text, const std::string& self_context) {
  Decoded d;
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    d.kind = Decoded::Kind::kMalformed;
    // nlohmann counts the bytes read including the offending one; report its 0-based offset.
    d.error = "malformed JSON at byte offset " + std::to_string(e.byte ? e.byte - 1 : 0) + " of " +
              std::to_string(text.size());
    return d;
  }
  if (!j.is_object()) {
    d.kind = Decoded::Kind::kMalformed;
    d.error = std::string("message is a JSON ") + j.type_name() + ", not an object";
    return d;
  }
  if (!j.contains("updates")) {
    if (j.contains("roles") || j.contains("self")) {
      d.kind = Decoded::Kind::kHello;
      if (auto it = j.find("self"); it != j.end() && it->is_string()) d.self = *it;
    }
    return d;  // kOther: e.g. a request/response message
  }
  auto malformed = [&](const std::string& what) {
    d = Decoded{};
    d.kind = Decoded::Kind::kMalformed;
    d.error = what;
    return d;
  };
  const json& updates = j["updates"];
  if (!updates.is_array()) return malformed("'updates' is not an array");
  if (auto it = j.find("context"); it != j.end()) {
    if (!it->is_string()) return malformed("'context' is not a string");
    const std::string& c = it->get_ref<const std::string&>();
    if (c != "vessels.self" && (self_context.empty() || c != self_context)) return d;
  }
  d.kind = Decoded::Kind::kDelta;
  for (size_t u = 0; u < updates.size(); ++u) {
    const json& up = updates[u];
    const std::string where = "updates[" + std::to_string(u) + "]";
    if (!up.is_object()) return malformed(where + " is not an object");
    auto vit = up.find("values");
    if (vit == up.end()) continue;  // a meta-only update
    if (!vit->is_array()) return malformed(where + ".values is not an array");
    for (size_t i = 0; i < vit->size(); ++i) {
      const json& pv = (*vit)[i];
      const std::string at = where + ".values[" + std::to_string(i) + "]";
      if (!pv.is_object()) return malformed(at + " is not an object");
      auto p = pv.find("path");
      if (p == pv.end() || !p->is_string()) return malformed(at + " has no string 'path'");
      auto val = pv.find("value");
      if (val == pv.end()) return malformed(at + " has no 'value'");
      const std::string& path = p->get_ref<const std::string&>();
      double x = 0;
      if (path == "navigation.position") {
        double lat = 0, lon = 0;
        if (val->is_object() && val->contains("latitude") && val->contains("longitude") &&
            number((*val)["latitude"], lat) && number((*val)["longitude"], lon) &&
            std::fabs(lat) <= 90 && std::fabs(lon) <= 180) {
          d.nav.lat_deg = lat;
          d.nav.lon_deg = lon;
        } else {
          ++d.rejected_values;
        }
      } else if (path == "navigation.courseOverGroundTrue") {
        number(*val, x) ? (void)(d.nav.cog_rad = x) : (void)++d.rejected_values;
      } else if (path == "navigation.speedOverGround") {
        number(*val, x) && x >= 0 ? (void)(d.nav.sog_mps = x) : (void)++d.rejected_values;
      } else if (path == "navigation.headingTrue") {
        number(*val, x) ? (void)(d.nav.heading_rad = x) : (void)++d.rejected_values;
      } else if (path == "navigation.rateOfTurn") {
        number(*val, x) ? (void)(d.nav.rot_radps = x) : (void)++d.rejected_values;
      }
    }
  }
  return d;
}

}  // namespace pelorus::signalk

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::scenario {

namespace {

// Shortest text that reads back to the value rounded to 1e-6 (micrometres,
// micro-degrees): avoids 44.99999999999999 in hand-editable files.
std::string num(double v) {
  double r = std::round(v * 1e6) / 1e6;
  if (r == 0.0) r = 0.0;  // no "-0"
  return fmt::format("{}", r);
}

std::string deg360(double rad) {
  double d = rad / kDegToRad;
  d = std::fmod(d, 360.0);
  if (d < 0) d += 360.0;
  if (std::round(d * 1e6) / 1e6 >= 360.0) d = 0.0;
  return num(d);
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

std::string path_for(const std::string& p, const std::string& rel_dir) {
  if (rel_dir.empty() || p.empty()) return p;
  return std::filesystem::path(p).lexically_relative(rel_dir).string();
}

void waypoints(std::ostream& o, const std::vector<Waypoint>& wps, const std::string& indent) {
  for (const Waypoint& w : wps)
    o << indent << "- {north_m: " << num(w.north_m) << ", east_m: " << num(w.east_m)
      << ", speed_mps: " << num(w.speed_mps) << "}\n";
}

void start(std::ostream& o, const StartState& s, const std::string& indent) {
  o << indent << "start: {north_m: " << num(s.north_m) << ", east_m: " << num(s.east_m)
    << ", course_deg: " << deg360(s.course_rad);
  if (std::abs(wrap_pi(s.heading_rad - s.course_rad)) > 1e-12)
    o << ", heading_deg: " << deg360(s.heading_rad);
  o << ", speed_mps: " << num(s.speed_mps) << "}\n";
}

}  // namespace

std::string write_scenario(const Scenario& s, const std::string& rel_dir) {
  std::ostringstream o;
  o << "schema: pelorus.scenario/1\n";
  o << "name: " << quote(s.name) << "\n";
  if (!s.description.empty()) o << "description: " << quote(s.description) << "\n";
  o << "duration_s: " << num(s.duration_s) << "\n";
  if (s.origin.has_latlon) {
    o << "origin: {lat_deg: " << fmt::format("{:.9f}", s.origin.lat_rad / kDegToRad)
      << ", lon_deg: " << fmt::format("{:.9f}", s.origin.lon_rad / kDegToRad) << "}";
    if (s.origin.utm_zone)
      o << "  # UTM zone " << *s.origin.utm_zone << "N north " << num(s.origin.utm_north_m)
        << " east " << num(s.origin.utm_east_m);
    o << "\n";
  }
  const Vessel& os = s.own_ship;
  o << "own_ship:\n";
  o << "  name: " << quote(os.name) << "\n";
  o << "  vessel: " << quote(path_for(os.params_file, rel_dir)) << "\n";
  o << "  length_m: " << num(os.length_m) << "\n  width_m: " << num(os.width_m) << "\n";
  start(o, os.start, "  ");
  o << "  waypoints:\n";
  waypoints(o, s.own_mission, "    ");
  if (!s.vessels.empty()) o << "vessels:\n";
  for (const Vessel& v : s.vessels) {
    o << "  - name: " << quote(v.name) << "\n";
    o << "    length_m: " << num(v.length_m) << "\n    width_m: " << num(v.width_m) << "\n";
    if (!v.params_file.empty()) {
      o << "    vessel: " << quote(path_for(v.params_file, rel_dir)) << "\n";
    } else {
      o << "    kinematic: {max_turn_rate_degps: "
        << num(v.kinematic.max_turn_rate_radps / kDegToRad)
        << ", max_accel_mps2: " << num(v.kinematic.max_accel_mps2) << "}\n";
    }
    start(o, v.start, "    ");
    const Behaviour& b = v.behaviour;
    o << "    behaviour:\n      type: " << to_string(b.type) << "\n";
    if (!b.waypoints.empty()) {
      o << "      waypoints:\n";
      waypoints(o, b.waypoints, "        ");
    }
    if (!b.manoeuvres.empty()) {
      o << "      manoeuvres:\n";
      for (const Manoeuvre& m : b.manoeuvres) {
        o << "        - {t_s: " << num(m.t_s);
        if (m.course_rad) o << ", course_deg: " << deg360(*m.course_rad);
        if (m.speed_mps) o << ", speed_mps: " << num(*m.speed_mps);
        o << "}\n";
      }
    }
    if (b.type == BehaviourType::kColregs || b.type == BehaviourType::kNonCooperating) {
      const ColregsParams& p = b.colregs;
      o << "      detect_range_m: " << num(p.detect_range_m)
        << "\n      safe_distance_m: " << num(p.safe_distance_m)
        << "\n      horizon_s: " << num(p.horizon_s)
        << "\n      turn_deg: " << num(p.turn_rad / kDegToRad)
        << "\n      resume_distance_m: " << num(p.resume_distance_m) << "\n";
      if (b.type == BehaviourType::kNonCooperating)
        o << "      wrong_way_turn: " << (b.wrong_way_turn ? "true" : "false") << "\n";
    }
    const bool default_coop = b.type == BehaviourType::kColregs;
    if (v.cooperating != default_coop)
      o << "    cooperating: " << (v.cooperating ? "true" : "false") << "\n";
  }
  const Environment& e = s.environment;
  const NavNoise& z = e.nav_noise;
  const bool any_noise = z.position_m > 0 || z.heading_rad > 0 || z.speed_mps > 0 ||
                         z.yaw_rate_radps > 0 || z.course_rad > 0;
  if (e.current_north_mps != 0.0 || e.current_east_mps != 0.0 || any_noise) {
    o << "environment:\n";
    if (e.current_north_mps != 0.0 || e.current_east_mps != 0.0)
      o << "  current: {north_mps: " << num(e.current_north_mps)
        << ", east_mps: " << num(e.current_east_mps) << "}\n";
    if (any_noise)
      o << "  nav_noise: {position_m: " << num(z.position_m)
        << ", heading_deg: " << num(z.heading_rad / kDegToRad)
        << ", speed_mps: " << num(z.speed_mps)
        << ", yaw_rate_degps: " << num(z.yaw_rate_radps / kDegToRad)
        << ", course_deg: " << num(z.course_rad / kDegToRad) << "}\n";
  }
  if (!s.areas.empty()) o << "areas:\n";
  for (const Area& a : s.areas) {
    o << "  - name: " << quote(a.name)
      << "\n    type: " << (a.type == AreaType::kLand ? "land" : "no_go")
      << "\n    frame: ned\n    points:\n";
    for (const PointNE& p : a.vertices)
      o << "      - [" << num(p.north_m) << ", " << num(p.east_m) << "]\n";
  }
  return o.str();
}

}  // namespace pelorus::scenario

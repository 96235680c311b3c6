#include "pelorus/scenario/loader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "pelorus/scenario/geometry.hpp"
#include "yaml_reader.hpp"

namespace pelorus::scenario {

ScenarioError::ScenarioError(std::string file, int line, int column, std::string reason)
    : std::runtime_error(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         reason),
      file_(std::move(file)),
      line_(line),
      column_(column),
      reason_(std::move(reason)) {}

const char* to_string(BehaviourType t) {
  switch (t) {
    case BehaviourType::kConstantVelocity:
      return "constant_velocity";
    case BehaviourType::kWaypoints:
      return "waypoints";
    case BehaviourType::kScheduled:
      return "scheduled";
    case BehaviourType::kColregs:
      return "colregs";
    case BehaviourType::kNonCooperating:
      return "non_cooperating";
  }
  return "?";
}

bool clamp_own_speeds(Scenario& s, double max_speed_mps) {
  if (!(max_speed_mps > 0.0)) return false;
  double worst = 0.0;
  for (Waypoint& w : s.own_mission) {
    if (w.speed_mps > max_speed_mps) {
      worst = std::max(worst, w.speed_mps);
      w.speed_mps = max_speed_mps;
    }
  }
  if (worst == 0.0) return false;
  std::ostringstream os;
  os.precision(3);
  os << "own ship asks for " << worst << " m/s, but its vessel model reaches at most "
     << max_speed_mps << " m/s; sailing at " << max_speed_mps << " m/s instead";
  s.warnings.push_back(os.str());
  return true;
}

void recenter(Scenario& s, PointNE o) {
  auto shift = [&](double& n, double& e) {
    n -= o.north_m;
    e -= o.east_m;
  };
  auto shift_vessel = [&](Vessel& v) {
    shift(v.start.north_m, v.start.east_m);
    for (Waypoint& w : v.behaviour.waypoints) shift(w.north_m, w.east_m);
  };
  shift_vessel(s.own_ship);
  for (Waypoint& w : s.own_mission) shift(w.north_m, w.east_m);
  for (Vessel& v : s.vessels) shift_vessel(v);
  for (Area& a : s.areas)
    for (PointNE& p : a.vertices) shift(p.north_m, p.east_m);
  if (s.origin.utm_zone) {
    s.origin.utm_north_m += o.north_m;
    s.origin.utm_east_m += o.east_m;
    const auto [lat, lon] =
        utm_to_latlon(*s.origin.utm_zone, s.origin.utm_north_m, s.origin.utm_east_m);
    s.origin.lat_rad = lat;
    s.origin.lon_rad = lon;
  } else if (s.origin.has_latlon) {
    const auto [lat, lon] = ne_to_latlon(s.origin.lat_rad, s.origin.lon_rad, o);
    s.origin.lat_rad = lat;
    s.origin.lon_rad = lon;
  }
}

namespace detail {
Scenario load_colav_simulator(const Ctx& c, const YAML::Node& root, const LoadOptions& opt);
}

namespace {

using detail::Ctx;
using detail::fail;
using detail::Map;

constexpr const char* kSchema = "pelorus.scenario/1";

// Exactly one of two spellings of the same quantity (e.g. speed_mps / speed_kn).
std::optional<double> one_of(const Map& m, const char* a, double scale_a, const char* b,
                             double scale_b) {
  if (m.has(a) && m.has(b))
    fail(m.ctx(), m.get(b),
         "both '" + std::string(a) + "' and '" + b + "' given in " + m.what() + "; use one");
  if (auto v = m.opt_number(a)) return *v * scale_a;
  if (auto v = m.opt_number(b)) return *v * scale_b;
  return std::nullopt;
}

std::optional<double> speed(const Map& m) {
  auto v = one_of(m, "speed_mps", 1.0, "speed_kn", kKnotToMps);
  if (v && *v < 0.0)
    fail(m.ctx(), m.get(m.has("speed_mps") ? "speed_mps" : "speed_kn"),
         "negative speed in " + m.what());
  return v;
}

double non_negative(const Map& m, const char* key, double def) {
  auto v = m.opt_number(key);
  if (!v) return def;
  if (*v < 0.0) fail(m.ctx(), m.get(key), m.what() + "." + key + " must not be negative");
  return *v;
}

double positive(const Map& m, const char* key) {
  const double v = m.number(key);
  if (!(v > 0.0)) {
    fail(m.ctx(), m.get(key),
         m.what() + "." + key + (v < 0.0 ? " must not be negative" : " must be positive") +
             " (got " + m.get(key).Scalar() + ")");
  }
  return v;
}

struct Parser {
  const Ctx& c;
  const LoadOptions& opt;
  Scenario s;

  // Position from north_m/east_m or lat_deg/lon_deg (needs the origin).
  PointNE position(const Map& m) {
    const bool ne = m.has("north_m") || m.has("east_m");
    const bool ll = m.has("lat_deg") || m.has("lon_deg");
    if (ne && ll) fail(c, m.node(), "give either north_m/east_m or lat_deg/lon_deg in " + m.what());
    if (ll) {
      if (!s.origin.has_latlon)
        fail(c, m.get(m.has("lat_deg") ? "lat_deg" : "lon_deg"),
             "lat/lon position in " + m.what() + " needs 'origin' with lat_deg/lon_deg");
      const double lat = m.number("lat_deg"), lon = m.number("lon_deg");
      if (std::abs(lat) > 90.0) fail(c, m.get("lat_deg"), "latitude out of [-90, 90]");
      if (std::abs(lon) > 180.0) fail(c, m.get("lon_deg"), "longitude out of [-180, 180]");
      return latlon_to_ne(s.origin.lat_rad, s.origin.lon_rad, lat * kDegToRad, lon * kDegToRad);
    }
    return {m.number("north_m"), m.number("east_m")};
  }

  std::vector<Waypoint> waypoints(const YAML::Node& n, const std::string& what, size_t min_count) {
    detail::require_sequence(c, n, what);
    if (n.size() == 0) fail(c, n, "empty waypoint list in " + what);
    if (n.size() < min_count)
      fail(c, n, what + " needs at least " + std::to_string(min_count) + " waypoints");
    std::vector<Waypoint> out;
    std::optional<double> last_speed;
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string w = what + "[" + std::to_string(i) + "]";
      Map m(c, n[i], w, {"north_m", "east_m", "lat_deg", "lon_deg", "speed_mps", "speed_kn"});
      const PointNE p = position(m);
      auto sp = speed(m);
      if (!sp) {
        if (!last_speed)
          fail(c, n[i], "the first waypoint of " + what + " needs speed_mps or speed_kn");
        sp = last_speed;  // later waypoints inherit the speed of the previous leg
      }
      last_speed = sp;
      // A zero-length leg has no direction: LOS would steer an arbitrary course.
      if (!out.empty() && out.back().north_m == p.north_m && out.back().east_m == p.east_m)
        fail(c, n[i], w + " repeats the previous waypoint (zero-length leg)");
      out.push_back({p.north_m, p.east_m, *sp});
    }
    return out;
  }

  StartState start(const Map& m) {
    StartState st;
    const PointNE p = position(m);
    st.north_m = p.north_m;
    st.east_m = p.east_m;
    st.course_rad = wrap_pi(m.number("course_deg") * kDegToRad);
    st.heading_rad = st.course_rad;
    if (auto h = m.opt_number("heading_deg")) st.heading_rad = wrap_pi(*h * kDegToRad);
    auto sp = speed(m);
    if (!sp) fail(c, m.node(), "missing speed_mps or speed_kn in " + m.what());
    st.speed_mps = *sp;
    return st;
  }

  Map start_map(const YAML::Node& n, const std::string& what) {
    return Map(c, n, what,
               {"north_m", "east_m", "lat_deg", "lon_deg", "course_deg", "heading_deg", "speed_mps",
                "speed_kn"});
  }

  std::string vessel_file(const Map& m) {
    const std::string rel = m.string("vessel");
    const std::string path = detail::resolve_path(c, rel);
    if (!std::filesystem::is_regular_file(path))
      fail(c, m.get("vessel"),
           "vessel parameter file '" + rel + "' not found (looked at " + path + ")");
    return path;
  }

  void name_and_size(const Map& m, Vessel& v, bool size_required) {
    if (auto nm = m.opt_string("name")) v.name = *nm;
    if (v.name.size() > 31)
      fail(c, m.get("name"), "vessel name longer than 31 bytes: '" + v.name + "'");
    if (size_required || m.has("length_m")) v.length_m = positive(m, "length_m");
    if (size_required || m.has("width_m")) v.width_m = positive(m, "width_m");
  }

  void own_ship(const YAML::Node& n) {
    Map m(c, n, "own_ship", {"name", "vessel", "length_m", "width_m", "start", "waypoints"});
    Vessel& v = s.own_ship;
    v.name = "own ship";
    name_and_size(m, v, true);
    v.params_file = vessel_file(m);
    v.origin_in_file = detail::where(c, n);
    s.own_mission = waypoints(m.require("waypoints"), "own_ship.waypoints", 2);
    if (m.has("start")) {
      v.start = start(start_map(m.get("start"), "own_ship.start"));
    } else {
      // Default: at the first waypoint, pointing along the first leg.
      const Waypoint& a = s.own_mission[0];
      const Waypoint& b = s.own_mission[1];
      v.start.north_m = a.north_m;
      v.start.east_m = a.east_m;
      v.start.course_rad = std::atan2(b.east_m - a.east_m, b.north_m - a.north_m);
      v.start.heading_rad = v.start.course_rad;
      v.start.speed_mps = a.speed_mps;
    }
    v.cooperating = true;
  }

  Behaviour behaviour(const YAML::Node& n, const std::string& what) {
    Map m(c, n, what,
          {"type", "waypoints", "manoeuvres", "detect_range_m", "safe_distance_m", "horizon_s",
           "turn_deg", "resume_distance_m", "wrong_way_turn"});
    Behaviour b;
    const std::string t = m.string("type");
    if (t == "constant_velocity")
      b.type = BehaviourType::kConstantVelocity;
    else if (t == "waypoints")
      b.type = BehaviourType::kWaypoints;
    else if (t == "scheduled")
      b.type = BehaviourType::kScheduled;
    else if (t == "colregs")
      b.type = BehaviourType::kColregs;
    else if (t == "non_cooperating")
      b.type = BehaviourType::kNonCooperating;
    else
      fail(c, m.get("type"),
           "unknown behaviour type '" + t +
               "' (expected constant_velocity, waypoints, scheduled, colregs, non_cooperating)");

    const bool reactive =
        b.type == BehaviourType::kColregs || b.type == BehaviourType::kNonCooperating;
    auto only_for = [&](const char* key, bool allowed, const char* types) {
      if (m.has(key) && !allowed)
        fail(c, m.get(key),
             "'" + std::string(key) + "' is not used by behaviour '" + t + "' (only by " + types +
                 ")");
    };
    only_for("waypoints", b.type == BehaviourType::kWaypoints || reactive,
             "waypoints, colregs, non_cooperating");
    only_for("manoeuvres", b.type == BehaviourType::kScheduled, "scheduled");
    for (const char* k :
         {"detect_range_m", "safe_distance_m", "horizon_s", "turn_deg", "resume_distance_m"})
      only_for(k, reactive, "colregs, non_cooperating");
    only_for("wrong_way_turn", b.type == BehaviourType::kNonCooperating, "non_cooperating");

    if (b.type == BehaviourType::kWaypoints || m.has("waypoints"))
      b.waypoints = waypoints(m.require("waypoints"), what + ".waypoints", 1);
    if (b.type == BehaviourType::kScheduled) {
      const YAML::Node ms = m.require("manoeuvres");
      detail::require_sequence(c, ms, what + ".manoeuvres");
      if (ms.size() == 0) fail(c, ms, "empty manoeuvre list in " + what);
      double last_t = -1.0;
      for (size_t i = 0; i < ms.size(); ++i) {
        Map mm(c, ms[i], what + ".manoeuvres[" + std::to_string(i) + "]",
               {"t_s", "course_deg", "speed_mps", "speed_kn"});
        Manoeuvre mv;
        mv.t_s = mm.number("t_s");
        if (mv.t_s < 0.0) fail(c, mm.get("t_s"), "manoeuvre time must not be negative");
        if (mv.t_s <= last_t) fail(c, mm.get("t_s"), "manoeuvre times must increase");
        last_t = mv.t_s;
        if (auto cd = mm.opt_number("course_deg")) mv.course_rad = wrap_pi(*cd * kDegToRad);
        mv.speed_mps = speed(mm);
        if (!mv.course_rad && !mv.speed_mps)
          fail(c, ms[i], "manoeuvre needs course_deg and/or speed_mps/speed_kn");
        b.manoeuvres.push_back(mv);
      }
    }
    if (reactive) {
      ColregsParams& p = b.colregs;
      p.detect_range_m = non_negative(m, "detect_range_m", p.detect_range_m);
      p.safe_distance_m = non_negative(m, "safe_distance_m", p.safe_distance_m);
      p.horizon_s = non_negative(m, "horizon_s", p.horizon_s);
      p.turn_rad = non_negative(m, "turn_deg", p.turn_rad / kDegToRad) * kDegToRad;
      if (p.turn_rad > kPi / 2) fail(c, m.get("turn_deg"), "turn_deg must be at most 90");
      p.resume_distance_m = non_negative(m, "resume_distance_m", p.resume_distance_m);
      if (auto w = m.opt_bool("wrong_way_turn")) b.wrong_way_turn = *w;
    }
    return b;
  }

  void other_vessels(const YAML::Node& n) {
    detail::require_sequence(c, n, "vessels");
    std::set<std::string> names{s.own_ship.name};
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string what = "vessels[" + std::to_string(i) + "]";
      Map m(c, n[i], what,
            {"name", "length_m", "width_m", "vessel", "kinematic", "start", "behaviour",
             "cooperating"});
      Vessel v;
      v.name = m.string("name");
      if (!names.insert(v.name).second)
        fail(c, m.get("name"), "duplicate vessel name '" + v.name + "'");
      name_and_size(m, v, true);
      v.origin_in_file = detail::where(c, n[i]);
      if (m.has("vessel") && m.has("kinematic"))
        fail(c, m.get("kinematic"),
             "a vessel is either dynamic ('vessel') or 'kinematic', not both");
      if (m.has("vessel")) v.params_file = vessel_file(m);
      if (m.has("kinematic")) {
        Map k(c, m.get("kinematic"), what + ".kinematic",
              {"max_turn_rate_degps", "max_accel_mps2"});
        if (k.has("max_turn_rate_degps"))
          v.kinematic.max_turn_rate_radps = positive(k, "max_turn_rate_degps") * kDegToRad;
        if (k.has("max_accel_mps2")) v.kinematic.max_accel_mps2 = positive(k, "max_accel_mps2");
      }
      v.start = start(start_map(m.require("start"), what + ".start"));
      v.behaviour = behaviour(m.require("behaviour"), what + ".behaviour");
      v.cooperating = v.behaviour.type == BehaviourType::kColregs;
      if (auto co = m.opt_bool("cooperating")) v.cooperating = *co;
      s.vessels.push_back(std::move(v));
    }
  }

  void environment(const YAML::Node& n) {
    Map m(c, n, "environment", {"current", "nav_noise"});
    if (m.has("current")) {
      Map cm(c, m.get("current"), "environment.current",
             {"north_mps", "east_mps", "speed_mps", "speed_kn", "direction_deg"});
      const bool vec = cm.has("north_mps") || cm.has("east_mps");
      const bool polar = cm.has("speed_mps") || cm.has("speed_kn") || cm.has("direction_deg");
      if (vec && polar)
        fail(c, cm.node(),
             "give the current either as north_mps/east_mps or as speed + direction_deg");
      if (vec) {
        s.environment.current_north_mps = cm.number("north_mps");
        s.environment.current_east_mps = cm.number("east_mps");
      } else if (polar) {
        const double sp = *speed(cm);
        // Oceanographic convention: the direction the water flows towards.
        const double dir = cm.number("direction_deg") * kDegToRad;
        s.environment.current_north_mps = sp * std::cos(dir);
        s.environment.current_east_mps = sp * std::sin(dir);
      }
    }
    if (m.has("nav_noise")) {
      Map nm(c, m.get("nav_noise"), "environment.nav_noise",
             {"position_m", "heading_deg", "speed_mps", "yaw_rate_degps", "course_deg"});
      NavNoise& z = s.environment.nav_noise;
      z.position_m = non_negative(nm, "position_m", 0.0);
      z.heading_rad = non_negative(nm, "heading_deg", 0.0) * kDegToRad;
      z.speed_mps = non_negative(nm, "speed_mps", 0.0);
      z.yaw_rate_radps = non_negative(nm, "yaw_rate_degps", 0.0) * kDegToRad;
      z.course_rad = non_negative(nm, "course_deg", 0.0) * kDegToRad;
    }
  }

  void areas(const YAML::Node& n) {
    detail::require_sequence(c, n, "areas");
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string what = "areas[" + std::to_string(i) + "]";
      Map m(c, n[i], what, {"name", "type", "frame", "points"});
      Area a;
      a.name = m.opt_string("name").value_or(what);
      const std::string t = m.string("type");
      if (t == "land")
        a.type = AreaType::kLand;
      else if (t == "no_go")
        a.type = AreaType::kNoGo;
      else
        fail(c, m.get("type"), "unknown area type '" + t + "' (expected land or no_go)");
      const std::string frame = m.opt_string("frame").value_or("ned");
      if (frame != "ned" && frame != "latlon")
        fail(c, m.get("frame"), "unknown frame '" + frame + "' (expected ned or latlon)");
      if (frame == "latlon" && !s.origin.has_latlon)
        fail(c, m.get("frame"), "frame latlon needs 'origin' with lat_deg/lon_deg");
      const YAML::Node pts = m.require("points");
      detail::require_sequence(c, pts, what + ".points");
      for (size_t k = 0; k < pts.size(); ++k) {
        const std::vector<double> xy =
            detail::as_numbers(c, pts[k], what + ".points[" + std::to_string(k) + "]");
        if (xy.size() != 2)
          fail(c, pts[k],
               what + ".points[" + std::to_string(k) + "] must be [north, east] or [lat, lon]");
        if (frame == "ned") {
          a.vertices.push_back({xy[0], xy[1]});
        } else {
          if (std::abs(xy[0]) > 90.0 || std::abs(xy[1]) > 180.0)
            fail(c, pts[k], "lat/lon out of range");
          a.vertices.push_back(latlon_to_ne(s.origin.lat_rad, s.origin.lon_rad, xy[0] * kDegToRad,
                                            xy[1] * kDegToRad));
        }
      }
      // A closing vertex equal to the first is customary; the polygon is closed implicitly.
      if (a.vertices.size() > 1 && a.vertices.front().north_m == a.vertices.back().north_m &&
          a.vertices.front().east_m == a.vertices.back().east_m)
        a.vertices.pop_back();
      if (a.vertices.size() < 3) fail(c, pts, what + " needs at least 3 distinct points");
      for (size_t k = 1; k < a.vertices.size(); ++k)
        if (a.vertices[k].north_m == a.vertices[k - 1].north_m &&
            a.vertices[k].east_m == a.vertices[k - 1].east_m)
          fail(c, pts[k],
               "polygon " + what + " repeats vertex " + std::to_string(k - 1) + " at " +
                   std::to_string(k));
      if (auto x = find_self_intersection(a.vertices)) {
        fail(c, pts[x->second],
             "polygon " + what + " ('" + a.name + "') crosses itself: edge " +
                 std::to_string(x->first) + "-" +
                 std::to_string((x->first + 1) % a.vertices.size()) + " intersects edge " +
                 std::to_string(x->second) + "-" +
                 std::to_string((x->second + 1) % a.vertices.size()));
      }
      if (std::abs(signed_area(a.vertices)) < 1e-6)
        fail(c, pts, "polygon " + what + " has zero area");
      s.areas.push_back(std::move(a));
    }
  }

  void root(const YAML::Node& n) {
    Map m(c, n, "scenario",
          {"schema", "name", "description", "duration_s", "origin", "own_ship", "vessels",
           "environment", "areas", "land_files"});
    const std::string schema = m.string("schema");
    if (schema != kSchema)
      fail(c, m.get("schema"),
           "unsupported schema '" + schema + "' (this loader reads " + kSchema + ")");
    s.format = SourceFormat::kPelorus;
    s.name = m.opt_string("name").value_or(std::filesystem::path(c.file).stem().string());
    s.description = m.opt_string("description").value_or("");
    s.duration_s = positive(m, "duration_s");
    if (m.has("origin")) {
      Map o(c, m.get("origin"), "origin", {"lat_deg", "lon_deg"});
      const double lat = o.number("lat_deg"), lon = o.number("lon_deg");
      if (std::abs(lat) > 89.0) fail(c, o.get("lat_deg"), "origin latitude out of [-89, 89]");
      if (std::abs(lon) > 180.0) fail(c, o.get("lon_deg"), "origin longitude out of [-180, 180]");
      s.origin.has_latlon = true;
      s.origin.lat_rad = lat * kDegToRad;
      s.origin.lon_rad = lon * kDegToRad;
    }
    own_ship(m.require("own_ship"));
    if (m.has("vessels")) other_vessels(m.get("vessels"));
    if (m.has("environment")) environment(m.get("environment"));
    if (m.has("areas")) areas(m.get("areas"));
    if (m.has("land_files")) land_files(m.get("land_files"));
  }

  void land_files(const YAML::Node& n) {
    detail::require_sequence(c, n, "land_files");
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string what = "land_files[" + std::to_string(i) + "]";
      Map m(c, n[i], what, {"path", "format", "utm_zone", "type", "clip", "simplify_m"});
      const std::string fmt = m.string("format");
      if (fmt != "psbmpc_csv")
        fail(c, m.get("format"), "unknown land file format '" + fmt + "' (expected psbmpc_csv)");
      const double zone = m.number("utm_zone");
      if (zone < 1 || zone > 60 || zone != std::floor(zone))
        fail(c, m.get("utm_zone"), "utm_zone must be 1..60");
      if (!s.origin.has_latlon) fail(c, n[i], what + " needs 'origin' with lat_deg/lon_deg");
      AreaType type = AreaType::kLand;
      if (auto t = m.opt_string("type")) {
        if (*t == "no_go")
          type = AreaType::kNoGo;
        else if (*t != "land")
          fail(c, m.get("type"), "unknown area type '" + *t + "' (expected land or no_go)");
      }
      const std::string path = detail::resolve_path(c, m.string("path"));
      if (!std::filesystem::is_regular_file(path))
        fail(c, m.get("path"),
             "land file '" + m.get("path").Scalar() + "' not found (looked at " + path + ")");
      std::optional<BoxNE> clip;
      if (m.has("clip")) {
        Map b(c, m.get("clip"), what + ".clip", {"north_m", "east_m"});
        auto range = [&](const char* key) {
          const std::vector<double> v = detail::as_numbers(c, b.get(key), what + ".clip." + key);
          if (v.size() != 2 || !(v[0] < v[1]))
            fail(c, b.get(key), what + ".clip." + key + " must be [min, max] with min < max");
          return std::make_pair(v[0], v[1]);
        };
        const auto [n0, n1] = range("north_m");
        const auto [e0, e1] = range("east_m");
        clip = BoxNE{n0, n1, e0, e1};
      }
      double simplify = 0;
      if (auto t = m.opt_number("simplify_m")) {
        if (*t < 0) fail(c, m.get("simplify_m"), what + ".simplify_m must be >= 0");
        simplify = *t;
      }
      LandFileResult r = load_psbmpc_land_csv(path, static_cast<int>(zone), s.origin, type);
      for (Area& a : r.areas) {
        if (clip) a.vertices = clip_polygon_to_box(a.vertices, *clip);
        if (simplify > 0 && !a.vertices.empty())
          a.vertices = simplify_polygon(a.vertices, simplify);
        if (!a.vertices.empty()) s.areas.push_back(std::move(a));
      }
      if (!r.warnings.empty())
        s.warnings.push_back(path + ": " + std::to_string(r.warnings.size()) +
                             " polygon warning(s), first: " + r.warnings.front());
    }
  }
};

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file_name,
                        const LoadOptions& options) {
  Ctx c{file_name, std::filesystem::path(file_name).parent_path().string()};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    detail::fail_mark(c, e.mark, "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) detail::fail(c, root, "a scenario file must be a YAML mapping");
  Scenario s;
  // Content decides the format: our files declare their schema, colav-simulator
  // files never do but always have a ship_list.
  bool has_schema = false, has_ship_list = false;
  for (auto it = root.begin(); it != root.end(); ++it) {
    has_schema = has_schema || it->first.Scalar() == "schema";
    has_ship_list = has_ship_list || it->first.Scalar() == "ship_list";
  }
  try {
    if (has_schema) {
      Parser p{c, options, {}};
      p.root(root);
      s = std::move(p.s);
    } else if (has_ship_list) {
      s = detail::load_colav_simulator(c, root, options);
    } else {
      detail::fail(c, root,
                   "unknown scenario format: expected 'schema: pelorus.scenario/1' or a "
                   "colav-simulator 'ship_list'");
    }
  } catch (const YAML::Exception& e) {
    // yaml-cpp throws on odd node access; keep the position and never escape as a crash.
    detail::fail_mark(c, e.mark, "invalid YAML structure: " + e.msg);
  }
  s.source_file = file_name;
  return s;
}

Scenario load_scenario(const std::string& path, const LoadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path, 0, 0, "cannot open scenario file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path, options);
}

}  // namespace pelorus::scenario

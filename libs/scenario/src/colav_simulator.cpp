// Import of NTNU colav-simulator scenario files (SFI-AutoShip-COLAV-simulator,
// scenarios/*.yaml). Their conventions, as opposed to ours:
//  - csog_state = [x, y, U, chi] with x = UTM northing, y = UTM easting (m),
//    U speed over ground (m/s), chi course in DEGREES clockwise from north;
//  - waypoints = [[x0, x1, ...], [y0, y1, ...]] (northings row, eastings row),
//    speed_plan = one speed (m/s) per waypoint;
//  - map_origin_enu = [easting, northing] (ENU order, the reverse of csog_state);
//  - ship_list[0] is the own ship.
// We put the local NED origin at map_origin_enu (or at the own ship's start if
// the file has none), so north = x - origin_northing, east = y - origin_easting.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"
#include "yaml_reader.hpp"

namespace pelorus::scenario::detail {

namespace {

// Length and width of colav-simulator's Telemetron model (its default ship),
// used when a ship block does not give its own.
constexpr double kDefaultLength = 8.45;
constexpr double kDefaultWidth = 2.71;

const std::set<std::string> kUsedTop = {"name",           "t_start",        "t_end",     "utm_zone",
                                        "map_origin_enu", "map_data_files", "ship_list", "type"};
const std::set<std::string> kUsedShip = {"csog_state", "waypoints", "speed_plan", "id",
                                         "mmsi",       "model",     "length",     "width"};

std::string join(const std::set<std::string>& s) {
  std::string out;
  for (const auto& k : s) out += (out.empty() ? "" : ", ") + k;
  return out;
}

}  // namespace

Scenario load_colav_simulator(const Ctx& c, const YAML::Node& root, const LoadOptions& opt) {
  Map top(c, root, "colav-simulator scenario");
  Scenario s;
  s.format = SourceFormat::kColavSimulator;
  s.name = top.opt_string("name").value_or(std::filesystem::path(c.file).stem().string());
  if (auto ty = top.opt_string("type"))
    s.description = "colav-simulator scenario, encounter type " + *ty;

  std::set<std::string> ignored_top;
  for (auto it = root.begin(); it != root.end(); ++it)
    if (!kUsedTop.count(it->first.Scalar())) ignored_top.insert(it->first.Scalar());
  if (!ignored_top.empty())
    s.warnings.push_back("ignored colav-simulator settings without a Pelorus counterpart: " +
                         join(ignored_top));

  const double t_start = top.opt_number("t_start").value_or(0.0);
  const double t_end = top.number("t_end");
  if (!(t_end > t_start)) fail(c, top.get("t_end"), "t_end must be after t_start");
  s.duration_s = t_end - t_start;

  const YAML::Node ships = top.require("ship_list");
  require_sequence(c, ships, "ship_list");
  if (ships.size() == 0) fail(c, ships, "ship_list is empty (the first ship is the own ship)");

  // Origin: map_origin_enu is [easting, northing].
  bool have_origin = false;
  double origin_n = 0.0, origin_e = 0.0;
  if (top.has("map_origin_enu")) {
    const auto enu = as_numbers(c, top.get("map_origin_enu"), "map_origin_enu");
    if (enu.size() != 2) fail(c, top.get("map_origin_enu"), "map_origin_enu must be [east, north]");
    origin_e = enu[0];
    origin_n = enu[1];
    have_origin = true;
  }
  if (top.has("utm_zone")) {
    const double z = top.number("utm_zone");
    if (z < 1 || z > 60 || z != std::floor(z))
      fail(c, top.get("utm_zone"), "utm_zone must be 1..60");
    s.origin.utm_zone = static_cast<int>(z);
  }

  if (top.has("map_data_files")) {
    const YAML::Node maps = top.get("map_data_files");
    require_sequence(c, maps, "map_data_files");
    for (size_t i = 0; i < maps.size(); ++i) {
      const std::string f = as_string(c, maps[i], "map_data_files[" + std::to_string(i) + "]");
      namespace fs = std::filesystem;
      const bool found = fs::exists(resolve_path(c, f)) ||
                         (!opt.map_dir.empty() && fs::exists(fs::path(opt.map_dir) / f));
      // We cannot read ENC .gdb files anyway; say so instead of pretending.
      s.warnings.push_back(
          found ? "map file '" + f +
                      "' found but ENC/.gdb maps are not supported; running in open water"
                : "map file '" + f + "' not found; running in open water");
    }
  }

  std::set<std::string> ignored_ship;
  bool kinematic_targets = false;
  for (size_t i = 0; i < ships.size(); ++i) {
    const std::string what = "ship_list[" + std::to_string(i) + "]";
    Map m(c, ships[i], what);
    for (auto it = ships[i].begin(); it != ships[i].end(); ++it)
      if (!kUsedShip.count(it->first.Scalar())) ignored_ship.insert(it->first.Scalar());

    const auto csog = as_numbers(c, m.require("csog_state"), what + ".csog_state");
    if (csog.size() != 4)
      fail(c, m.get("csog_state"), what + ".csog_state must be [north, east, speed, course_deg]");
    if (csog[2] < 0.0) fail(c, m.get("csog_state"), what + ": negative speed in csog_state");
    if (i == 0 && !have_origin) {
      origin_n = csog[0];
      origin_e = csog[1];
      have_origin = true;
    }

    Vessel v;
    const int id = static_cast<int>(m.opt_number("id").value_or(static_cast<double>(i)));
    if (i == 0 && id != 0)
      s.warnings.push_back(what + " has id " + std::to_string(id) +
                           " but the first ship is always the own ship (id 0)");
    v.name = i == 0 ? "own ship" : "ship " + std::to_string(id);
    v.length_m = m.opt_number("length").value_or(kDefaultLength);
    v.width_m = m.opt_number("width").value_or(kDefaultWidth);
    if (!(v.length_m > 0.0)) fail(c, m.get("length"), what + ".length must be positive");
    if (!(v.width_m > 0.0)) fail(c, m.get("width"), what + ".width must be positive");
    v.origin_in_file = where(c, ships[i]);
    v.start.north_m = csog[0] - origin_n;
    v.start.east_m = csog[1] - origin_e;
    v.start.course_rad = wrap_pi(csog[3] * kDegToRad);
    v.start.heading_rad = v.start.course_rad;
    v.start.speed_mps = csog[2];

    std::vector<Waypoint> wps;
    if (m.has("waypoints")) {
      const YAML::Node w = m.get("waypoints");
      require_sequence(c, w, what + ".waypoints");
      if (w.size() != 2) fail(c, w, what + ".waypoints must be [[north...], [east...]]");
      const auto ns = as_numbers(c, w[0], what + ".waypoints[0]");
      const auto es = as_numbers(c, w[1], what + ".waypoints[1]");
      if (ns.size() != es.size())
        fail(c, w, what + ": waypoint north and east rows differ in length");
      if (ns.empty()) fail(c, w, "empty waypoint list in " + what);
      std::vector<double> sp(ns.size(), csog[2]);
      if (m.has("speed_plan")) {
        sp = as_numbers(c, m.get("speed_plan"), what + ".speed_plan");
        if (sp.size() != ns.size())
          fail(c, m.get("speed_plan"),
               what + ".speed_plan must have one speed per waypoint (" + std::to_string(ns.size()) +
                   ")");
        for (double x : sp)
          if (x < 0.0) fail(c, m.get("speed_plan"), what + ": negative speed in speed_plan");
      }
      for (size_t k = 0; k < ns.size(); ++k)
        wps.push_back({ns[k] - origin_n, es[k] - origin_e, sp[k]});
    }

    if (i == 0) {
      if (m.has("model")) {
        const YAML::Node mod = m.get("model");
        std::string model_name;
        if (mod.IsMap() && mod.size() == 1)
          model_name = mod.begin()->first.Scalar();
        else if (mod.IsScalar())
          model_name = mod.Scalar();
        if (!model_name.empty() && !opt.vessel_dir.empty()) {
          const auto p = std::filesystem::path(opt.vessel_dir) / (model_name + ".yaml");
          if (std::filesystem::is_regular_file(p))
            v.params_file = p.lexically_normal().string();
          else
            s.warnings.push_back("own-ship model '" + model_name + "' has no parameter file " +
                                 p.string());
        }
      }
      if (wps.size() < 2) {
        // No route: sail the start course far enough for the whole run.
        const double d = std::max(1000.0, 1.5 * csog[2] * s.duration_s);
        wps = {{v.start.north_m, v.start.east_m, csog[2]},
               {v.start.north_m + d * std::cos(v.start.course_rad),
                v.start.east_m + d * std::sin(v.start.course_rad), csog[2]}};
        s.warnings.push_back("own ship has fewer than 2 waypoints; holding its start course");
      }
      v.cooperating = true;
      s.own_ship = v;
      s.own_mission = wps;
    } else {
      kinematic_targets = true;
      // Targets of these suites follow their route without reacting (their
      // optional colav blocks configure colav-simulator's own planners).
      if (wps.size() >= 1) {
        v.behaviour.type = BehaviourType::kWaypoints;
        v.behaviour.waypoints = wps;
      } else {
        v.behaviour.type = BehaviourType::kConstantVelocity;
      }
      s.vessels.push_back(v);
    }
  }
  if (!ignored_ship.empty())
    s.warnings.push_back(
        "ignored per-ship colav-simulator settings (configure these in the graph): " +
        join(ignored_ship));
  if (kinematic_targets)
    s.warnings.push_back("target ships are simulated kinematically along their waypoints");

  s.origin.utm_north_m = origin_n;
  s.origin.utm_east_m = origin_e;
  if (s.origin.utm_zone) {
    const auto [lat, lon] = utm_to_latlon(*s.origin.utm_zone, origin_n, origin_e);
    s.origin.has_latlon = true;
    s.origin.lat_rad = lat;
    s.origin.lon_rad = lon;
  }
  return s;
}

}  // namespace pelorus::scenario::detail

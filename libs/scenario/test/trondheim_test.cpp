// The Trondheimsfjord scenario set (scenarios/trondheim) sails in navigable water: every leg of
// every vessel's route (own-ship mission; other vessels from the start through their waypoints,
// then on the last course for the rest of the run) stays clear of every land polygon by a margin.
// A grounding in an evaluation run is then the decision's doing, not the scenario's. Also the
// land_files keys `clip` and `simplify_m` on synthetic polygons.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace pelorus::scenario;

namespace {

const fs::path kDir = fs::path(PELORUS_SOURCE_DIR) / "scenarios" / "trondheim";
// Half the width of the narrowest channel of the set is ~50 m; 30 m leaves the own ship
// (8 m x 3 m) and LOS overshoot room without admitting a route that touches land.
constexpr double kMarginM = 30.0;

double distance_to_land(const Scenario& s, PointNE p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Area& a : s.areas) {
    if (a.type != AreaType::kLand) continue;
    if (point_in_polygon(a.vertices, p)) return 0.0;
    const size_t n = a.vertices.size();
    for (size_t i = 0; i < n; ++i)
      best = std::min(best, distance_to_segment(p, a.vertices[i], a.vertices[(i + 1) % n]));
  }
  return best;
}

// Min distance to land along the polyline, sampled every 5 m (plus exact vertices).
double leg_clearance(const Scenario& s, const std::vector<PointNE>& pts, PointNE* where) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const PointNE a = pts[i], b = pts[i + 1];
    const double len = std::hypot(b.north_m - a.north_m, b.east_m - a.east_m);
    const int n = std::max(1, int(std::ceil(len / 5.0)));
    for (int k = 0; k <= n; ++k) {
      const double t = double(k) / n;
      const PointNE p{a.north_m + t * (b.north_m - a.north_m),
                      a.east_m + t * (b.east_m - a.east_m)};
      const double d = distance_to_land(s, p);
      if (d < best) best = d, *where = p;
    }
  }
  return best;
}

std::vector<fs::path> trondheim_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kDir))
    if (e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(scenario_Trondheim, AtLeastTwelveEncountersOnTheBundledCoastline) {
  const auto files = trondheim_files();
  EXPECT_GE(files.size(), 12u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const Scenario s = load_scenario(f.string());
    EXPECT_TRUE(s.origin.has_latlon);
    EXPECT_FALSE(s.vessels.empty());
    size_t land = 0;
    for (const Area& a : s.areas) land += a.type == AreaType::kLand;
    // Munkholmen plus the harbour polygons from data/trondheim-land that meet the clip box.
    EXPECT_GT(land, 10u);
  }
}

TEST(scenario_Trondheim, EveryRouteStaysClearOfLand) {
  for (const auto& f : trondheim_files()) {
    const Scenario s = load_scenario(f.string());
    std::vector<PointNE> own;
    for (const Waypoint& w : s.own_mission) own.push_back({w.north_m, w.east_m});
    PointNE at;
    const double d_own = leg_clearance(s, own, &at);
    EXPECT_GE(d_own, kMarginM) << f.filename().string() << ": own-ship route comes within " << d_own
                               << " m of land at (" << at.north_m << ", " << at.east_m << ")";
    for (const Vessel& v : s.vessels) {
      std::vector<PointNE> route{{v.start.north_m, v.start.east_m}};
      for (const Waypoint& w : v.behaviour.waypoints) route.push_back({w.north_m, w.east_m});
      // After its last waypoint (or from the start without one) a vessel keeps its course:
      // extend by the distance it can still sail in the run.
      double len = 0;
      for (size_t i = 0; i + 1 < route.size(); ++i)
        len += std::hypot(route[i + 1].north_m - route[i].north_m,
                          route[i + 1].east_m - route[i].east_m);
      double speed = v.start.speed_mps;
      for (const Waypoint& w : v.behaviour.waypoints) speed = std::max(speed, w.speed_mps);
      const double rest = speed * s.duration_s - len;
      if (rest > 0) {
        double c = v.start.course_rad;
        if (route.size() >= 2) {
          const PointNE a = route[route.size() - 2], b = route.back();
          c = std::atan2(b.east_m - a.east_m, b.north_m - a.north_m);
        }
        const PointNE b = route.back();
        route.push_back({b.north_m + rest * std::cos(c), b.east_m + rest * std::sin(c)});
      }
      const double d = leg_clearance(s, route, &at);
      EXPECT_GE(d, kMarginM) << f.filename().string() << ": " << v.name << "'s route comes within "
                             << d << " m of land at (" << at.north_m << ", " << at.east_m << ")";
    }
  }
}

TEST(scenario_LandGeometry, ClipKeepsTheInsideOfAConcavePolygonExact) {
  // A U-shaped polygon whose two arms leave the box: the clipped polygon has edges along the
  // box boundary, and the even-odd test agrees with the original everywhere inside the box.
  const std::vector<PointNE> u = {{0, 0},    {0, 300},  {100, 300}, {100, 200},
                                  {20, 200}, {20, 100}, {100, 100}, {100, 0}};
  const BoxNE box{-10, 60, -10, 310};
  const auto c = clip_polygon_to_box(u, box);
  ASSERT_GE(c.size(), 3u);
  for (const PointNE& p : c) {
    EXPECT_GE(p.north_m, box.min_north_m - 1e-9);
    EXPECT_LE(p.north_m, box.max_north_m + 1e-9);
  }
  for (double n = -5; n < 60; n += 7.3)
    for (double e = -5; e < 310; e += 11.1)
      EXPECT_EQ(point_in_polygon(c, {n, e}), point_in_polygon(u, {n, e})) << n << ", " << e;
  EXPECT_TRUE(clip_polygon_to_box(u, BoxNE{500, 600, 500, 600}).empty());
}

TEST(scenario_LandGeometry, SimplifyStaysWithinTheTolerance) {
  // A circle sampled every degree: simplified at 1 m, every dropped vertex is within 1 m of
  // the simplified boundary, and far fewer vertices remain.
  std::vector<PointNE> circle;
  for (int k = 0; k < 360; ++k)
    circle.push_back({500.0 * std::cos(k * kDegToRad), 500.0 * std::sin(k * kDegToRad)});
  const auto s = simplify_polygon(circle, 1.0);
  EXPECT_LT(s.size(), 100u);
  EXPECT_GT(s.size(), 8u);
  for (const PointNE& p : circle) {
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < s.size(); ++i)
      d = std::min(d, distance_to_segment(p, s[i], s[(i + 1) % s.size()]));
    EXPECT_LE(d, 1.0 + 1e-9);
  }
  EXPECT_EQ(simplify_polygon(circle, 0.0).size(), circle.size());
}

TEST(scenario_LandGeometry, ClipAndSimplifyKeysAreValidated) {
  const std::string csv =
      std::string(PELORUS_DATA_DIR) + "/trondheim-land/piren_frame_psbmpc_polygons_trd.csv";
  auto text = [&](const std::string& extra) {
    return "schema: pelorus.scenario/1\nduration_s: 100\n"
           "origin: {lat_deg: 63.4511, lon_deg: 10.3828}\n"
           "own_ship:\n  vessel: " +
           (fs::path(PELORUS_SOURCE_DIR) / "configs/vessels/telemetron.yaml").string() +
           "\n  length_m: 8\n  width_m: 3\n"
           "  waypoints: [{north_m: 0, east_m: 0, speed_mps: 2}, {north_m: 100, east_m: 0}]\n"
           "land_files:\n  - {path: " +
           csv + ", format: psbmpc_csv, utm_zone: 32" + extra + "}\n";
  };
  const Scenario full = parse_scenario(text(""), "full.yaml");
  const Scenario cut = parse_scenario(
      text(", clip: {north_m: [-2600, 2400], east_m: [-4600, 5000]}, simplify_m: 2"), "cut.yaml");
  size_t vf = 0, vc = 0;
  for (const Area& a : full.areas) vf += a.vertices.size();
  for (const Area& a : cut.areas) {
    vc += a.vertices.size();
    for (const PointNE& p : a.vertices) {
      EXPECT_GE(p.north_m, -2600 - 1e-6);
      EXPECT_LE(p.east_m, 5000 + 1e-6);
    }
  }
  EXPECT_LT(vc * 10, vf);  // ~47 k vertices -> a few thousand
  EXPECT_GT(vc, 200u);
  for (const char* bad :
       {", clip: {north_m: [5, 1], east_m: [0, 1]}", ", clip: {north_m: [0, 1]}",
        ", simplify_m: -1", ", clip: {north_m: [0, 1], east_m: [0, 1], up: [0, 1]}"}) {
    EXPECT_THROW(parse_scenario(text(bad), "bad.yaml"), ScenarioError) << bad;
  }
}

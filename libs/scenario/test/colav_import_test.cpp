// Import of the NTNU colav-simulator suites in data/imazu: every file
// loads, frames are converted (UTM [north, east] -> local NED), and the
// relative geometry matches the published Imazu table (reference/sbmpc.md 3.1).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace pelorus::scenario;

namespace {

const std::string kImazuDir = std::string(PELORUS_DATA_DIR) + "/imazu/imazu_cases";
const std::string kBasicDir = std::string(PELORUS_DATA_DIR) + "/imazu/basic_encounters";

std::string imazu(int i) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/imazu%02d.yaml", i);
  return kImazuDir + buf;
}

bool has_warning(const Scenario& s, const std::string& needle) {
  for (const auto& w : s.warnings)
    if (w.find(needle) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(scenario_ColavImport, AllImazuCasesLoad) {
  // Cases 1-4 have one target, 5-11 two, 12-22 three (reference table).
  for (int i = 1; i <= 22; ++i) {
    SCOPED_TRACE(imazu(i));
    const Scenario s = load_scenario(imazu(i));
    EXPECT_EQ(s.format, SourceFormat::kColavSimulator);
    const size_t expected = i <= 4 ? 1 : (i <= 11 ? 2 : 3);
    EXPECT_EQ(s.vessels.size(), expected);
    EXPECT_DOUBLE_EQ(s.duration_s, i == 1 ? 700.0 : 1000.0);
    EXPECT_DOUBLE_EQ(s.own_ship.start.speed_mps, 10.0);
    EXPECT_NEAR(s.own_ship.start.course_rad, 0.0, 1e-12);
    ASSERT_GE(s.own_mission.size(), 2u);
    // The own ship's route is due north.
    EXPECT_NEAR(s.own_mission.back().east_m, s.own_mission.front().east_m, 1e-9);
    EXPECT_GT(s.own_mission.back().north_m, s.own_mission.front().north_m);
    EXPECT_TRUE(has_warning(s, "Trondelag.gdb' not found; running in open water"));
    for (const Vessel& v : s.vessels) {
      EXPECT_EQ(v.behaviour.type, BehaviourType::kWaypoints);
      EXPECT_TRUE(v.params_file.empty());
      EXPECT_GT(v.length_m, 0.0);
    }
    ASSERT_TRUE(s.origin.has_latlon);
    // The Imazu area is in the Trondheimsfjord.
    EXPECT_NEAR(s.origin.lat_rad / kDegToRad, 63.43, 0.1);
    EXPECT_NEAR(s.origin.lon_rad / kDegToRad, 10.34, 0.1);
  }
}

TEST(scenario_ColavImport, RelativeGeometryMatchesImazuTable) {
  struct Target {
    double dn, de, u, chi_deg;
  };
  struct Case {
    int id;
    std::vector<Target> t;
  };
  const std::vector<Case> cases = {
      {1, {{13060, 0, 10, 180}}},
      {2, {{7060, 7000, 10, 270}}},
      {4, {{2560, -5500, 10, 40}}},
      {7, {{2560, 5000, 9, 320}, {2060, 0, 5, 0}}},
      {21, {{350, -2450, 10, 45}, {500, 2700, 10, 342}, {5700, 6400, 10, 270}}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.id);
    const Scenario s = load_scenario(imazu(c.id));
    ASSERT_EQ(s.vessels.size(), c.t.size());
    for (size_t k = 0; k < c.t.size(); ++k) {
      const StartState& st = s.vessels[k].start;
      EXPECT_NEAR(st.north_m - s.own_ship.start.north_m, c.t[k].dn, 1e-6);
      EXPECT_NEAR(st.east_m - s.own_ship.start.east_m, c.t[k].de, 1e-6);
      EXPECT_DOUBLE_EQ(st.speed_mps, c.t[k].u);
      EXPECT_NEAR(wrap_pi(st.course_rad - c.t[k].chi_deg * kDegToRad), 0.0, 1e-12);
      // The route roughly follows the start course (sanity of the [north, east]
      // row order of waypoints; a swapped order would be off by up to 90 deg).
      // The suite's start courses differ from their routes by up to ~23 deg,
      // which the route follower then steers out.
      const Waypoint& w = s.vessels[k].behaviour.waypoints.back();
      const double leg = std::atan2(w.east_m - st.east_m, w.north_m - st.north_m);
      EXPECT_NEAR(wrap_pi(leg - st.course_rad), 0.0, 0.42);
    }
  }
}

TEST(scenario_ColavImport, LocalFrameIsAtMapOrigin) {
  const Scenario s = load_scenario(imazu(1));
  // csog_state [7044940, 275000] minus map_origin_enu [east 267492.637968, north 7041883.359532].
  EXPECT_NEAR(s.own_ship.start.north_m, 7044940.0 - 7041883.359532, 1e-6);
  EXPECT_NEAR(s.own_ship.start.east_m, 275000.0 - 267492.637968, 1e-6);
  ASSERT_TRUE(s.origin.utm_zone.has_value());
  EXPECT_EQ(*s.origin.utm_zone, 33);
}

TEST(scenario_ColavImport, Case22DuplicatesCase15InTheData) {
  // Documented in scenarios/imazu/README.md: the suite's imazu22 repeats 15.
  const Scenario a = load_scenario(imazu(15)), b = load_scenario(imazu(22));
  ASSERT_EQ(a.vessels.size(), b.vessels.size());
  for (size_t k = 0; k < a.vessels.size(); ++k) {
    EXPECT_DOUBLE_EQ(a.vessels[k].start.north_m, b.vessels[k].start.north_m);
    EXPECT_DOUBLE_EQ(a.vessels[k].start.east_m, b.vessels[k].start.east_m);
    EXPECT_DOUBLE_EQ(a.vessels[k].start.course_rad, b.vessels[k].start.course_rad);
  }
}

TEST(scenario_ColavImport, BasicEncountersLoad) {
  const char* names[] = {"head_on",           "head_on_sbmpc", "crossing_give_way",
                         "crossing_stand_on", "overtaking",    "overtaken"};
  for (const char* n : names) {
    SCOPED_TRACE(n);
    const Scenario s = load_scenario(kBasicDir + "/" + n + ".yaml");
    EXPECT_EQ(s.vessels.size(), 1u);
    EXPECT_TRUE(has_warning(s, "More_og_Romsdal_utm33.gdb' not found"));
  }
  // head_on_sbmpc starts at 9 m/s but plans 7 m/s: both are kept.
  const Scenario s = load_scenario(kBasicDir + "/head_on_sbmpc.yaml");
  EXPECT_DOUBLE_EQ(s.own_ship.start.speed_mps, 9.0);
  EXPECT_DOUBLE_EQ(s.own_mission[0].speed_mps, 7.0);
  EXPECT_TRUE(has_warning(s, "colav"));  // its SB-MPC block is reported as ignored
}

TEST(scenario_ColavImport, ModelNameMapsToVesselDir) {
  const fs::path dir = fs::temp_directory_path() / "pelorus_colav_vessels";
  fs::create_directories(dir);
  { std::ofstream(dir / "telemetron.yaml") << "# placeholder\n"; }
  LoadOptions opt;
  opt.vessel_dir = dir.string();
  const Scenario s = load_scenario(imazu(3), opt);
  EXPECT_EQ(s.own_ship.params_file, (dir / "telemetron.yaml").string());
  fs::remove_all(dir);
}

TEST(scenario_ColavImport, BadColavFilesAreRejectedWithPosition) {
  auto expect_error = [](const std::string& text, int line, const std::string& needle) {
    try {
      parse_scenario(text, "bad_colav.yaml");
      ADD_FAILURE() << "accepted: " << needle;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.reason().find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("t_end: 10\nship_list: []\n", 2, "ship_list is empty");
  expect_error("t_end: 10\nship_list:\n  - csog_state: [1, 2, 3]\n", 3, "csog_state must be");
  expect_error("t_end: 10\nship_list:\n  - csog_state: [1, 2, .nan, 0]\n", 3,
               "not a finite number");
  expect_error(
      "t_end: 10\nship_list:\n  - csog_state: [0, 0, 5, 0]\n    waypoints: [[0, 100], [0, 0]]\n"
      "    speed_plan: [5]\n",
      5, "one speed per waypoint");
}

TEST(scenario_Geometry, UtmInverseKnownPoints) {
  // On the central meridian at the equator.
  auto [lat0, lon0] = utm_to_latlon(33, 0.0, 500000.0);
  EXPECT_NEAR(lat0, 0.0, 1e-12);
  EXPECT_NEAR(lon0 / kDegToRad, 15.0, 1e-12);
  // Trondheim, Piren: 63.4389 N, 10.3991 E is "about E 570000, N 7034800" in
  // zone 32 (data/trondheim-land/README.md, a rounded value: ~0.5 km).
  auto [lat, lon] = utm_to_latlon(32, 7034800.0, 570000.0);
  EXPECT_NEAR(lat / kDegToRad, 63.4389, 0.01);
  EXPECT_NEAR(lon / kDegToRad, 10.3991, 0.02);
  // The Imazu map origin (zone 33, 4.6 deg west of its central meridian) lies
  // in the Trondheimsfjord too.
  auto [lat33, lon33] = utm_to_latlon(33, 7041883.359532, 267492.637968);
  EXPECT_NEAR(lat33 / kDegToRad, 63.43, 0.05);
  EXPECT_NEAR(lon33 / kDegToRad, 10.34, 0.1);
}

TEST(scenario_Geometry, LatLonRoundTripAndPolygons) {
  const double lat0 = 63.44 * kDegToRad, lon0 = 10.4 * kDegToRad;
  const PointNE p{1234.5, -2345.6};
  const auto [lat, lon] = ne_to_latlon(lat0, lon0, p);
  const PointNE q = latlon_to_ne(lat0, lon0, lat, lon);
  EXPECT_NEAR(q.north_m, p.north_m, 1e-6);
  EXPECT_NEAR(q.east_m, p.east_m, 1e-6);

  const std::vector<PointNE> square = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  EXPECT_FALSE(find_self_intersection(square).has_value());
  EXPECT_TRUE(point_in_polygon(square, {5, 5}));
  EXPECT_FALSE(point_in_polygon(square, {15, 5}));
  EXPECT_NEAR(std::abs(signed_area(square)), 100.0, 1e-12);
  const std::vector<PointNE> bowtie = {{0, 0}, {10, 10}, {0, 10}, {10, 0}};
  EXPECT_TRUE(find_self_intersection(bowtie).has_value());
  // Touching itself at a vertex is rejected too.
  const std::vector<PointNE> touch = {{0, 0}, {0, 10}, {5, 5}, {10, 10}, {10, 0}, {5, 5}};
  EXPECT_TRUE(find_self_intersection(touch).has_value());
  EXPECT_NEAR(distance_to_segment({5, 5}, {0, 0}, {0, 10}), 5.0, 1e-12);
  EXPECT_NEAR(wrap_pi(3 * kPi), -kPi, 1e-12);
  EXPECT_NEAR(wrap_pi(-kPi / 2), -kPi / 2, 1e-12);
}

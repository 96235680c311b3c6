// Pelorus-format loader: a good file reads back with unit/frame conversion, and
// every class of bad file is rejected with file:line:column and a reason.
#include "pelorus/scenario/loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pelorus/scenario/geometry.hpp"

namespace fs = std::filesystem;
using namespace pelorus::scenario;

namespace {

class scenario_Loader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pelorus_scenario_test_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // The loader only checks that the vessel file exists; its content is the
    // marine library's business.
    std::ofstream(dir_ / "boat.yaml") << "# vessel placeholder for loader tests\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string file() const { return (dir_ / "s.yaml").string(); }
  Scenario parse(const std::string& text) { return parse_scenario(text, file()); }

  // Expects a ScenarioError at `line` whose reason contains `needle`.
  void expect_error(const std::string& text, int line, const std::string& needle) {
    try {
      parse(text);
      FAIL() << "accepted a bad scenario; expected line " << line << ": " << needle;
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.file(), file());
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_GT(e.column(), 0) << e.what();
      EXPECT_NE(e.reason().find(needle), std::string::npos) << e.what();
      const std::string prefix = file() + ":" + std::to_string(line) + ":";
      EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    }
  }

  fs::path dir_;
};

const char* kGood = R"(schema: pelorus.scenario/1
name: good
description: two vessels
duration_s: 600
origin: {lat_deg: 63.44, lon_deg: 10.40}
own_ship:
  name: Telemetron
  vessel: boat.yaml
  length_m: 8
  width_m: 3
  waypoints:
    - {north_m: 0, east_m: 0, speed_kn: 10}
    - {north_m: 0, east_m: 3000}
    - {lat_deg: 63.45, lon_deg: 10.46, speed_mps: 4}
vessels:
  - name: OSD
    length_m: 12
    width_m: 3
    start: {north_m: 2500, east_m: 1500, course_deg: 180, speed_mps: 2.5}
    behaviour: {type: non_cooperating, wrong_way_turn: true, turn_deg: 20}
  - name: Munkholmen II
    length_m: 14
    width_m: 6
    kinematic: {max_turn_rate_degps: 2}
    start: {north_m: 1000, east_m: 3000, course_deg: 270, speed_kn: 6}
    behaviour:
      type: scheduled
      manoeuvres:
        - {t_s: 100, course_deg: 300}
        - {t_s: 200, course_deg: 270, speed_mps: 2}
environment:
  current: {speed_mps: 0.5, direction_deg: 90}
  nav_noise: {position_m: 0.1, heading_deg: 0.1}
areas:
  - name: islet
    type: land
    points: [[500, 500], [500, 600], [600, 600], [600, 500], [500, 500]]
)";

// kGood with its first `from` replaced by `to`.
std::string good_with(const std::string& from, const std::string& to) {
  std::string t = kGood;
  const size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << "kGood has no '" << from << "'";
  if (at != std::string::npos) t.replace(at, from.size(), to);
  return t;
}

}  // namespace

TEST_F(scenario_Loader, ReadsAndConvertsAGoodFile) {
  const Scenario s = parse(kGood);
  EXPECT_EQ(s.name, "good");
  EXPECT_EQ(s.format, SourceFormat::kPelorus);
  EXPECT_DOUBLE_EQ(s.duration_s, 600.0);
  EXPECT_EQ(s.own_ship.params_file, (dir_ / "boat.yaml").lexically_normal().string());
  ASSERT_EQ(s.own_mission.size(), 3u);
  EXPECT_NEAR(s.own_mission[0].speed_mps, 10 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(s.own_mission[1].speed_mps, s.own_mission[0].speed_mps, 1e-12);  // inherited
  EXPECT_DOUBLE_EQ(s.own_mission[2].speed_mps, 4.0);
  // 0.01 deg of latitude is about 1.11 km; 0.06 deg of longitude at 63.44 N about 2.99 km.
  EXPECT_NEAR(s.own_mission[2].north_m, 1113.9, 2.0);
  EXPECT_NEAR(s.own_mission[2].east_m, 2994.5, 1.0);
  // Start defaults to the first waypoint, heading along the first leg (east).
  EXPECT_NEAR(s.own_ship.start.course_rad, kPi / 2, 1e-12);
  ASSERT_EQ(s.vessels.size(), 2u);
  EXPECT_EQ(s.vessels[0].behaviour.type, BehaviourType::kNonCooperating);
  EXPECT_TRUE(s.vessels[0].behaviour.wrong_way_turn);
  EXPECT_NEAR(s.vessels[0].behaviour.colregs.turn_rad, 20 * kDegToRad, 1e-12);
  EXPECT_FALSE(s.vessels[0].cooperating);
  EXPECT_NEAR(s.vessels[0].start.course_rad, -kPi, 1e-12);  // 180 deg wraps to -pi
  EXPECT_NEAR(s.vessels[1].start.speed_mps, 6 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(s.vessels[1].kinematic.max_turn_rate_radps, 2 * kDegToRad, 1e-12);
  ASSERT_EQ(s.vessels[1].behaviour.manoeuvres.size(), 2u);
  EXPECT_FALSE(s.vessels[1].behaviour.manoeuvres[0].speed_mps.has_value());
  EXPECT_NEAR(*s.vessels[1].behaviour.manoeuvres[1].course_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(s.environment.current_north_mps, 0.0, 1e-12);
  EXPECT_NEAR(s.environment.current_east_mps, 0.5, 1e-12);
  EXPECT_NEAR(s.environment.nav_noise.heading_rad, 0.1 * kDegToRad, 1e-15);
  ASSERT_EQ(s.areas.size(), 1u);
  EXPECT_EQ(s.areas[0].vertices.size(), 4u);  // closing vertex dropped
}

TEST_F(scenario_Loader, WriterRoundTrips) {
  const Scenario a = parse(kGood);
  const Scenario b = parse(write_scenario(a, dir_.string()));
  EXPECT_EQ(b.name, a.name);
  ASSERT_EQ(b.own_mission.size(), a.own_mission.size());
  for (size_t i = 0; i < a.own_mission.size(); ++i) {
    EXPECT_NEAR(b.own_mission[i].north_m, a.own_mission[i].north_m, 1e-5);
    EXPECT_NEAR(b.own_mission[i].east_m, a.own_mission[i].east_m, 1e-5);
    EXPECT_NEAR(b.own_mission[i].speed_mps, a.own_mission[i].speed_mps, 1e-5);
  }
  ASSERT_EQ(b.vessels.size(), a.vessels.size());
  for (size_t i = 0; i < a.vessels.size(); ++i) {
    EXPECT_EQ(b.vessels[i].behaviour.type, a.vessels[i].behaviour.type);
    EXPECT_EQ(b.vessels[i].cooperating, a.vessels[i].cooperating);
    EXPECT_NEAR(wrap_pi(b.vessels[i].start.course_rad - a.vessels[i].start.course_rad), 0.0, 1e-7);
  }
  EXPECT_NEAR(b.origin.lat_rad, a.origin.lat_rad, 1e-10);
  EXPECT_NEAR(b.environment.current_east_mps, a.environment.current_east_mps, 1e-9);
  EXPECT_EQ(b.areas[0].vertices.size(), 4u);
}

TEST_F(scenario_Loader, RejectsUnknownKey) {
  expect_error("schema: pelorus.scenario/1\nduration_s: 10\nspeeed: 3\n", 3,
               "unknown key 'speeed'");
  expect_error(good_with("    length_m: 12", "    lenght_m: 12"), 17, "unknown key 'lenght_m'");
}

TEST_F(scenario_Loader, RejectsNaNAndInfinity) {
  expect_error(good_with("{north_m: 0, east_m: 3000}", "{north_m: .nan, east_m: 3000}"), 13,
               "not a finite number");
  expect_error(good_with("duration_s: 600", "duration_s: .inf"), 4, "not a finite number");
}

TEST_F(scenario_Loader, RejectsNegativeLength) {
  expect_error(good_with("length_m: 14", "length_m: -14"), 22, "must not be negative");
  expect_error(good_with("width_m: 3\n  waypoints", "width_m: 0\n  waypoints"), 10,
               "must be positive");
}

TEST_F(scenario_Loader, RejectsEmptyWaypointList) {
  std::string t = kGood;
  const size_t a = t.find("  waypoints:\n    - {north_m: 0, east_m: 0");
  const size_t b = t.find("vessels:");
  t.replace(a, b - a, "  waypoints: []\n");
  expect_error(t, 11, "empty waypoint list");
  // A vessel route needs waypoints too.
  expect_error(good_with("{type: non_cooperating, wrong_way_turn: true, turn_deg: 20}",
                         "{type: waypoints, waypoints: []}"),
               20, "empty waypoint list");
}

TEST_F(scenario_Loader, RejectsSelfCrossingPolygon) {
  std::string t = kGood;
  // A bow-tie: edges 0-1 and 2-3 cross.
  t.replace(t.find("[[500, 500], [500, 600], [600, 600], [600, 500], [500, 500]]"), 60,
            "[[500, 500], [600, 600], [500, 600], [600, 500]]");
  expect_error(t, 37, "crosses itself");
}

TEST_F(scenario_Loader, RejectsOtherProblemsWithPositions) {
  expect_error("schema: pelorus.scenario/2\nduration_s: 10\n", 1, "unsupported schema");
  expect_error("name: x\nduration_s: 10\n", 1, "unknown scenario format");
  // An unclosed flow sequence is only detected at the end of the input (line 3).
  expect_error("schema: pelorus.scenario/1\nduration_s: [1\n", 3, "malformed YAML");
  expect_error(good_with("vessel: boat.yaml", "vessel: nothere.yaml"), 8, "not found");
  expect_error(good_with("type: scheduled", "type: zigzag"), 27, "unknown behaviour type");
  expect_error(good_with("{t_s: 200", "{t_s: 50"), 30, "must increase");
  expect_error(good_with("name: Munkholmen II", "name: OSD"), 21, "duplicate vessel name");
  // Duplicate keys would silently drop a value in yaml-cpp.
  expect_error("schema: pelorus.scenario/1\nduration_s: 10\nduration_s: 20\n", 3, "duplicate key");
  // Lat/lon without an origin.
  expect_error(good_with("origin: {lat_deg: 63.44, lon_deg: 10.40}\n", ""), 13, "needs 'origin'");
}

TEST_F(scenario_Loader, RejectsDegenerateGeometry) {
  expect_error(good_with("{north_m: 0, east_m: 3000}", "{north_m: 0, east_m: 0}"), 13,
               "zero-length leg");
  expect_error(good_with("[[500, 500], [500, 600], [600, 600], [600, 500], [500, 500]]",
                         "[[500, 500], [500, 600], [500, 600], [600, 500]]"),
               37, "repeats vertex 1 at 2");
  expect_error(good_with("[[500, 500], [500, 600], [600, 600], [600, 500], [500, 500]]",
                         "[[500, 500], [500, 600], [500, 700]]"),
               37, "zero area");
}

TEST(scenario_Scenario, ClampOwnSpeedsReportsOnce) {
  Scenario s;
  s.own_mission = {{0, 0, 10.0}, {100, 0, 10.0}, {200, 0, 5.0}};
  EXPECT_TRUE(clamp_own_speeds(s, 9.7));
  EXPECT_DOUBLE_EQ(s.own_mission[0].speed_mps, 9.7);
  EXPECT_DOUBLE_EQ(s.own_mission[1].speed_mps, 9.7);
  EXPECT_DOUBLE_EQ(s.own_mission[2].speed_mps, 5.0);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("10"), std::string::npos);
  EXPECT_FALSE(clamp_own_speeds(s, 9.7));
  EXPECT_EQ(s.warnings.size(), 1u);
}

// Every scenario shipped in scenarios/ loads without error, and the converted
// Imazu / basic-encounter files describe the same situations as the
// colav-simulator originals in data/imazu (relative geometry,
// speeds, courses, durations).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace pelorus::scenario;

namespace {
const fs::path kScenarios = fs::path(PELORUS_SOURCE_DIR) / "scenarios";
const fs::path kData = fs::path(PELORUS_DATA_DIR) / "imazu";

void expect_same_situation(const Scenario& ours, const Scenario& orig) {
  EXPECT_DOUBLE_EQ(ours.duration_s, orig.duration_s);
  ASSERT_EQ(ours.vessels.size(), orig.vessels.size());
  const StartState& a0 = ours.own_ship.start;
  const StartState& b0 = orig.own_ship.start;
  EXPECT_NEAR(a0.north_m, 0.0, 1e-9);  // converted with --recenter
  EXPECT_NEAR(a0.east_m, 0.0, 1e-9);
  EXPECT_NEAR(a0.speed_mps, b0.speed_mps, 1e-9);
  EXPECT_NEAR(wrap_pi(a0.course_rad - b0.course_rad), 0.0, 1e-6);
  ASSERT_EQ(ours.own_mission.size(), orig.own_mission.size());
  for (size_t i = 0; i < ours.own_mission.size(); ++i) {
    EXPECT_NEAR(ours.own_mission[i].north_m, orig.own_mission[i].north_m - b0.north_m, 1e-5);
    EXPECT_NEAR(ours.own_mission[i].east_m, orig.own_mission[i].east_m - b0.east_m, 1e-5);
    EXPECT_NEAR(ours.own_mission[i].speed_mps, orig.own_mission[i].speed_mps, 1e-9);
  }
  for (size_t k = 0; k < ours.vessels.size(); ++k) {
    const Vessel& a = ours.vessels[k];
    const Vessel& b = orig.vessels[k];
    EXPECT_NEAR(a.start.north_m, b.start.north_m - b0.north_m, 1e-5);
    EXPECT_NEAR(a.start.east_m, b.start.east_m - b0.east_m, 1e-5);
    EXPECT_NEAR(a.start.speed_mps, b.start.speed_mps, 1e-9);
    EXPECT_NEAR(wrap_pi(a.start.course_rad - b.start.course_rad), 0.0, 1e-6);
    EXPECT_EQ(a.behaviour.type, b.behaviour.type);
    ASSERT_EQ(a.behaviour.waypoints.size(), b.behaviour.waypoints.size());
    for (size_t i = 0; i < a.behaviour.waypoints.size(); ++i) {
      EXPECT_NEAR(a.behaviour.waypoints[i].north_m, b.behaviour.waypoints[i].north_m - b0.north_m,
                  1e-5);
      EXPECT_NEAR(a.behaviour.waypoints[i].east_m, b.behaviour.waypoints[i].east_m - b0.east_m,
                  1e-5);
    }
  }
  // Same place on Earth: the recentred origin is the original own-ship start.
  ASSERT_TRUE(ours.origin.has_latlon && orig.origin.has_latlon);
  const PointNE p = latlon_to_ne(orig.origin.lat_rad, orig.origin.lon_rad, ours.origin.lat_rad,
                                 ours.origin.lon_rad);
  // UTM grid north differs from true north by the meridian convergence (a few
  // degrees here), so compare distances, not components. Grid distances are
  // true distances times the point scale factor, k(E) ~ k0 (1 + (E - 500 km)^2
  // / (2 k0^2 R^2)): ~1.0002 for the Imazu area, ~1.0022 for the basic
  // encounters 460 km west of zone 33's central meridian. Averaged over the
  // segment (Simpson's rule).
  const double e_a = orig.origin.utm_east_m, e_b = e_a + b0.east_m;
  auto k_at = [](double e) {
    const double x = (e - 500000.0) / (0.9996 * 6381000.0);
    return 0.9996 * (1.0 + x * x / 2.0);
  };
  const double k = (k_at(e_a) + 4.0 * k_at(0.5 * (e_a + e_b)) + k_at(e_b)) / 6.0;
  const double grid = std::hypot(b0.north_m, b0.east_m);
  EXPECT_NEAR(std::hypot(p.north_m, p.east_m) * k, grid, 5e-5 * grid + 0.5);
}
}  // namespace

TEST(scenario_Files, EveryShippedScenarioLoads) {
  size_t n = 0;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(kScenarios))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    const Scenario s = load_scenario(f.string());
    EXPECT_EQ(s.format, SourceFormat::kPelorus);
    EXPECT_FALSE(s.own_ship.params_file.empty());
    EXPECT_TRUE(fs::exists(s.own_ship.params_file));
    EXPECT_TRUE(s.warnings.empty());
    ++n;
  }
  // Imazu 1-21, basic encounters, paper Fig. 3-5, Trondheim, generated dev, test and dev2
  // suites, the SB-MPC decision-rule encounters (scenarios/decisions).
  EXPECT_EQ(n, 21u + 6u + 3u + 12u + 120u + 300u + 300u + 2u);
}

TEST(scenario_Files, ImazuConversionsMatchTheOriginals) {
  for (int i = 1; i <= 21; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "imazu%02d.yaml", i);
    SCOPED_TRACE(name);
    expect_same_situation(load_scenario((kScenarios / "imazu" / name).string()),
                          load_scenario((kData / "imazu_cases" / name).string()));
  }
  // Case 22 is not shipped: the data's imazu22 is a copy of 15 (see scenarios/imazu/README.md).
  EXPECT_FALSE(fs::exists(kScenarios / "imazu" / "imazu22.yaml"));
}

TEST(scenario_Files, BasicEncounterConversionsMatchTheOriginals) {
  for (const char* n : {"head_on", "head_on_sbmpc", "crossing_give_way", "crossing_stand_on",
                        "overtaking", "overtaken"}) {
    SCOPED_TRACE(n);
    const std::string f = std::string(n) + ".yaml";
    expect_same_situation(load_scenario((kScenarios / "basic" / f).string()),
                          load_scenario((kData / "basic_encounters" / f).string()));
  }
}

// PSB-MPC land polygons of Trondheim (data/trondheim-land) through
// load_psbmpc_land_csv and the scenario key land_files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace pelorus::scenario;

namespace {
const std::string kCsv =
    std::string(PELORUS_DATA_DIR) + "/trondheim-land/piren_frame_psbmpc_polygons_trd.csv";

Origin piren() {
  // Piren, Trondheim harbour (the autoferry NED origin, data/trondheim-land/README.md).
  Origin o;
  o.has_latlon = true;
  o.lat_rad = 63.4389 * kDegToRad;
  o.lon_rad = 10.3991 * kDegToRad;
  return o;
}
}  // namespace

TEST(scenario_LandCsv, LoadsTheTrondheimPolygons) {
  const LandFileResult r = load_psbmpc_land_csv(kCsv, 32, piren());
  // 61 polygons announced by the data README; with repeated vertices removed
  // none is degenerate or self-crossing.
  EXPECT_EQ(r.areas.size(), 61u);
  EXPECT_EQ(r.skipped, 0u);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
  size_t vertices = 0;
  double max_dist = 0.0;
  for (const Area& a : r.areas) {
    vertices += a.vertices.size();
    for (const PointNE& p : a.vertices)
      max_dist = std::max(max_dist, std::hypot(p.north_m, p.east_m));
  }
  // 47441 columns = 47381 vertices + 60 separators, minus the repeated ones.
  EXPECT_LT(vertices, 47381u - 61u);
  EXPECT_GT(vertices, 40000u);
  // The data's bounding box (E 562328-587439, N 7014207-7037313, zone 32) seen from Piren.
  EXPECT_LT(max_dist, 30000.0);
  auto land_at = [&](double lat_deg, double lon_deg) {
    const Origin o = piren();
    const PointNE p = latlon_to_ne(o.lat_rad, o.lon_rad, lat_deg * kDegToRad, lon_deg * kDegToRad);
    int n = 0;
    for (const Area& a : r.areas) n += point_in_polygon(a.vertices, p);
    return n;
  };
  EXPECT_GE(land_at(63.4305, 10.3951), 1);  // Trondheim city centre (Torget)
  EXPECT_EQ(land_at(63.4600, 10.4000), 0);  // the fjord 2.3 km north of Piren
  EXPECT_EQ(land_at(63.4800, 10.4500), 0);
}

TEST(scenario_LandCsv, MalformedFilesAreRejected) {
  const fs::path p = fs::temp_directory_path() / "pelorus_bad_land.csv";
  std::ofstream(p) << "2,4\n1,2,x,4\n1,2,3,4\n";
  try {
    load_psbmpc_land_csv(p.string(), 32, piren());
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(e.reason().find("not a finite number"), std::string::npos) << e.what();
  }
  std::ofstream(p) << "2,5\n1,2,3,4\n1,2,3,4\n";
  EXPECT_THROW(load_psbmpc_land_csv(p.string(), 32, piren()), ScenarioError);
  Origin none;
  EXPECT_THROW(load_psbmpc_land_csv(kCsv, 32, none), ScenarioError);
}

TEST(scenario_LandCsv, ScenarioKeyLandFiles) {
  const fs::path dir = fs::temp_directory_path() / "pelorus_land_scn";
  fs::create_directories(dir);
  std::ofstream(dir / "boat.yaml") << "# placeholder\n";
  const std::string text =
      "schema: pelorus.scenario/1\nduration_s: 100\n"
      "origin: {lat_deg: 63.4389, lon_deg: 10.3991}\n"
      "own_ship:\n  vessel: boat.yaml\n  length_m: 8\n  width_m: 3\n"
      "  waypoints: [{north_m: 0, east_m: 0, speed_mps: 2}, {north_m: 100, east_m: 0}]\n"
      "land_files:\n  - {path: " +
      kCsv + ", format: psbmpc_csv, utm_zone: 32}\n";
  const Scenario s = parse_scenario(text, (dir / "s.yaml").string());
  EXPECT_GT(s.areas.size(), 50u);
  try {
    parse_scenario(text.substr(0, text.find("origin:")) + text.substr(text.find("own_ship:")),
                   (dir / "s.yaml").string());
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(e.reason().find("needs 'origin'"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

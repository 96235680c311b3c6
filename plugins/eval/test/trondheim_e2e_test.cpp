// One scenario of the Trondheimsfjord set (scenarios/trondheim, real coastline from
// data/trondheim-land plus Munkholmen) through the real host with ground-truth obstacles:
// the head-on east of Munkholmen has the island on the own ship's starboard side, so the
// give-way turn must respect the island. Asserts no grounding, no collision and that the
// land metrics are present and measured against the chart.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"
#include "pelorus/eval/process.hpp"
#include "process.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

using pelorus_test::slurp;

TEST(eval_trondheim, HeadOnAtMunkholmenWithGroundTruthNeitherGroundsNorCollides) {
  const fs::path src = PELORUS_SOURCE_DIR;
  const fs::path graph = src / "configs" / "ground-truth.yaml";
  const fs::path scenario = src / "scenarios" / "trondheim" / "trd04_headon_munkholmen.yaml";
  ASSERT_TRUE(fs::exists(graph)) << graph;
  ASSERT_TRUE(fs::exists(scenario)) << scenario;
  const std::string bin = pelorus_test::bin();
  ASSERT_TRUE(fs::exists(bin)) << bin;
  const fs::path out = fs::temp_directory_path() / "eval_trondheim_e2e_test";
  fs::remove_all(out);
  fs::create_directories(out);
  const std::vector<std::string> argv = {
      bin,       "eval", scenario.string(), "--graph", graph.string(),
      "--seeds", "1",    "--no-png",        "--out",   out.string()};
  const fs::path log = out / "eval.log";
  ASSERT_EQ(run_process(argv, log.string()), 0) << slurp(log);
  const Json summary = Json::parse(slurp(out / "summary.json"));
  ASSERT_TRUE(summary.is_array());
  ASSERT_EQ(summary.items().size(), 1u);
  const Json& r = summary.items()[0];
  for (const auto& k : run_json_required_keys()) EXPECT_NE(r.find(k), nullptr) << k;
  ASSERT_TRUE(r.find("error")->is_null()) << r.find("error")->dump();
  ASSERT_TRUE(r.find("grounding")->is_bool());
  EXPECT_FALSE(r.find("grounding")->boolean()) << "grounded on " << r.find("grounding_area")->dump()
                                               << " at " << r.find("grounding_time_s")->dump();
  EXPECT_FALSE(r.find("collision")->boolean());
  ASSERT_TRUE(r.find("min_distance_to_land_m")->is_number());
  // The route passes Munkholmen 200 m off (hull ~195 m): land was measured, and not touched.
  EXPECT_GT(r.find("min_distance_to_land_m")->number(), 0.0);
  EXPECT_LT(r.find("min_distance_to_land_m")->number(), 400.0);
  // The encounter happened and was resolved outside the safety distance's half.
  EXPECT_GT(r.find("min_distance_m")->number(), 0.5 * r.find("d_safe_m")->number());
  EXPECT_NE(r.find("first_manoeuvre_side")->str(), "none");
}

}  // namespace
}  // namespace pelorus::eval

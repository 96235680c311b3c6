// `pelorus eval` through the real host on two short basic encounters with
// ground-truth obstacles: the suite runs, every run is analysed, the JSON has
// the schema, a second invocation resumes instead of re-running, and the
// SB-MPC gives way to starboard without contact.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"
#include "pelorus/eval/process.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(eval_end_to_end, TwoBasicEncountersWithGroundTruth) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path graph = src / "configs" / "ground-truth.yaml";
  if (!fs::exists(graph)) GTEST_SKIP() << graph << " does not exist yet";
  const char* bin = std::getenv("PELORUS_BIN");
  if (!bin || !*bin) bin = EVAL_PELORUS_BIN;
  ASSERT_TRUE(fs::exists(bin)) << bin;
  fs::path out = fs::temp_directory_path() / "eval_e2e_test";
  fs::remove_all(out);
  fs::create_directories(out);
  std::vector<std::string> argv = {bin,
                                   "eval",
                                   (src / "scenarios/basic/head_on.yaml").string(),
                                   (src / "scenarios/basic/crossing_give_way.yaml").string(),
                                   "--graph",
                                   graph.string(),
                                   "--seeds",
                                   "1",
                                   "--jobs",
                                   "2",
                                   "--duration",
                                   "300",
                                   "--out",
                                   out.string()};
  fs::path log = out / "eval.log";
  int rc = run_process(argv, log.string());
  ASSERT_EQ(rc, 0) << slurp(log);

  Json summary = Json::parse(slurp(out / "summary.json"));
  ASSERT_TRUE(summary.is_array());
  ASSERT_EQ(summary.items().size(), 2u);
  for (const auto& r : summary.items()) {
    for (const auto& k : run_json_required_keys()) EXPECT_NE(r.find(k), nullptr) << k;
    std::string name = r.find("name")->str();
    EXPECT_TRUE(r.find("error")->is_null()) << name << ": " << r.find("error")->dump();
    EXPECT_EQ(r.find("exit_code")->number(), 0) << name;
    EXPECT_TRUE(r.find("collision")->is_bool());
    EXPECT_FALSE(r.find("collision")->boolean()) << name;
    EXPECT_GT(r.find("min_distance_m")->number(), 0) << name;
    EXPECT_EQ(r.find("first_manoeuvre_side")->str(), "starboard") << name;
    EXPECT_TRUE(fs::exists(out / "runs" / (name + ".json")));
    EXPECT_TRUE(fs::exists(out / "plots" / (name + "_trajectory.svg")));
  }
  std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("href=\"#run-head_on_s1\""), std::string::npos);
  EXPECT_NE(html.find("href=\"#run-crossing_give_way_s1\""), std::string::npos);

  // Resume: nothing is re-run, the per-run files stay as they were.
  auto stamp = fs::last_write_time(out / "runs" / "head_on_s1.json");
  fs::path log2 = out / "eval2.log";
  rc = run_process(argv, log2.string());
  ASSERT_EQ(rc, 0) << slurp(log2);
  EXPECT_NE(slurp(log2).find("2 already done"), std::string::npos) << slurp(log2);
  EXPECT_EQ(fs::last_write_time(out / "runs" / "head_on_s1.json"), stamp);

  // Replay with a larger SB-MPC safety distance: same scenario and seed, the
  // override alone changes the outcome, and the comparison report is written.
  fs::path log3 = out / "replay.log";
  rc = run_process(
      {bin, "replay", (out / "runs" / "head_on_s1.mcap").string(), "--set", "colav.d_safe_m=400"},
      log3.string());
  ASSERT_EQ(rc, 0) << slurp(log3);
  Json replay = Json::parse(slurp(out / "runs" / "head_on_s1_replay.json"));
  EXPECT_EQ(replay.find("replay_of")->str(), "head_on_s1");
  EXPECT_EQ(replay.find("seed")->number(), 1);
  ASSERT_TRUE(replay.find("sets")->is_array());
  EXPECT_EQ(replay.find("sets")->items().back().str(), "colav.d_safe_m=400");
  Json orig = Json::parse(slurp(out / "runs" / "head_on_s1.json"));
  EXPECT_NE(replay.find("min_distance_m")->number(), orig.find("min_distance_m")->number());
  EXPECT_TRUE(fs::exists(out / "replay_head_on_s1.html"));
  fs::remove_all(out);
}

}  // namespace
}  // namespace pelorus::eval

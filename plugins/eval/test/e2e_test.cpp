// `pelorus eval` through the real host on two short basic encounters with
// ground-truth obstacles: the suite runs, every run is analysed, the JSON has
// the schema, a second invocation resumes instead of re-running, and the
// SB-MPC gives way to starboard without contact.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pelorus/eval/json.hpp"
#include "pelorus/eval/metrics.hpp"
#include "pelorus/eval/png.hpp"
#include "pelorus/eval/process.hpp"
#include "process.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

using pelorus_test::slurp;

// A fresh, empty folder for one test's output under the temp folder.
fs::path fresh_dir(const std::string& name) {
  fs::path out = fs::temp_directory_path() / name;
  fs::remove_all(out);
  fs::create_directories(out);
  return out;
}

// Runs `argv` (a `pelorus eval`) with its output in `log`: it must exit 0 and leave in `suite`
// a summary.json of `runs` runs, returned in `summary`.
void run_campaign(const std::vector<std::string>& argv, const fs::path& log, const fs::path& suite,
                  size_t runs, Json* summary) {
  const int rc = run_process(argv, log.string());
  ASSERT_EQ(rc, 0) << slurp(log);
  *summary = Json::parse(slurp(suite / "summary.json"));
  ASSERT_TRUE(summary->is_array());
  ASSERT_EQ(summary->items().size(), runs);
}

// Imazu case 1 (head-on) through the plot-level radar chain (configs/plots.yaml), seeds 1 and
// 2, with the options `extra` (the run length and the track-loss window), into a fresh folder
// `name`: the summary of its two runs.
void head_on_through_plots(const std::string& name, const std::vector<std::string>& extra,
                           Json* summary) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path graph = src / "configs" / "plots.yaml";
  if (!fs::exists(graph)) FAIL() << graph << " does not exist";
  fs::path out = fresh_dir(name + "_" + std::to_string(::getpid()));
  std::vector<std::string> argv = {pelorus_test::bin(),
                                   "eval",
                                   (src / "scenarios/imazu/imazu01.yaml").string(),
                                   "--graph",
                                   graph.string(),
                                   "--seeds",
                                   "2",
                                   "--jobs",
                                   "2"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.insert(argv.end(), {"--out", out.string()});
  ASSERT_NO_FATAL_FAILURE(run_campaign(argv, out / "eval.log", out, 2, summary));
  fs::remove_all(out);
}

TEST(eval_end_to_end, TwoBasicEncountersWithGroundTruth) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path graph = src / "configs" / "ground-truth.yaml";
  if (!fs::exists(graph)) FAIL() << graph << " does not exist";
  const std::string bin = pelorus_test::bin();
  ASSERT_TRUE(fs::exists(bin)) << bin;
  fs::path out = fresh_dir("eval_e2e_test");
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
  Json summary;
  ASSERT_NO_FATAL_FAILURE(run_campaign(argv, out / "eval.log", out, 2, &summary));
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
    // PNGs come from the `pelorus eval-png` child process.
    if (png_available()) {
      EXPECT_GT(fs::file_size(out / "plots" / (name + "_trajectory.png")), 1000u) << name;
    }
  }
  std::string html = slurp(out / "report.html");
  EXPECT_NE(html.find("href=\"#run-head_on_s1\""), std::string::npos);
  EXPECT_NE(html.find("href=\"#run-crossing_give_way_s1\""), std::string::npos);

  // Resume: nothing is re-run, the per-run files stay as they were.
  auto stamp = fs::last_write_time(out / "runs" / "head_on_s1.json");
  fs::path log2 = out / "eval2.log";
  int rc = run_process(argv, log2.string());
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

// The track-loss knob end to end on Imazu case 1 (head-on) with the plot-level radar, IPDA,
// obstacle manager and SB-MPC: the head-on vessel's plots vanish for 12 s (about four scans)
// right after the own ship has begun its starboard avoidance. The tracker coasts, the decision
// holds: no contact, no reversal of the commanded offset, no abrupt course change in the window.
// The knob is recorded in the run JSON and summary.json, and forwarded as radar node --set.
// Pinned to the nominal scenario in the ideal world (--world ideal --perturb none): the loss
// window is placed at a fixed time just after the nominal avoidance begins, which a perturbed
// seed moves (its own avoidance may start after 590 s).
TEST(eval_end_to_end, TrackLossDuringTheHeadOnAvoidance) {
  Json summary;
  ASSERT_NO_FATAL_FAILURE(
      head_on_through_plots("eval_e2e_trackloss",
                            {"--duration", "680", "--no-report", "--no-png", "--track-loss",
                             "1:590:12", "--world", "ideal", "--perturb", "none"},
                            &summary));
  for (const auto& r : summary.items()) {
    const std::string name = r.find("name")->str();
    ASSERT_TRUE(r.find("error")->is_null()) << name << ": " << r.find("error")->dump();
    EXPECT_FALSE(r.find("collision")->boolean()) << name;
    EXPECT_GT(r.find("min_distance_m")->number(), 0.75 * r.find("d_safe_m")->number()) << name;
    EXPECT_EQ(r.find("first_manoeuvre_side")->str(), "starboard") << name;
    // The avoidance began before the loss, so the loss window tests holding the decision.
    EXPECT_LT(r.find("first_manoeuvre_time_s")->number(), 590) << name;
    const Json* rob = r.find("robustness");
    ASSERT_TRUE(rob && rob->is_object()) << name;
    ASSERT_EQ(rob->find("track_loss")->items().size(), 1u);
    EXPECT_EQ(rob->find("track_loss")->items()[0].find("target")->number(), 1);
    bool forwarded = false;
    for (const auto& s : r.find("sets")->items())
      forwarded |= s.str() == "plot_sim.track_loss=1:590:12";
    EXPECT_TRUE(forwarded) << name;
    const auto& w = rob->find("track_loss_windows")->items();
    ASSERT_EQ(w.size(), 1u);
    EXPECT_LE(w[0].find("commanded_offset_change_deg")->number(), 15.0 + 1e-6) << name;
    EXPECT_LT(w[0].find("course_change_deg")->number(), 30.0) << name;
    EXPECT_LT(w[0].find("max_yaw_rate_degps")->number(), 5.0) << name;
  }
}

// A 40 s loss of the head-on vessel in the middle of the avoidance (issue: with lost
// obstacles dropped after 15 s the vessels passed at 24.8 m). The obstacle manager keeps the
// lost vessel open loop for up to 60 s and SB-MPC holds its committed manoeuvre, so the
// closest approach stays >= d_safe / 2. In the realistic world this needs distant targets
// confirmed in time: with the near-range sea-clutter density assumed at every range the
// avoidance started after 600 s and the vessels passed at 19-33 m.
TEST(eval_end_to_end, FortySecondTrackLossMidAvoidanceKeepsHalfDsafe) {
  Json summary;
  // The realistic world (the default): the loss falls in the avoidance, which starts at
  // 565-575 s in seeds 1-2.
  ASSERT_NO_FATAL_FAILURE(
      head_on_through_plots("eval_e2e_trackloss40",
                            {"--duration", "720", "--no-report", "--no-png", "--discard-recordings",
                             "--track-loss", "1:600:40"},
                            &summary));
  for (const auto& r : summary.items()) {
    const std::string name = r.find("name")->str();
    ASSERT_TRUE(r.find("error")->is_null()) << name << ": " << r.find("error")->dump();
    EXPECT_FALSE(r.find("collision")->boolean()) << name;
    EXPECT_GE(r.find("min_distance_m")->number(), 0.5 * r.find("d_safe_m")->number()) << name;
    EXPECT_LT(r.find("first_manoeuvre_time_s")->number(), 600) << name;
  }
}

// The colav-simulator suites (bundled in data/imazu) are a format the README says
// loads unchanged: every file must run through both shipped graphs with no
// per-file setting. Short runs: what is checked is that each scenario configures,
// runs and is analysed, not its outcome (the full-length figures are in the README).
class eval_colav_simulator : public ::testing::TestWithParam<const char*> {};

TEST_P(eval_colav_simulator, EveryBundledFileRunsUnchanged) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path data = PELORUS_DATA_DIR;
  fs::path graph = src / "configs" / GetParam();
  const std::string bin = pelorus_test::bin();
  ASSERT_TRUE(fs::exists(bin)) << bin;
  size_t files = 0;
  for (const char* set : {"imazu/imazu_cases", "imazu/basic_encounters"})
    for (const auto& e : fs::directory_iterator(data / set))
      files += e.path().extension() == ".yaml";
  ASSERT_GE(files, 28u) << "the bundled colav-simulator sets are incomplete";
  fs::path out = fs::temp_directory_path() / ("eval_colav_" + fs::path(GetParam()).stem().string() +
                                              "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::vector<std::string> argv = {bin,
                                   "eval",
                                   (data / "imazu/imazu_cases").string(),
                                   (data / "imazu/basic_encounters").string(),
                                   "--graph",
                                   graph.string(),
                                   "--duration",
                                   "40",
                                   "--jobs",
                                   "2",
                                   "--no-png",
                                   "--no-report",
                                   "--discard-recordings",
                                   "--out",
                                   out.string()};
  fs::path log = fs::temp_directory_path() / (out.filename().string() + ".log");
  Json summary;
  ASSERT_NO_FATAL_FAILURE(run_campaign(argv, log, out, files, &summary));
  for (const auto& r : summary.items()) {
    const std::string name = r.find("name")->str();
    EXPECT_EQ(r.find("exit_code")->number(), 0) << name;
    EXPECT_TRUE(r.find("error")->is_null()) << name << ": " << r.find("error")->dump();
  }
  fs::remove_all(out);
  fs::remove(log);
}

INSTANTIATE_TEST_SUITE_P(ShippedGraphs, eval_colav_simulator,
                         ::testing::Values("default.yaml", "ground-truth.yaml"),
                         [](const auto& param_info) {
                           return std::string(param_info.param).find("ground") == 0 ? "GroundTruth"
                                                                                    : "Default";
                         });

// A run that fails to configure is reported with its own first error line (the
// node and the reason), not with a consequence such as a missing topic.
TEST(eval_end_to_end, FailedRunReportsItsFirstErrorLine) {
  fs::path src = PELORUS_SOURCE_DIR;
  const std::string bin = pelorus_test::bin();
  fs::path out = fs::temp_directory_path() / ("eval_failed_run_" + std::to_string(::getpid()));
  fs::remove_all(out);
  std::vector<std::string> argv = {bin,
                                   "eval",
                                   (src / "scenarios/basic/head_on.yaml").string(),
                                   "--graph",
                                   (src / "configs/ground-truth.yaml").string(),
                                   "--set",
                                   "sim.dt=5",
                                   "--no-png",
                                   "--no-report",
                                   "--out",
                                   out.string()};
  fs::path log = fs::temp_directory_path() / (out.filename().string() + ".log");
  int rc = run_process(argv, log.string());
  EXPECT_EQ(rc, 4) << slurp(log);
  Json summary = Json::parse(slurp(out / "summary.json"));
  ASSERT_EQ(summary.items().size(), 1u);
  const Json* err = summary.items()[0].find("error");
  ASSERT_TRUE(err && err->is_string()) << slurp(log);
  EXPECT_NE(err->str().find("run failed (exit"), std::string::npos) << err->str();
  EXPECT_NE(err->str().find("dt"), std::string::npos) << err->str();
  EXPECT_EQ(err->str().find("cannot export"), std::string::npos) << err->str();
  fs::remove_all(out);
  fs::remove(log);
}

// Three generated encounters (head-on, crossing stand-on, multi-ship) through
// the ground-truth graph: campaign.json has the contract layout, its counts
// and percentiles agree with the per-run JSON, every run carries its label.
TEST(eval_end_to_end, CampaignOverGeneratedEncounters) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path graph = src / "configs" / "ground-truth.yaml";
  if (!fs::exists(graph)) FAIL() << graph << " does not exist";
  const std::string bin = pelorus_test::bin();
  fs::path out = fresh_dir("eval_e2e_campaign");
  fs::path gen = out / "generated";
  ASSERT_EQ(run_process({bin, "scenarios", "generate", "--types", "HO,CR_SO,MS", "--count", "3",
                         "--seed", "2026", "--vessel",
                         (src / "configs/vessels/telemetron.yaml").string(), "--out", gen.string()},
                        (out / "gen.log").string()),
            0)
      << slurp(out / "gen.log");
  fs::path log = out / "eval.log";
  Json summary;
  ASSERT_NO_FATAL_FAILURE(
      run_campaign({bin, "eval", gen.string(), "--graph", graph.string(), "--jobs", "2", "--no-png",
                    "--discard-recordings", "--out", (out / "eval").string()},
                   log, out / "eval", 3, &summary));
  EXPECT_NE(slurp(log).find("campaign (count/n"), std::string::npos);
  Json c = Json::parse(slurp(out / "eval" / "campaign.json"));
  EXPECT_EQ(c.num_or("runs", 0), 3);
  std::vector<std::string> keys;
  for (const auto& [k, v] : c.members()) keys.push_back(k);
  ASSERT_GE(keys.size(), 2u);
  EXPECT_EQ(keys[0], "runs");
  EXPECT_EQ(keys[1], "by_type");
  for (const char* k : {"collision", "grounding", "below_half_dsafe", "below_dsafe", "wrong_side",
                        "stand_on_broken"}) {
    const Json* r = c.find(k);
    ASSERT_TRUE(r && r->is_object()) << k;
    EXPECT_TRUE(r->find("count") && r->find("rate") && r->find("ci95")) << k;
  }
  for (const char* k : {"p1", "p5", "p50"}) EXPECT_TRUE(c.find("min_distance_ratio")->find(k)) << k;
  for (const char* k : {"p50", "p95", "max"}) EXPECT_TRUE(c.find("switches")->find(k)) << k;
  EXPECT_TRUE(c.find("colregs_score")->find("mean") && c.find("colregs_score")->find("ci95"));
  const Json* bt = c.find("by_type");
  for (const char* t : {"HO", "CR_SO", "MS"}) {
    ASSERT_TRUE(bt->find(t)) << t;
    EXPECT_EQ(bt->find(t)->num_or("runs", 0), 1) << t;
  }
  int coll = 0, below = 0;
  std::vector<double> ratios;
  for (const auto& r : summary.items()) {
    const std::string name = r.find("name")->str();
    EXPECT_TRUE(r.find("error")->is_null()) << name << ": " << r.find("error")->dump();
    const std::string type = r.find("situation_type")->str();
    EXPECT_EQ(r.find("label")->find("type")->str(), type) << name;
    if (type == "HO") {
      EXPECT_EQ(r.find("label")->find("expected_first_side")->str(), "starboard");
      EXPECT_TRUE(r.find("wrong_side")->is_bool()) << name;
    }
    if (type == "CR_SO") {
      EXPECT_TRUE(r.find("stand_on_broken")->is_bool()) << name;
      EXPECT_TRUE(r.find("wrong_side")->is_bool()) << name;
    }
    coll += r.find("collision")->boolean();
    below += r.find("min_distance_ratio")->number() < 1.0;
    ratios.push_back(r.find("min_distance_ratio")->number());
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_EQ(c.find("collision")->num_or("count", -1), coll);
  EXPECT_EQ(c.find("below_dsafe")->num_or("count", -1), below);
  EXPECT_NEAR(c.find("min_distance_ratio")->num_or("p50", -1), ratios[1], 1e-9);
  EXPECT_NE(slurp(out / "eval" / "report.html").find("id=\"campaign\""), std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace pelorus::eval

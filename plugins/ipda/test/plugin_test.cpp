// End to end through the host: `pelorus track-eval` runs the autoferry source,
// the tracker plugin and the scorer as a graph, and must give exactly the
// numbers of the direct replay of the core; bad arguments fail cleanly.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/eval_config.hpp"
#include "pelorus/ipda/json.hpp"

using namespace pelorus::ipda;

namespace {

std::string bin() {
  if (const char* b = std::getenv("PELORUS_BIN")) return b;
  // ctest normally sets PELORUS_BIN; fall back to the build tree's binary.
  const std::string p = std::string(PELORUS_BINARY_DIR) + "/bin/pelorus";
  return std::filesystem::exists(p) ? p : std::string();
}

int run(const std::string& args, std::string* out) {
  const std::string cmd = bin() + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  out->clear();
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out->append(buf, n);
  const int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double number(const json::Value& v, const char* key) {
  auto x = v.find(key);
  return x != v.end() && x->is_number() ? x->get<double>() : -1e300;
}

const std::string kScenario = std::string(PELORUS_DATA_DIR) + "/autoferry-sensor-fusion/scenario4";

}  // namespace

TEST(ipda_plugin, TrackEvalThroughTheHostMatchesTheDirectReplay) {
  if (bin().empty()) GTEST_SKIP() << "PELORUS_BIN not set";
  if (!std::filesystem::exists(kScenario)) FAIL() << "no dataset at " << kScenario;
  const auto tracks_file = std::filesystem::temp_directory_path() / "ipda_plugin_test_tracks.jsonl";
  std::string out;
  ASSERT_EQ(run("track-eval " + kScenario + " --params " IPDA_CONFIG " --tracks-out " +
                    tracks_file.string(),
                &out),
            0)
      << out;
  json::Value v;
  std::string err;
  ASSERT_TRUE(json::parse(out, &v, &err)) << err << "\n" << out;
  for (const char* k :
       {"gospa_mean", "track_breaks", "false_tracks", "confirmed_tracks", "true_targets",
        "time_to_confirm_s", "rms_position_m", "scans", "ms_per_scan", "coverage"}) {
    EXPECT_TRUE(v.contains(k)) << k;
  }
  EvalConfig cfg;
  ASSERT_TRUE(load_eval_config(IPDA_CONFIG, true, &cfg, &err)) << err;
  AutoferryScenario sc;
  ASSERT_TRUE(load_autoferry_scenario(kScenario, &sc, &err)) << err;
  const ReplayResult direct = replay_autoferry(sc, cfg.tracker, cfg.noise, cfg.scoring, true);
  EXPECT_NEAR(number(v, "gospa_mean"), direct.eval.gospa_mean, 1e-6);
  EXPECT_EQ(number(v, "track_breaks"), static_cast<double>(direct.eval.track_breaks));
  EXPECT_EQ(number(v, "false_tracks"), static_cast<double>(direct.eval.false_tracks));
  EXPECT_EQ(number(v, "scans"), static_cast<double>(sc.scans.size()));
  EXPECT_EQ(number(v, "scans_answered"), static_cast<double>(sc.scans.size()));
  // --tracks-out: one line per scan, same content as the direct replay.
  std::ifstream f(tracks_file);
  std::string line;
  size_t i = 0;
  while (std::getline(f, line)) {
    ASSERT_LT(i, direct.tracks_lines.size());
    json::Value a, b;
    ASSERT_TRUE(json::parse(line, &a, &err)) << err;
    ASSERT_TRUE(json::parse(direct.tracks_lines[i], &b, &err)) << err;
    EXPECT_NEAR(number(a, "time"), sc.scans[i].time_s, 1e-5);
    const json::Value& ta = a.at("tracks");
    const json::Value& tb = b.at("tracks");
    ASSERT_EQ(ta.size(), tb.size()) << "scan " << i;
    for (size_t k = 0; k < ta.size(); ++k) {
      EXPECT_EQ(number(ta[k], "id"), number(tb[k], "id"));
      EXPECT_NEAR(number(ta[k], "north"), number(tb[k], "north"), 1e-6);
      EXPECT_NEAR(number(ta[k], "ve"), number(tb[k], "ve"), 1e-6);
      // Confirmed once above P_C, kept until below P_T.
      EXPECT_GE(number(ta[k], "existence"), 0.1);
      EXPECT_LE(number(ta[k], "existence"), 1.0);
    }
    ++i;
  }
  EXPECT_EQ(i, sc.scans.size());
  std::filesystem::remove(tracks_file);
}

TEST(ipda_plugin, SetOverridesReachTheTracker) {
  if (bin().empty()) GTEST_SKIP() << "PELORUS_BIN not set";
  if (!std::filesystem::exists(kScenario)) FAIL() << "no dataset at " << kScenario;
  std::string a, b;
  ASSERT_EQ(run("track-eval " + kScenario + " --params " IPDA_CONFIG, &a), 0);
  // A confirmation threshold close to 1 confirms nothing in this short scenario.
  ASSERT_EQ(run("track-eval " + kScenario + " --params " IPDA_CONFIG +
                    " --set confirm_threshold=0.999999 --set detection_probability=0.05",
                &b),
            0)
      << b;
  json::Value va, vb;
  std::string err;
  ASSERT_TRUE(json::parse(a, &va, &err));
  ASSERT_TRUE(json::parse(b, &vb, &err));
  EXPECT_GT(number(va, "confirmed_tracks"), 0.0);
  EXPECT_LT(number(vb, "confirmed_tracks"), number(va, "confirmed_tracks"));
}

TEST(ipda_plugin, BadArgumentsFailWithoutOutput) {
  if (bin().empty()) GTEST_SKIP() << "PELORUS_BIN not set";
  std::string out;
  EXPECT_EQ(
      run("track-eval " + kScenario + " --params " IPDA_CONFIG + " --set gate_probability=2", &out),
      2);
  EXPECT_TRUE(out.empty()) << out;
  EXPECT_EQ(run("track-eval " + kScenario + " --set no_such_param=1", &out), 2);
  EXPECT_EQ(run("track-eval /nonexistent/folder", &out), 2);
  EXPECT_NE(run("track-eval " + kScenario + " --tracker org.example.no_such_tracker", &out), 0);
}

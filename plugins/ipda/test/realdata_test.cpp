// Regression on the real Autoferry radar data: every scenario's mean GOSPA
// with the committed configs/tracking/autoferry.yaml must stay within 10 %
// of the figure committed in test/data/autoferry_gospa.txt (and in the
// README). Also checks that a replay is deterministic.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/eval_config.hpp"

using namespace pelorus::ipda;

namespace {
std::map<std::string, double> committed() {
  std::map<std::string, double> m;
  std::ifstream f(std::string(IPDA_TEST_DATA) + "/autoferry_gospa.txt");
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    std::string name;
    double g = 0;
    if (is >> name >> g) m[name] = g;
  }
  return m;
}
}  // namespace

TEST(ipda_realdata, GospaDoesNotRegress) {
  const std::string root = std::string(PELORUS_DATA_DIR) + "/autoferry-sensor-fusion";
  if (!std::filesystem::exists(root)) FAIL() << "no dataset at " << root;
  EvalConfig cfg;
  std::string err;
  ASSERT_TRUE(load_eval_config(IPDA_CONFIG, true, &cfg, &err)) << err;
  const auto figures = committed();
  ASSERT_EQ(figures.size(), 5u) << "test/data/autoferry_gospa.txt should list scenarios 2-6";
  for (const auto& [name, gospa] : figures) {
    AutoferryScenario sc;
    ASSERT_TRUE(load_autoferry_scenario(root + "/" + name, &sc, &err, cfg.sensor_id)) << err;
    const ReplayResult r = replay_autoferry(sc, cfg.tracker, cfg.noise, cfg.scoring);
    EXPECT_LE(r.eval.gospa_mean, 1.10 * gospa)
        << name << ": mean GOSPA " << r.eval.gospa_mean << " m vs committed " << gospa << " m";
    EXPECT_EQ(r.eval.scans, sc.scans.size());
    EXPECT_EQ(r.rejections, 0u) << name;
  }
}

TEST(ipda_realdata, ReplayIsDeterministic) {
  const std::string dir = std::string(PELORUS_DATA_DIR) + "/autoferry-sensor-fusion/scenario2";
  if (!std::filesystem::exists(dir)) FAIL() << "no dataset at " << dir;
  EvalConfig cfg;
  std::string err;
  ASSERT_TRUE(load_eval_config(IPDA_CONFIG, true, &cfg, &err)) << err;
  AutoferryScenario sc;
  ASSERT_TRUE(load_autoferry_scenario(dir, &sc, &err)) << err;
  const ReplayResult a = replay_autoferry(sc, cfg.tracker, cfg.noise, cfg.scoring, true);
  const ReplayResult b = replay_autoferry(sc, cfg.tracker, cfg.noise, cfg.scoring, true);
  EXPECT_EQ(a.tracks_lines, b.tracks_lines);
  EXPECT_EQ(a.tracks_lines.size(), sc.scans.size());
}

TEST(ipda_realdata, LoaderRejectsBrokenFilesWithTheirName) {
  const auto tmp = std::filesystem::temp_directory_path() / "ipda_loader_test";
  std::filesystem::create_directories(tmp);
  {
    std::ofstream(tmp / "x_detections.json")
        << R"([{"sensorID": 2, "time": 1.0, "ownshipPosition": [0, 0], "measurement": [[1, 2], [3]]}])";
    std::ofstream(tmp / "x_groundTruth.json") << "[[]]";
  }
  AutoferryScenario sc;
  std::string err;
  EXPECT_FALSE(load_autoferry_scenario(tmp.string(), &sc, &err));
  EXPECT_NE(err.find("x_detections.json"), std::string::npos) << err;
  EXPECT_NE(err.find("entry 0"), std::string::npos) << err;
  {
    std::ofstream(tmp / "x_detections.json")
        << R"([{"sensorID": 2, "time": 1.0, "ownshipPosition": [0, 0], "measurement": [5, 6]}])";
  }
  ASSERT_TRUE(load_autoferry_scenario(tmp.string(), &sc, &err)) << err;
  ASSERT_EQ(sc.scans.size(), 1u);
  ASSERT_EQ(sc.scans[0].plots.size(), 1u);  // MATLAB-squeezed single detection
  EXPECT_DOUBLE_EQ(sc.scans[0].plots[0](1), 6.0);
  std::filesystem::remove_all(tmp);
}

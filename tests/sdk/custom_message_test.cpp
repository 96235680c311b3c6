// The custom-message acceptance test: examples/custom_message (a publisher and
// a subscriber plugin, each its own library, exchanging message types the host
// does not know) is built out of tree against the *installed* SDK, run by the
// installed `pelorus` on its graph, recorded to MCAP and exported by
// `pelorus export`; every exported value is checked against what the plugins
// compute.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace {

using pelorus_test::has;
using pelorus_test::Result;
using pelorus_test::run;

// Per process: CTest runs each test case in a process of its own, possibly in parallel.
const std::string kWork =
    std::string(PELORUS_BINARY_DIR) + "/sdk-custom-message-test/" + std::to_string(getpid());
const std::string kPrefix = kWork + "/prefix";
const std::string kExample = std::string(PELORUS_SOURCE_DIR) + "/examples/custom_message";

std::vector<nlohmann::json> jsonl(const std::string& text) {
  std::vector<nlohmann::json> v;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] == '{') v.push_back(nlohmann::json::parse(line));
  return v;
}

class CustomMessage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Result r = run("rm -rf " + kWork + " && cmake --install " + PELORUS_BINARY_DIR + " --prefix " +
                   kPrefix + " --component Unspecified > /dev/null");
    ASSERT_EQ(r.code, 0) << r.out;
    r = run("cmake -S " + kExample + " -B " + kWork + "/build -G Ninja -DCMAKE_PREFIX_PATH=" +
            kPrefix + " && cmake --build " + kWork + "/build");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  static void TearDownTestSuite() { run("rm -rf " + kWork); }
  static std::string pelorus() { return kPrefix + "/bin/pelorus"; }
};

TEST_F(CustomMessage, PluginsListTheirOwnTypes) {
  Result r = run(pelorus() + " plugins --path " + kWork + "/build");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "com.example.wave_buoy")) << r.out;
  EXPECT_TRUE(has(r, "com.example.msg.SeaState")) << r.out;
}

TEST_F(CustomMessage, RecordedAndExportedWithEveryValue) {
  const std::string rec = kWork + "/sea.mcap";
  Result r = run(pelorus() + " run " + kExample + "/graph.yaml --duration 5 --record " + rec +
                 " --plugin-path " + kWork + "/build");
  ASSERT_EQ(r.code, 0) << r.out;
  Result list = run(pelorus() + " export " + rec + " --list");
  EXPECT_TRUE(has(list, "/buoy/sea_state  com.example.msg.SeaState/1")) << list.out;
  EXPECT_TRUE(has(list, "/stats/stats  com.example.msg.SeaStateStats/1")) << list.out;

  Result e = run(pelorus() + " export " + rec + " --topic /buoy/sea_state --format jsonl");
  ASSERT_EQ(e.code, 0) << e.out;
  auto reports = jsonl(e.out);
  ASSERT_GE(reports.size(), 10u) << e.out;  // 2 Hz for 5 s
  for (size_t i = 0; i < reports.size(); ++i) {
    const auto& m = reports[i];
    const double k = double(i + 1);
    EXPECT_EQ(m["sequence"].get<double>(), k);
    EXPECT_EQ(m["significant_height_m"].get<double>(), 1.0 + 0.25 * k);
    EXPECT_EQ(m["peak_period_s"].get<double>(), 8.0 + 0.5 * k);
    EXPECT_EQ(m["direction_rad"].get<double>(), 0.1 * k);
    EXPECT_EQ(m["quality"].get<double>(), 0.5);
    EXPECT_EQ(m["position_ne"], nlohmann::json::parse("[100, -50]"));
    EXPECT_EQ(m["station_id"].get<int>(), 7);
    EXPECT_EQ(m["station"].get<std::string>(), "buoy-A");
    ASSERT_EQ(m["spectrum"].size(), 3u);
    for (int b = 0; b < 3; ++b) {
      EXPECT_EQ(m["spectrum"][b]["frequency_hz"].get<double>(), 0.05 * (b + 1));
      EXPECT_EQ(m["spectrum"][b]["density_m2s"].get<double>(), k * (b + 1));
    }
  }

  // The subscriber saw every report in order and summarised it.
  Result s = run(pelorus() + " export " + rec + " --topic /stats/stats --format jsonl");
  ASSERT_EQ(s.code, 0) << s.out;
  auto stats = jsonl(s.out);
  ASSERT_EQ(stats.size(), reports.size()) << s.out;
  double period_sum = 0;
  for (size_t i = 0; i < stats.size(); ++i) {
    const double k = double(i + 1);
    period_sum += 8.0 + 0.5 * k;
    EXPECT_EQ(stats[i]["reports"].get<double>(), k);
    EXPECT_EQ(stats[i]["out_of_order"].get<int>(), 0);
    EXPECT_EQ(stats[i]["max_height_m"].get<double>(), 1.0 + 0.25 * k);
    EXPECT_NEAR(stats[i]["mean_period_s"].get<double>(), period_sum / k, 1e-12);
    EXPECT_NEAR(stats[i]["last_energy_m2"].get<double>(), 0.3 * k, 1e-12);
    EXPECT_EQ(stats[i]["header.stamp_ns"], reports[i]["header.stamp_ns"]);
  }

  // CSV: one row per spectrum bin, with the bin's fields after the message's.
  Result c = run(pelorus() + " export " + rec + " --topic /buoy/sea_state --format csv");
  ASSERT_EQ(c.code, 0) << c.out;
  EXPECT_TRUE(has(c, ",station,spectrum.frequency_hz,spectrum.density_m2s\n")) << c.out;
  EXPECT_TRUE(has(c, ",100;-50,7,buoy-A,0.10000000000000001,4\n")) << c.out;
}

// The same seed gives the same bytes, custom types included.
TEST_F(CustomMessage, RecordingIsDeterministic) {
  std::string a = kWork + "/a.mcap", b = kWork + "/b.mcap";
  for (const auto& f : {a, b}) {
    Result r = run(pelorus() + " run " + kExample + "/graph.yaml --duration 2 --record " + f +
                   " --plugin-path " + kWork + "/build");
    ASSERT_EQ(r.code, 0) << r.out;
  }
  EXPECT_EQ(run("cmp " + a + " " + b).code, 0);
}

}  // namespace

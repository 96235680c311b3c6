// End to end through the `pelorus` binary on the bundled real HALO capture: radar-info's report,
// and configs/halo-radar-replay.yaml (pcap replay -> HALO decoder -> plot extractor -> IPDA,
// own ship from the capture's NMEA) judged by what it recorded. Also the simulator's HALO mode
// in the default closed loop.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <string>

#include "process.hpp"

namespace fs = std::filesystem;
using pelorus_test::bin;
using pelorus_test::sh;

namespace {
fs::path tmp() {
  fs::path d = fs::temp_directory_path() / ("pelorus_halo_e2e_" + std::to_string(getpid()));
  fs::create_directories(d);
  return d;
}
std::string src(const std::string& rel) {
  return std::string(PELORUS_SOURCE_DIR) + "/" + rel;
}
// Data rows of a CSV export (the header line excluded).
size_t rows(const std::string& csv) {
  size_t n = 0;
  std::istringstream in(csv);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    if (!line.empty()) ++n;
  }
  return n;
}
}  // namespace

TEST(radar_halo_e2e, RadarInfoReportsTheCapture) {
  int code = -1;
  const std::string out =
      sh(bin() + " radar-info " + src("data/navico-halo-pcap/halo_and_0183.pcap"), &code);
  EXPECT_EQ(code, 0) << out;
  for (const char* k :
       {"\"supported\":true", "\"radar_type\":\"HALO\"", "\"spokes\":6528",
        "\"revolutions_complete\":2", "\"range_settings_m\":[25465]", "\"range_m\":14816",
        "\"range_m\":22224", "\"mode\":\"both\"", "\"serial\":\"1902501034\"", "\"halo\":{"})
    EXPECT_NE(out.find(k), std::string::npos) << k << "\n" << out;
}

TEST(radar_halo_e2e, ReplayPlaysThroughExtractorAndTracker) {
  const fs::path rec = tmp() / "halo.mcap";
  int code = -1;
  const std::string log = sh(bin() + " run " + src("configs/halo-radar-replay.yaml") +
                                 " --record " + rec.string() + " --log-level warn",
                             &code);
  ASSERT_EQ(code, 0) << log;
  // Message counts per topic from the recording's index.
  const std::string list = sh(bin() + " export " + rec.string() + " --list", &code);
  ASSERT_EQ(code, 0) << list;
  auto messages = [&](const std::string& topic) {
    std::smatch m;
    const std::regex re(topic + R"(\s+\S+\s+(\d+) messages)");
    return std::regex_search(list, m, re) ? std::stol(m[1]) : -1L;
  };
  EXPECT_EQ(messages("/replay/spokes"), 204) << list;  // every frame of channel A (204 x 32)
  EXPECT_EQ(messages("/replay/spokes_b"), 0) << list;  // the capture's B channel sent no video
  // Three angle wraps: the extractor closes a scan at each (the first is a partial
  // revolution), and every scan's plots reach the tracker (6 s: too short to confirm tracks).
  EXPECT_EQ(messages("/plots/plots"), 3) << list;
  EXPECT_EQ(messages("/tracker/tracks"), 3) << list;
  const std::string spokes =
      sh(bin() + " export " + rec.string() + " --topic /replay/spokes --format csv", &code);
  ASSERT_EQ(code, 0);
  EXPECT_EQ(rows(spokes), 6528u);  // one CSV row per spoke
  const std::string plots =
      sh(bin() + " export " + rec.string() + " --topic /plots/plots --format csv", &code);
  ASSERT_EQ(code, 0);
  // One row per plot: the harbour (quays, moored boats, the coast) gives hundreds per scan.
  EXPECT_GT(rows(plots), 100u) << plots.substr(0, 400);
  fs::remove_all(rec.parent_path());
}

TEST(radar_halo_e2e, SimulatorHaloModeRunsTheDefaultClosedLoop) {
  int code = -1;
  const std::string log = sh(bin() + " run " + src("configs/default.yaml") +
                                 " --set radar_sim.radar_type=HALO --duration 60 --log-level info",
                             &code);
  ASSERT_EQ(code, 0) << log;
  EXPECT_NE(log.find("HALO simulator"), std::string::npos) << log;
}

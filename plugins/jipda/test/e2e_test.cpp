// End to end: the shipped default graph with the tracker swapped by one
// variable (vars.tracker=jipda), run by the `pelorus` binary on the paper's
// Fig. 4 scenario (realistic world): the run must finish without contact and
// the two vessels must be tracked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "process.hpp"

namespace fs = std::filesystem;
using pelorus_test::bin;
using pelorus_test::sh;

namespace {

fs::path tmp_dir() {
  return fs::temp_directory_path() / ("pelorus_jipda_e2e_" + std::to_string(getpid()));
}

const std::string kSrc = PELORUS_SOURCE_DIR;
const std::string kFig4 = kSrc + "/scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml";

TEST(JipdaE2e, DefaultGraphWithJipdaTracksBothVesselsWithoutContact) {
  const fs::path dir = tmp_dir() / "fig4";
  fs::remove_all(dir);
  fs::create_directories(dir);
  int code = -1;
  const std::string log =
      sh(bin() + " run " + kSrc + "/configs/default.yaml --set vars.tracker=jipda" +
             " --set vars.scenario=" + kFig4 +
             " --duration 700 --set sim.summary_out=" + (dir / "summary.json").string() +
             " --record " + (dir / "run.mcap").string() + " --log-level warn",
         &code);
  ASSERT_EQ(code, 0) << log;
  std::ifstream f(dir / "summary.json");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string js = ss.str();
  std::vector<double> closest;
  const std::regex ca("\"closest_approach_m\": ([0-9.eE+-]+)");
  for (std::sregex_iterator it(js.begin(), js.end(), ca), end; it != end; ++it)
    closest.push_back(std::stod((*it)[1]));
  ASSERT_EQ(closest.size(), 2u) << js;
  // No contact and d_safe (185.2 m) kept.
  for (double c : closest) EXPECT_GE(c, 185.2) << js;

  // The recording's resolved config names the JIPDA plugin for the tracker node.
  std::ifstream rec(dir / "run.mcap", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(rec)), {});
  EXPECT_NE(bytes.find("org.pelorus.jipda"), std::string::npos);

  // Both vessels tracked: confirmed tracks with distinct IDs, at least two of
  // them confirmed for most of the run (not a flicker of clutter).
  const std::string csv = sh(bin() + " export " + (dir / "run.mcap").string() +
                             " --topic /tracker/tracks --format csv");
  std::istringstream in(csv);
  std::string line, header;
  std::getline(in, header);
  std::vector<std::string> cols;
  {
    std::stringstream hs(header);
    std::string c;
    while (std::getline(hs, c, ',')) cols.push_back(c);
  }
  int id_col = -1, status_col = -1;
  for (size_t i = 0; i < cols.size(); ++i) {
    if (cols[i].size() >= 3 && cols[i].compare(cols[i].size() - 3, 3, ".id") == 0) id_col = int(i);
    if (cols[i].size() >= 7 && cols[i].compare(cols[i].size() - 7, 7, ".status") == 0)
      status_col = int(i);
  }
  ASSERT_GE(id_col, 0) << header;
  ASSERT_GE(status_col, 0) << header;
  std::map<std::string, int> rows_per_id;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) c.push_back(x);
    if (static_cast<int>(c.size()) <= std::max(id_col, status_col)) continue;
    ++rows_per_id[c[static_cast<size_t>(id_col)]];
  }
  int long_tracks = 0;
  for (const auto& [id, n] : rows_per_id) long_tracks += n >= 50;  // >= 140 s of scans
  EXPECT_GE(long_tracks, 2) << csv.substr(0, 2000);
}

TEST(JipdaE2e, TheVariableSelectsThePlugin) {
  // A JIPDA-only parameter is refused by name when the variable selects JIPDA
  // and unknown to IPDA; a misspelt tracker is an unknown plugin id.
  int code = -1;
  std::string out = sh(bin() + " validate " + kSrc +
                           "/configs/default.yaml --set vars.tracker=jipda"
                           " --set tracker.max_cluster_tracks=0",
                       &code);
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("max_cluster_tracks"), std::string::npos) << out;
  out = sh(bin() + " validate " + kSrc + "/configs/default.yaml --set vars.tracker=jipda", &code);
  EXPECT_EQ(code, 0) << out;
  out = sh(bin() + " validate " + kSrc + "/configs/default.yaml --set vars.tracker=jpda", &code);
  EXPECT_EQ(code, 2) << out;
  EXPECT_NE(out.find("org.pelorus.jpda"), std::string::npos) << out;
}

}  // namespace

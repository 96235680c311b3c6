// The report in headless Chromium: it renders (the DOM comes back with every
// run section and its inline SVG) and logs no console error. Skipped when no
// chromium binary is installed (Debian package `chromium`).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pelorus/eval/process.hpp"
#include "pelorus/eval/recording.hpp"
#include "pelorus/eval/report.hpp"
#include "process.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

std::string find_chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome"})
    if (fs::exists(p)) return p;
  return "";
}

using pelorus_test::slurp;

TEST(eval_report_browser, RendersWithoutConsoleErrors) {
  std::string chromium = find_chromium();
  if (chromium.empty()) GTEST_SKIP() << "chromium is not installed";
  fs::path dir = fs::temp_directory_path() / "eval_browser_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunRecording r;
  for (int i = 0; i <= 50; ++i) {
    TruthFrame f;
    f.t_s = i;
    VesselState own, obs;
    own.north_m = 5.0 * i;
    own.speed_mps = 5;
    own.v_north_mps = 5;
    obs.north_m = 600 - 5.0 * i;
    obs.east_m = 40;
    obs.heading_rad = obs.course_rad = kPi;
    obs.speed_mps = 5;
    obs.v_north_mps = -5;
    f.ids = {0, 1};
    f.states = {own, obs};
    r.frames.push_back(f);
    r.guidance.push_back({double(i), 0, 5, 0, 0, false});
    r.colav.push_back({double(i), i > 10 ? 0.4 : 0.0, 1, true, 0});
  }
  r.vessels = {{0, true, "own", 10, 3}, {1, false, "obs", 20, 5}};
  RunMetrics m = compute_metrics(trajectories(r.frames, r.vessels), r.colav, r.guidance, {}, {});
  Json summary = Json::array();
  for (const char* n : {"one_s1", "two_s1"}) {
    write_run_plots(dir.string(), n, r, m);
    summary.push(
        run_json({n, "/x.yaml", "g.yaml", 1, 0, std::string("runs/") + n + ".mcap", ""}, &m));
  }
  write_report(dir.string(), summary, "browser test");
  fs::path dom = dir / "dom.html", log = dir / "chromium.log";
  int rc = run_process_lines(
      {chromium, "--headless", "--no-sandbox", "--disable-gpu", "--enable-logging=stderr", "--v=0",
       "--dump-dom", "file://" + (dir / "report.html").string()},
      [&](const std::string& line) { std::ofstream(dom, std::ios::app) << line << "\n"; },
      log.string());
  ASSERT_EQ(rc, 0) << slurp(log);
  std::string d = slurp(dom);
  for (const char* n : {"one_s1", "two_s1"}) {
    EXPECT_NE(d.find(std::string("href=\"#run-") + n + "\""), std::string::npos) << n;
    EXPECT_NE(d.find(std::string("id=\"run-") + n + "\""), std::string::npos) << n;
  }
  EXPECT_NE(d.find("<svg"), std::string::npos);
  std::string l = slurp(log);
  EXPECT_EQ(l.find("CONSOLE"), std::string::npos) << l;
  EXPECT_EQ(l.find("Uncaught"), std::string::npos) << l;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pelorus::eval

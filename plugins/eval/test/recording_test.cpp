// Message conversion, plots and suite bookkeeping without the host.
#include "pelorus/eval/recording.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <pelorus/sdk/messages.hpp>
#include <sstream>

#include "pelorus/eval/png.hpp"
#ifdef PELORUS_EVAL_HAVE_PNG
#include <cairo.h>
#endif
#include "pelorus/eval/report.hpp"
#include "pelorus/eval/suite.hpp"

// This test renders PNGs in-process: librsvg's pango/fontconfig keep process-lifetime caches
// that LeakSanitizer reports at exit. They are not ours (pelorus eval renders in a child
// process, see eval_png_main), so they are suppressed for this binary only.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\nleak:libpango\nleak:librsvg\nleak:libglib\nleak:libgobject\n"
         "leak:libcairo.so\nleak:libharfbuzz\nleak:libgio\n";
}

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

pel_vessel_truth_t vessel(uint32_t id, uint32_t flags, double north, double east, double heading,
                          double v_north, double length, double width, const char* name) {
  pel_vessel_truth_t v{};
  v.id = id;
  v.flags = flags;
  v.north_m = north;
  v.east_m = east;
  v.heading_rad = heading;
  v.course_rad = heading;
  v.speed_mps = 5;
  v.v_north_mps = v_north;
  v.length_m = length;
  v.width_m = width;
  std::snprintf(v.name, sizeof v.name, "%s", name);
  return v;
}

int64_t ns(double t) {
  return int64_t(t * 1e9);
}

RunRecording synthetic() {
  RunRecording r;
  for (int i = 0; i <= 100; ++i) {
    double t = i;
    std::vector<pel_vessel_truth_t> vs = {
        vessel(0, PEL_VESSEL_OWN_SHIP, 5 * t, 0, 0, 5, 10, 3, "own"),
        vessel(1, 0, 1000 - 5 * t, 50, 3.14159, -5, 20, 5, "ferry")};
    auto truth = pelorus::make_message<pel_ground_truth_t>(ns(t));
    truth.vessels = pelorus::make_span(vs);
    add_truth(truth, r);
    auto g = pelorus::make_message<pel_guidance_reference_t>(ns(t));
    g.speed_mps = 5;
    add_guidance(g, r);
    auto c = pelorus::make_message<pel_colav_command_t>(ns(t));
    c.active = 1;
    c.course_offset_rad = i >= 20 ? 0.5 : 0;
    c.speed_factor = 1;
    c.behaviour = 3;
    add_colav(c, r);
    if (i % 5 == 0) {
      std::vector<pel_colav_behaviour_cost_t> b(3);
      b[0].speed_factor = 1;
      b[0].total = 10;
      b[1].course_offset_rad = 0.5;
      b[1].speed_factor = 1;
      b[1].total = 2;
      b[2].course_offset_rad = -0.5;
      b[2].speed_factor = 0.5;
      b[2].total = INFINITY;  // not finite: kept visible as NaN
      auto d = pelorus::make_message<pel_colav_diagnostics_t>(ns(t));
      d.chosen = 1;
      d.active = 1;
      d.behaviours = pelorus::make_span(b);
      add_diagnostics(d, r);
    }
  }
  // Track 7 confirmed for 12 scans (labelled in the plot), track 8 only once.
  for (int k = 0; k < 12; ++k) {
    std::vector<pel_track_t> tr(k == 0 ? 2 : 1);
    tr[0].id = 7;
    tr[0].status = PEL_TRACK_CONFIRMED;
    tr[0].state[0] = 990;
    tr[0].state[1] = 50;
    tr[0].state[2] = -5;
    if (k == 0) {
      tr[1].id = 8;
      tr[1].status = PEL_TRACK_CONFIRMED;
      tr[1].state[1] = 9;
    }
    auto m = pelorus::make_message<pel_tracks_t>(k * 1000000000LL);
    m.scan = 1;
    m.tracks = pelorus::make_span(tr);
    add_tracks(m, r);
  }
  return r;
}

TEST(eval_recording, ConvertsMessages) {
  RunRecording r = synthetic();
  ASSERT_EQ(r.frames.size(), 101u);
  ASSERT_EQ(r.vessels.size(), 2u);
  EXPECT_TRUE(r.vessels[0].own_ship);
  EXPECT_FALSE(r.vessels[1].own_ship);
  EXPECT_EQ(r.vessels[1].name, "ferry");
  EXPECT_DOUBLE_EQ(r.vessels[1].length_m, 20);
  EXPECT_DOUBLE_EQ(r.frames[10].t_s, 10);
  EXPECT_DOUBLE_EQ(r.colav[20].course_offset_rad, 0.5);
  ASSERT_EQ(r.diagnostics.size(), 21u);
  EXPECT_TRUE(std::isnan(r.diagnostics[0].total[2]));  // non-finite kept visible as NaN
  ASSERT_EQ(r.tracks.size(), 13u);
  EXPECT_EQ(r.tracks[0].id, 7u);
  EXPECT_DOUBLE_EQ(r.tracks[0].north_m, 990);
  EXPECT_EQ(r.track_messages, 12u);
}

TEST(eval_recording, MissingFileIsNamed) {
  try {
    load_recording("/nonexistent/run.mcap", Topics{});
    FAIL() << "read a file that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.mcap"), std::string::npos) << e.what();
  }
}

TEST(eval_report, PlotsContainTheData) {
  RunRecording r = synthetic();
  auto trs = trajectories(r.frames, r.vessels);
  MetricParams p;
  RunMetrics m = compute_metrics(trs, r.colav, r.guidance, {}, p);
  // Head-on, 50 m lateral offset, meeting at t = 100 s.
  EXPECT_NEAR(m.min_distance_m, 50, 1e-9);
  std::string traj = trajectory_svg(r, m, "t<1>");
  EXPECT_NE(traj.find("<svg xmlns"), std::string::npos);
  EXPECT_NE(traj.find("t&lt;1&gt;"), std::string::npos);  // escaped title
  EXPECT_NE(traj.find("CPA 50.0 m"), std::string::npos);
  EXPECT_NE(traj.find(">T7<"), std::string::npos);  // track id label
  EXPECT_EQ(traj.find(">T8<"), std::string::npos);  // one-scan clutter track: no label
  EXPECT_NE(traj.find("ferry"), std::string::npos);
  std::string course = course_svg(r, "c");
  EXPECT_NE(course.find("commanded"), std::string::npos);
  EXPECT_NE(course.find("<polyline"), std::string::npos);
  std::string heat = cost_heatmap_svg(r, "h");
  EXPECT_NE(heat.find("+29 deg, x1.00"), std::string::npos);  // 0.5 rad row label
  EXPECT_NE(heat.find("-29 deg, x0.50"), std::string::npos);
  RunRecording empty;
  EXPECT_TRUE(cost_heatmap_svg(empty, "h").empty());
  // Land inside the plotted area is drawn (clipped to it); land far away is not.
  EXPECT_EQ(traj.find("land-clip"), std::string::npos);
  r.land = {{"near", {{0, 100}, {0, 200}, {50, 150}}},
            {"far", {{1e6, 0}, {1e6, 10}, {1e6 + 10, 0}}}};
  std::string with_land = trajectory_svg(r, m, "t");
  EXPECT_NE(with_land.find("land-clip"), std::string::npos);
  size_t polygons = 0;
  for (size_t at = with_land.find("<polygon"); at != std::string::npos;
       at = with_land.find("<polygon", at + 1))
    ++polygons;
  EXPECT_EQ(polygons, 1u);
}

TEST(eval_report, HtmlLinksEveryRun) {
  fs::path dir = fs::temp_directory_path() / "eval_report_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunRecording r = synthetic();
  auto trs = trajectories(r.frames, r.vessels);
  MetricParams p;
  RunMetrics m = compute_metrics(trs, r.colav, r.guidance, {}, p);
  Json summary = Json::array();
  for (const char* n : {"a_s1", "b_s1"}) {
    RunIdentity id{n, "/x.yaml", "g.yaml", 1, 0, std::string("runs/") + n + ".mcap", ""};
    write_run_plots(dir.string(), n, r, m);
    summary.push(run_json(id, &m));
  }
  RunIdentity bad{"c_s1", "/y.yaml", "g.yaml", 1, 4, "runs/c_s1.mcap", "recording missing"};
  summary.push(run_json(bad, nullptr));
  write_report(dir.string(), summary, "test");
  std::ifstream f(dir / "report.html");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string html = ss.str();
  for (const char* n : {"a_s1", "b_s1", "c_s1"}) {
    EXPECT_NE(html.find(std::string("href=\"#run-") + n + "\""), std::string::npos) << n;
    EXPECT_NE(html.find(std::string("id=\"run-") + n + "\""), std::string::npos) << n;
  }
  EXPECT_NE(html.find("recording missing"), std::string::npos);
  EXPECT_EQ(html.find("http://") != std::string::npos &&
                html.find("http://") != html.find("http://www.w3.org/2000/svg"),
            false)
      << "the report must not reference the network";
  EXPECT_TRUE(fs::exists(dir / "plots" / "a_s1_trajectory.svg"));
  EXPECT_TRUE(fs::exists(dir / "plots" / "a_s1_cost.svg"));
  fs::remove_all(dir);
}

TEST(eval_suite, DiscoveryAndNames) {
  fs::path dir = fs::temp_directory_path() / "eval_discovery_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "a" / "deep");
  fs::create_directories(dir / "b");
  for (auto p : {dir / "a" / "x.yaml", dir / "a" / "deep" / "y.yaml", dir / "b" / "x.yaml",
                 dir / "b" / "notes.txt"})
    std::ofstream(p) << "{}\n";
  auto s = discover_scenarios({dir.string(), (dir / "a" / "x.yaml").string()});
  ASSERT_EQ(s.size(), 3u);  // de-duplicated, .txt ignored
  auto n = scenario_names(s);
  // Sorted by path: a/deep/y.yaml, a/x.yaml, b/x.yaml.
  EXPECT_EQ(n[0], "y");
  EXPECT_EQ(n[1], "a_x");
  EXPECT_EQ(n[2], "b_x");
  EXPECT_THROW(discover_scenarios({(dir / "nope").string()}), std::runtime_error);
  fs::remove_all(dir);
}

TEST(eval_suite, ArgumentErrorsAreNamed) {
  bool help = false;
  auto o = parse_eval_args(
      {"s.yaml", "--out", "d", "--seeds", "3", "--jobs", "4", "--d-safe", "200"}, help);
  EXPECT_EQ(o.seeds, 3);
  EXPECT_EQ(o.jobs, 4);
  EXPECT_DOUBLE_EQ(o.params.d_safe_m, 200);
  EXPECT_EQ(o.graph, "configs/default.yaml");
  try {
    parse_eval_args({"s.yaml", "--out", "d", "--seeds", "x"}, help);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--seeds"), std::string::npos);
  }
  EXPECT_THROW(parse_eval_args({"s.yaml"}, help), std::invalid_argument);  // no --out
  EXPECT_THROW(parse_eval_args({"--out", "d"}, help), std::invalid_argument);
  EXPECT_THROW(parse_eval_args({"s.yaml", "--out", "d", "--bogus"}, help), std::invalid_argument);
  parse_eval_args({"--help"}, help);
  EXPECT_TRUE(help);
}

uint32_t be32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}
std::string read_bytes(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(eval_png, EveryPlotHasAValidNonBlankPng) {
  if (!png_available()) {
    // Without librsvg the failure must say why instead of writing nothing silently.
    try {
      svg_to_png("<svg/>", "/tmp/x.png");
      FAIL() << "svg_to_png succeeded in a build without PNG support";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("librsvg"), std::string::npos);
    }
    GTEST_SKIP() << "built without librsvg-2.0: PNG export disabled";
  }
  fs::path dir = fs::temp_directory_path() / ("eval_png_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  RunRecording r = synthetic();
  auto trs = trajectories(r.frames, r.vessels);
  RunMetrics m = compute_metrics(trs, r.colav, r.guidance, {}, MetricParams{});
  auto files = write_run_plots(dir.string(), "a_s1", r, m, /*png=*/true);
  int pngs = 0;
  for (const auto& svg_name : plot_files("a_s1")) {
    fs::path svg = dir / svg_name, png = fs::path(svg).replace_extension(".png");
    ASSERT_TRUE(fs::exists(svg)) << svg;
    ASSERT_TRUE(fs::exists(png)) << png;
    ++pngs;
    const std::string b = read_bytes(png);
    ASSERT_GT(b.size(), 33u);
    EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
    EXPECT_EQ(b.substr(12, 4), "IHDR");
    // 2x the SVG's declared size.
    const std::string text = read_bytes(svg);
    auto attr = [&](const char* name) {
      auto p = text.find(std::string(name) + "=\"");
      return p == std::string::npos ? -1.0 : std::stod(text.substr(p + std::strlen(name) + 2));
    };
    EXPECT_EQ(double(be32(b, 16)), std::ceil(2 * attr("width"))) << png;
    EXPECT_EQ(double(be32(b, 20)), std::ceil(2 * attr("height"))) << png;
#ifdef PELORUS_EVAL_HAVE_PNG
    // Non-blank: decode it again and count pixels that are not the white background.
    cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
    ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* px = cairo_image_surface_get_data(s);
    long ink = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        uint32_t v;
        std::memcpy(&v, px + y * stride + 4 * x, 4);
        ink += (v & 0xFFFFFFu) != 0xFFFFFFu;
      }
    cairo_surface_destroy(s);
    EXPECT_GT(ink, long(w) * h / 200) << png << ": almost blank";
    EXPECT_LT(ink, long(w) * h) << png << ": no background";
#endif
  }
  EXPECT_EQ(pngs, 4);
  EXPECT_EQ(files.size(), 8u);
  // Bad SVG: an error naming the file, no file left behind.
  EXPECT_THROW(svg_to_png("<svg", (dir / "bad.png").string()), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "bad.png"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pelorus::eval

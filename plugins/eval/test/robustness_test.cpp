// The robustness options of `pelorus eval`: parsing, the --set overrides they stand for, the
// per-window effects written into the run JSON, and the non-cooperating scenario copy.
#include "pelorus/eval/robustness.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "pelorus/eval/suite.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::eval {
namespace {

namespace fs = std::filesystem;

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(eval_robustness, OptionsParseAndMapToRadarParameters) {
  bool help = false;
  EvalOptions o = parse_eval_args(
      {"x.yaml", "--out", "d", "--track-loss", "1:300:60", "--track-loss", "2:10:5.5",
       "--false-plots", "0.5:4:3000", "--radar-noise", "2", "--non-cooperating"},
      help);
  ASSERT_EQ(o.robust.track_loss.size(), 2u);
  EXPECT_EQ(o.robust.track_loss[1].target, 2u);
  EXPECT_DOUBLE_EQ(o.robust.track_loss[1].duration_s, 5.5);
  EXPECT_TRUE(o.robust.non_cooperating);
  auto s = robustness_sets(o.robust);
  for (const char* n : {"radar_sim", "plot_sim"}) {
    EXPECT_TRUE(has(s, std::string(n) + ".track_loss=1:300:60,2:10:5.5")) << n;
    EXPECT_TRUE(has(s, std::string(n) + ".false_plots_per_scan=0.5")) << n;
    EXPECT_TRUE(has(s, std::string(n) + ".false_plot_scans=4")) << n;
    EXPECT_TRUE(has(s, std::string(n) + ".false_plot_max_range_m=3000")) << n;
  }
  EXPECT_TRUE(has(s, "plot_sim.noise_scale=2"));
  EXPECT_TRUE(has(s, "radar_sim.range_jitter_m=40"));
  EXPECT_TRUE(has(s, "radar_sim.bearing_jitter_deg=4.6"));
  Json j = robustness_json(o.robust);
  EXPECT_EQ(j.find("track_loss")->items().size(), 2u);
  EXPECT_EQ(j.find("radar_noise_scale")->number(), 2.0);
  EXPECT_TRUE(j.find("non_cooperating")->boolean());

  // No knob: no override, and the JSON says so.
  EvalOptions none = parse_eval_args({"x.yaml", "--out", "d"}, help);
  EXPECT_TRUE(robustness_sets(none.robust).empty());
  EXPECT_TRUE(robustness_json(none.robust).find("radar_noise_scale")->is_null());

  EvalOptions named =
      parse_eval_args({"x.yaml", "--out", "d", "--radar-node", "r1", "--false-plots", "1"}, help);
  auto ns = robustness_sets(named.robust);
  EXPECT_TRUE(has(ns, "r1.false_plots_per_scan=1"));
  EXPECT_EQ(ns.size(), 2u);

  for (std::vector<std::string> bad : {std::vector<std::string>{"--track-loss", "1:300"},
                                       {"--track-loss", "1.5:3:4"},
                                       {"--track-loss", "1:3:0"},
                                       {"--false-plots", "-1"},
                                       {"--false-plots", "1:0"},
                                       {"--radar-noise", "x"},
                                       {"--radar-node", "a.b"}}) {
    std::vector<std::string> args = {"x.yaml", "--out", "d"};
    args.insert(args.end(), bad.begin(), bad.end());
    EXPECT_THROW(parse_eval_args(args, help), std::invalid_argument) << bad[0] << " " << bad[1];
  }
}

TEST(eval_robustness, TrackLossEffectsMeasureTheWindowOnly) {
  // Own ship heading north at 5 m/s, turning 30 deg to starboard between t = 50 and 60 s;
  // obstacle 1 at a fixed point.
  Trajectory own, ob;
  own.info.id = 0;
  own.info.own_ship = true;
  ob.info.id = 1;
  for (int i = 0; i <= 1000; ++i) {
    const double t = i * 0.1;
    const double chi = std::clamp((t - 50) / 10, 0.0, 1.0) * 30 * kDeg;
    VesselState s;
    s.north_m = 5 * t;
    s.course_rad = s.heading_rad = chi;
    own.t_s.push_back(t);
    own.states.push_back(s);
    VesselState o;
    o.north_m = 400;
    ob.t_s.push_back(t);
    ob.states.push_back(o);
  }
  std::vector<ColavSample> cmds(3);
  cmds[0].t_s = 0;
  cmds[1].t_s = 45, cmds[1].course_offset_rad = 30 * kDeg;
  cmds[2].t_s = 95, cmds[2].course_offset_rad = 0;
  RobustnessOptions o;
  o.track_loss = {{1, 10, 20}, {1, 40, 30}};
  Json r = track_loss_effects(robustness_json(o), {own, ob}, cmds);
  const auto& w = r.find("track_loss_windows")->items();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0].find("course_change_deg")->number(), 0, 1e-9);
  EXPECT_NEAR(w[0].find("max_yaw_rate_degps")->number(), 0, 1e-9);
  EXPECT_NEAR(w[0].find("commanded_offset_change_deg")->number(), 0, 1e-9);
  EXPECT_NEAR(w[0].find("min_distance_m")->number(), 400 - 5 * 30, 1e-6);
  EXPECT_NEAR(w[1].find("course_change_deg")->number(), 30, 1e-6);
  EXPECT_NEAR(w[1].find("max_yaw_rate_degps")->number(), 3, 0.05);
  EXPECT_NEAR(w[1].find("commanded_offset_change_deg")->number(), 30, 1e-9);
}

TEST(eval_robustness, NonCooperatingCopyTurnsColregsVesselsIntoNonCooperating) {
  fs::path src = PELORUS_SOURCE_DIR;
  fs::path in = src / "scenarios/paper/fig3_headon_crossing_starboard.yaml";
  ASSERT_TRUE(fs::exists(in));
  fs::path dir = fs::temp_directory_path() / ("eval_noncoop_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  int changed = -1;
  std::string out = write_non_cooperating(in.string(), dir.string(), "fig3", &changed);
  EXPECT_GT(changed, 0);
  namespace sc = pelorus::scenario;
  sc::Scenario a = sc::load_scenario(in.string()), b = sc::load_scenario(out);
  ASSERT_EQ(a.vessels.size(), b.vessels.size());
  for (size_t i = 0; i < a.vessels.size(); ++i) {
    EXPECT_NE(b.vessels[i].behaviour.type, sc::BehaviourType::kColregs);
    EXPECT_FALSE(b.vessels[i].cooperating);
    EXPECT_DOUBLE_EQ(a.vessels[i].start.north_m, b.vessels[i].start.north_m);
  }
  EXPECT_EQ(a.own_ship.params_file, b.own_ship.params_file);  // paths survive the copy
  EXPECT_THROW(write_non_cooperating((dir / "missing.yaml").string(), dir.string(), "m"),
               std::exception);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pelorus::eval

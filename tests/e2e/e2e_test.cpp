// Closed-loop runs through the `pelorus` binary on the graphs in configs/:
// the simulator, LOS guidance, autopilot, obstacle manager and SB-MPC as a
// user runs them, judged by the outcome (closest approach from the
// simulator's summary, first manoeuvre from the recorded ColavCommand).
// Sides are in NED: a positive course offset is a turn to starboard.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "process.hpp"

namespace fs = std::filesystem;
using pelorus_test::bin;
using pelorus_test::sh;

namespace {

// Per process, so that concurrent test runs (ctest -j, two checkouts) never share files.
fs::path e2e_tmp() {
  return fs::temp_directory_path() / ("pelorus_e2e_" + std::to_string(getpid()));
}

constexpr double kDsafe = 185.2;
const double kPi = std::acos(-1.0);

struct Outcome {
  int code = -1;
  std::string log;
  std::vector<double> closest;  // per other vessel, m
  double distance_sailed = 0;
  double first_time = -1;  // s, -1 = no manoeuvre
  std::string first_side = "none";
  double max_abs_offset_deg = 0;
};

Outcome run(const std::string& config, const std::string& scenario, const std::string& extra = "") {
  Outcome o;
  std::string name = fs::path(scenario).stem().string() + "_" + fs::path(config).stem().string();
  fs::path dir = e2e_tmp() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string src = PELORUS_SOURCE_DIR;
  o.log = sh(bin() + " run " + src + "/configs/" + config + " --set vars.scenario=" + src +
                 "/scenarios/" + scenario +
                 " --set sim.summary_out=" + (dir / "summary.json").string() + " --record " +
                 (dir / "run.mcap").string() + " --log-level warn " + extra,
             &o.code);
  std::ifstream f(dir / "summary.json");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string js = ss.str();
  std::regex ca("\"closest_approach_m\": ([0-9.eE+-]+)");
  for (std::sregex_iterator it(js.begin(), js.end(), ca), end; it != end; ++it)
    o.closest.push_back(std::stod((*it)[1]));
  std::smatch m;
  if (std::regex_search(js, m, std::regex("\"distance_sailed_m\": ([0-9.eE+-]+)")))
    o.distance_sailed = std::stod(m[1]);
  // First manoeuvre: first command with |chi_m| >= 15 deg or u_m < 1.
  std::istringstream csv(
      sh(bin() + " export " + (dir / "run.mcap").string() + " --topic /colav/colav --format csv"));
  std::string line;
  std::getline(
      csv,
      line);  // header: log_time_ns,header.stamp_ns,mode,active,course_offset_rad,speed_factor,...
  while (std::getline(csv, line)) {
    std::vector<std::string> c;
    std::stringstream ls(line);
    std::string x;
    while (std::getline(ls, x, ',')) c.push_back(x);
    if (c.size() < 6) continue;
    double t = std::stod(c[0]) * 1e-9, chi = std::stod(c[4]), um = std::stod(c[5]);
    o.max_abs_offset_deg = std::max(o.max_abs_offset_deg, std::abs(chi) * 180 / kPi);
    if (o.first_time < 0 && (std::abs(chi) >= 15 * kPi / 180 - 1e-9 || um < 1)) {
      o.first_time = t;
      o.first_side =
          std::abs(chi) >= 15 * kPi / 180 - 1e-9 ? (chi > 0 ? "starboard" : "port") : "speed";
    }
  }
  return o;
}

double min_of(const std::vector<double>& v) {
  double m = 1e18;
  for (double x : v) m = std::min(m, x);
  return m;
}

std::string describe(const Outcome& o) {
  std::ostringstream s;
  s << "exit " << o.code << ", closest [";
  for (double c : o.closest) s << c << " ";
  s << "] m, first manoeuvre " << o.first_side << " at " << o.first_time << " s\n" << o.log;
  return s.str();
}

}  // namespace

// ---- ground-truth obstacles (configs/ground-truth.yaml) ----------------------

TEST(E2eGroundTruth, HeadOnTurnsStarboardEarlyAndKeepsDsafe_NED) {
  auto o = run("ground-truth.yaml", "basic/head_on.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  ASSERT_EQ(o.closest.size(), 1u) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_EQ(o.first_side, "starboard") << describe(o);
}

TEST(E2eGroundTruth, CrossingFromStarboardGivesWayToStarboardOrSlows_NED) {
  auto o = run("ground-truth.yaml", "basic/crossing_give_way.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_TRUE(o.first_side == "starboard" || o.first_side == "speed") << describe(o);
}

TEST(E2eGroundTruth, FasterVesselJustAbaftStarboardBeamIsGivenWayNotStoodOn_NED) {
  // 8.5 deg abaft our starboard beam, 44 deg converging, faster: crossing by Rule 13(b), so
  // the own ship gives way early (speed or starboard, never the late port turn it made
  // while it took the vessel for an overtaking one and stood on).
  auto o = run("ground-truth.yaml", "decisions/crossing_abaft_beam.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  ASSERT_EQ(o.closest.size(), 1u) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_TRUE(o.first_side == "starboard" || o.first_side == "speed") << describe(o);
  EXPECT_GE(o.first_time, 0) << describe(o);
  EXPECT_LT(o.first_time, 400) << "gave way late (stand-on until the Rule 17 point?) "
                               << describe(o);
}

TEST(E2eGroundTruth, SlowlyClosingCrossingFromStarboardIsGivenWayEarlyToStarboard_NED) {
  // Similar speeds, 43 deg converging, straight-line CPA ~155 m: the collision cost stays
  // below any course change's effort, and at the old 90 s action point (~250 m) only a port
  // turn still passed. The give-way action point (Rule 16) makes it a starboard action
  // while one still clears.
  auto o = run("ground-truth.yaml", "decisions/slow_converging_crossing.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  ASSERT_EQ(o.closest.size(), 1u) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_EQ(o.first_side, "starboard") << describe(o);
}

TEST(E2eGroundTruth, OvertakingPassesClear) {
  auto o = run("ground-truth.yaml", "basic/overtaking.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
}

TEST(E2eGroundTruth, PaperFig3HeadOnAndCrossingFromStarboard_NED) {
  auto o = run("ground-truth.yaml", "paper/fig3_headon_crossing_starboard.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_TRUE(o.first_side == "starboard" || o.first_side == "speed") << describe(o);
}

TEST(E2eGroundTruth, PaperFig4NonCooperatingHeadOnAndCrossingFromPort_NED) {
  auto o = run("ground-truth.yaml", "paper/fig4_noncooperating_headon_crossing_port.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  ASSERT_EQ(o.closest.size(), 2u) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_EQ(o.first_side, "starboard") << describe(o);
  EXPECT_LT(o.max_abs_offset_deg, 89.0)
      << "a clear manoeuvre, not the extreme 90 deg: " << describe(o);
}

TEST(E2eGroundTruth, PaperFig5CrossingFromBothSides_NED) {
  auto o = run("ground-truth.yaml", "paper/fig5_crossing_both_sides.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_EQ(o.first_side, "starboard") << describe(o);
}

TEST(E2eGroundTruth, ImazuMultiShipCasesNoCollision) {
  // Hull contact would be well below 20 m for these vessel sizes; d_safe is
  // asserted where the geometry allows it (see plugins/sbmpc/README.md).
  for (const char* c :
       {"imazu/imazu05.yaml", "imazu/imazu08.yaml", "imazu/imazu15.yaml", "imazu/imazu20.yaml"}) {
    auto o = run("ground-truth.yaml", c);
    ASSERT_EQ(o.code, 0) << c << ": " << describe(o);
    EXPECT_GE(min_of(o.closest), kDsafe) << c << ": " << describe(o);
  }
}

// ---- plot-level radar + IPDA (configs/plots.yaml) ----------------------------

TEST(E2eRadarPlots, PaperFig4ThroughTrackerKeepsDsafe_NED) {
  auto o = run("plots.yaml", "paper/fig4_noncooperating_headon_crossing_port.yaml");
  ASSERT_EQ(o.code, 0) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_EQ(o.first_side, "starboard") << describe(o);
}

TEST(E2eSpokeRadar, DefaultGraphFig4KeepsDsafeAndTurnsStarboard_NED) {
  // The README's main job: spoke-level Simrad 4G simulator -> plot extraction -> IPDA ->
  // obstacle manager -> SB-MPC. Both CPAs of the Fig. 4 run fall before 700 s.
  auto o =
      run("default.yaml", "paper/fig4_noncooperating_headon_crossing_port.yaml", "--duration 700");
  ASSERT_EQ(o.code, 0) << describe(o);
  ASSERT_EQ(o.closest.size(), 2u) << describe(o);
  EXPECT_GE(min_of(o.closest), kDsafe) << describe(o);
  EXPECT_EQ(o.first_side, "starboard") << describe(o);
}

TEST(E2eDeterminism, SameSeedSameRecording) {
  auto a = run("plots.yaml", "basic/head_on.yaml", "--seed 5 --duration 200");
  auto p = e2e_tmp() / "head_on_plots" / "run.mcap";
  std::ifstream fa(p, std::ios::binary);
  std::string ra((std::istreambuf_iterator<char>(fa)), {});
  auto b = run("plots.yaml", "basic/head_on.yaml", "--seed 5 --duration 200");
  std::ifstream fb(p, std::ios::binary);
  std::string rb((std::istreambuf_iterator<char>(fb)), {});
  ASSERT_EQ(a.code, 0) << describe(a);
  ASSERT_GT(ra.size(), 10000u);
  EXPECT_TRUE(ra == rb) << "recordings of the full closed loop differ between identical runs";
}

TEST(E2eDeterminism, SeedsVaryTheWorldAndSeedZeroIsNominal) {
  // configs/default.yaml passes the run seed to the simulator (sim.perturb_seed: ${seed}):
  // N seeds of one case are N worlds, the same seed twice the same world bit for bit, and
  // without perturbation (seed 0, or perturb_seed=0 as `pelorus eval --perturb none` sets)
  // the ideal world is the same for every seed, as before seeds varied the world.
  auto truth = [&](const std::string& extra) {
    auto o = run("ground-truth.yaml", "basic/crossing_give_way.yaml", "--duration 60 " + extra);
    EXPECT_EQ(o.code, 0) << describe(o);
    fs::path rec = e2e_tmp() / "crossing_give_way_ground-truth" / "run.mcap";
    return sh(bin() + " export " + rec.string() + " --topic /sim/truth --format csv");
  };
  std::vector<std::string> seeds;
  for (int k = 1; k <= 3; ++k) seeds.push_back(truth("--seed " + std::to_string(k)));
  ASSERT_GT(seeds[0].size(), 1000u);
  EXPECT_NE(seeds[0], seeds[1]);
  EXPECT_NE(seeds[0], seeds[2]);
  EXPECT_NE(seeds[1], seeds[2]);
  EXPECT_EQ(seeds[1], truth("--seed 2"));
  const std::string nominal = truth("--seed 0 --set vars.world=ideal");
  EXPECT_NE(nominal, seeds[0]);
  for (int k = 1; k <= 2; ++k)
    EXPECT_EQ(nominal, truth("--seed " + std::to_string(k) +
                             " --set vars.world=ideal --set sim.perturb_seed=0"))
        << "seed " << k;
}

// ---- `pelorus eval` on a small suite (issue acceptance: Imazu 1-4 + the paper's three, 2 seeds)

TEST(E2eEval, SmallSuiteNoCollisionAndRuleCompliantFirstManoeuvre_NED) {
  // Pinned to the nominal cases in the ideal world (--world ideal --perturb none): the
  // assertions (starboard first, d_safe kept) are about these encounters as written. In
  // perturbed worlds SB-MPC sometimes overtakes Imazu 3 by slowing down instead (see
  // plugins/eval/README.md, "Realistic vs ideal world").
  std::string src = PELORUS_SOURCE_DIR;
  fs::path out = e2e_tmp() / "eval_suite";
  fs::remove_all(out);
  int code = -1;
  std::string log =
      sh(bin() + " eval " + src + "/scenarios/imazu/imazu01.yaml " + src +
             "/scenarios/imazu/imazu02.yaml " + src + "/scenarios/imazu/imazu03.yaml " + src +
             "/scenarios/imazu/imazu04.yaml " + src + "/scenarios/paper --graph " + src +
             "/configs/ground-truth.yaml --world ideal --perturb none --seeds 2 --jobs 2 " +
             "--discard-recordings --no-report --out " + out.string(),
         &code);
  ASSERT_EQ(code, 0) << log;
  // summary.json is a list of run objects; python3 (a listed dependency) flattens it.
  std::string rows =
      sh("python3 -c 'import json,sys\nfor r in json.load(open(sys.argv[1])):\n"
         "  print(r[\"scenario\"], str(r[\"collision\"]).lower(), r[\"min_distance_m\"], "
         "r[\"first_manoeuvre_side\"])' " +
         (out / "summary.json").string());
  std::map<std::string, int> seen;
  std::istringstream in(rows);
  std::string scen_path, collision, side;
  double min_d = 0;
  while (in >> scen_path >> collision >> min_d >> side) {
    std::string scen = fs::path(scen_path).stem().string();
    seen[scen]++;
    EXPECT_EQ(collision, "false") << scen;
    EXPECT_GE(min_d, kDsafe) << scen;
    if (scen == "imazu04") {
      // Own ship stands on for a vessel crossing from port (Rule 17): no turn to port;
      // a late speed reduction or a starboard turn once the give-way vessel fails is allowed.
      EXPECT_NE(side, "port") << scen;
    } else {
      EXPECT_EQ(side, "starboard") << scen;
    }
  }
  const std::string& js = rows;
  EXPECT_EQ(seen.size(), 7u) << js.substr(0, 2000);
  for (const auto& [s, n] : seen) EXPECT_EQ(n, 2) << s;
}

// ---- open-loop replay of the decision part (configs/replay-decision.yaml)

TEST(E2eReplay, OpenLoopReplayReproducesTheRecordedDecisionsAndAnswersWhatIf) {
  auto o =
      run("plots.yaml", "paper/fig4_noncooperating_headon_crossing_port.yaml", "--duration 500");
  ASSERT_EQ(o.code, 0) << describe(o);
  std::string src = PELORUS_SOURCE_DIR;
  fs::path dir = e2e_tmp() / "fig4_noncooperating_headon_crossing_port_plots";
  auto replay = [&](const std::string& name, const std::string& extra) {
    int code = -1;
    std::string log =
        sh(bin() + " run " + src + "/configs/replay-decision.yaml --set vars.recording=" +
               (dir / "run.mcap").string() + " --record " + (dir / name).string() + " " + extra,
           &code);
    EXPECT_EQ(code, 0) << log;
    return sh(bin() + " export " + (dir / name).string() + " --topic /colav/colav --format csv");
  };
  std::string recorded =
      sh(bin() + " export " + (dir / "run.mcap").string() + " --topic /colav/colav --format csv");
  ASSERT_GT(std::count(recorded.begin(), recorded.end(), '\n'), 90);
  // Same parameters: the same commands at the same times, bit for bit.
  EXPECT_EQ(replay("same.mcap", ""), recorded);
  // Another safety distance: a different decision on the same recorded situation.
  EXPECT_NE(replay("dsafe.mcap", "--set colav.d_safe_m=400"), recorded);
}

// World (the simulator core) driven directly: behaviours, current, noise
// determinism, unreachable-speed reporting, and the property the paper
// scenarios are built for: without avoidance the obstacles come within d_safe.
#include "world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "pelorus/marine/angles.hpp"
#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace pelorus;
using namespace pelorus::sim_world;
namespace sc = pelorus::scenario;

namespace {

const std::string kSrc = PELORUS_SOURCE_DIR;
const std::string kVessels = kSrc + "/configs/vessels";
const std::string kTelemetron = kVessels + "/telemetron.yaml";

// A scenario in code: own ship (Telemetron) sailing north at 5 m/s.
sc::Scenario base_scenario(double duration = 600.0) {
  sc::Scenario s;
  s.name = "unit";
  s.duration_s = duration;
  s.own_ship.name = "own";
  s.own_ship.length_m = 8;
  s.own_ship.width_m = 3;
  s.own_ship.params_file = kTelemetron;
  s.own_ship.start = {0, 0, 0, 0, 5.0};
  s.own_mission = {{0, 0, 5.0}, {5000, 0, 5.0}};
  return s;
}

sc::Vessel target(const std::string& name, sc::StartState st, sc::BehaviourType type) {
  sc::Vessel v;
  v.name = name;
  v.length_m = 10;
  v.width_m = 3;
  v.start = st;
  v.start.heading_rad = st.course_rad;
  v.behaviour.type = type;
  v.cooperating = type == sc::BehaviourType::kColregs;
  return v;
}

// Closed loop of the own ship with the marine library's LOS + autopilot (what
// the los_guidance and autopilot_pd nodes do), at `rate` Hz.
struct Loop {
  World& w;
  marine::LosGuidance los;
  marine::Autopilot ap;
  double rate = 10.0;
  marine::Reference last{};
  Loop(World& world, const sc::Scenario& s, const marine::LosParams& lp = {})
      : w(world), ap(marine::load_vessel_params(s.own_ship.params_file)) {
    std::vector<marine::Waypoint> wps;
    for (const auto& p : s.own_mission) wps.push_back({p.north_m, p.east_m, p.speed_mps});
    los = marine::LosGuidance(wps, lp);
  }
  void tick() {
    const NavSolution n = w.nav();
    const marine::VesselState st{n.north, n.east, n.heading, n.surge, n.sway, n.yaw_rate};
    last = los.update(n.north, n.east);
    w.set_actuator(ap.compute(st, last.course, last.speed, 1.0 / rate));
    w.advance_to(w.time() + 1.0 / rate);
  }
};

}  // namespace

class sim_world_World : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kTelemetron)) FAIL() << "no " << kTelemetron;
  }
};

TEST_F(sim_world_World, KinematicConstantVelocityAndSchedule) {
  sc::Scenario s = base_scenario();
  s.vessels.push_back(
      target("cv", {1000, 1000, sc::kPi / 2, 0, 4.0}, sc::BehaviourType::kConstantVelocity));
  sc::Vessel sch = target("sch", {-1000, 0, 0, 0, 2.0}, sc::BehaviourType::kScheduled);
  sch.behaviour.manoeuvres = {{100.0, sc::kPi / 2, std::nullopt}, {200.0, std::nullopt, 0.0}};
  s.vessels.push_back(sch);
  World w(s, WorldConfig{});
  w.advance_to(100.0);
  auto t = w.truth();
  ASSERT_EQ(t.size(), 3u);
  EXPECT_TRUE(t[0].own_ship);
  EXPECT_EQ(t[1].id, 1u);
  EXPECT_NEAR(t[1].north, 1000.0, 1e-6);
  EXPECT_NEAR(t[1].east, 1000.0 + 400.0, 1e-6);
  EXPECT_NEAR(t[2].north, -1000.0 + 200.0, 1e-6);  // still northbound at t = 100
  w.advance_to(200.0);
  t = w.truth();
  // Turned east at 3 deg/s (30 s for 90 deg), then sailed east.
  EXPECT_NEAR(marine::angle_diff(t[2].heading, sc::kPi / 2), 0.0, 1e-9);
  EXPECT_GT(t[2].east, 120.0);
  EXPECT_LT(t[2].east, 200.0);
  w.advance_to(260.0);
  t = w.truth();
  EXPECT_NEAR(t[2].speed, 0.0, 1e-9);  // stopped at 0.2 m/s^2 within 10 s of t = 200
}

TEST_F(sim_world_World, WaypointRouteIsFollowed) {
  sc::Scenario s = base_scenario(1000);
  sc::Vessel r = target("route", {0, 2000, 0, 0, 5.0}, sc::BehaviourType::kWaypoints);
  r.behaviour.waypoints = {{1000, 2000, 5.0}, {1000, 3000, 5.0}};
  s.vessels.push_back(r);
  World w(s, WorldConfig{});
  double min_to_corner = 1e9;
  for (int k = 1; k <= 600; ++k) {
    w.advance_to(k * 1.0);
    const auto t = w.truth()[1];
    min_to_corner = std::min(min_to_corner, std::hypot(t.north - 1000, t.east - 3000));
  }
  EXPECT_LT(min_to_corner, 60.0);  // reached the final waypoint's neighbourhood
  const auto t = w.truth()[1];
  EXPECT_NEAR(marine::angle_diff(t.course, sc::kPi / 2), 0.0, 0.05);  // holds the last leg's course
}

TEST_F(sim_world_World, ColregsHeadOnTurnsStarboardAndNonCooperatingWrongWay) {
  for (auto type : {sc::BehaviourType::kColregs, sc::BehaviourType::kNonCooperating}) {
    sc::Scenario s = base_scenario();
    sc::Vessel v = target("ho", {3000, 20, -sc::kPi, 0, 5.0}, type);
    v.behaviour.wrong_way_turn = true;
    s.vessels.push_back(v);
    World w(s, WorldConfig{});
    Loop loop(w, s);
    double min_course = 0.0, max_course = 0.0;
    for (int k = 0; k < 3000; ++k) {
      loop.tick();
      const double c = marine::angle_diff(w.truth()[1].course, -sc::kPi);
      min_course = std::min(min_course, c);
      max_course = std::max(max_course, c);
    }
    if (type == sc::BehaviourType::kColregs) {
      EXPECT_NEAR(max_course, 30 * sc::kDegToRad, 1e-3);  // starboard turn of turn_deg
      EXPECT_NEAR(min_course, 0.0, 1e-3);
    } else {
      EXPECT_NEAR(min_course, -30 * sc::kDegToRad, 1e-3);  // the dangerous port turn
      EXPECT_NEAR(max_course, 0.0, 1e-3);
    }
  }
}

TEST_F(sim_world_World, ColregsStandOnVesselKeepsCourse) {
  sc::Scenario s = base_scenario();
  // Own ship approaches from this vessel's port side (vessel heads west, own
  // ship comes from the south): the vessel is stand-on.
  sc::Vessel v = target("so", {1500, 1500, -sc::kPi / 2, 0, 5.0}, sc::BehaviourType::kColregs);
  s.vessels.push_back(v);
  World w(s, WorldConfig{});
  Loop loop(w, s);
  for (int k = 0; k < 4000; ++k) {
    loop.tick();
    EXPECT_NEAR(marine::angle_diff(w.truth()[1].course, -sc::kPi / 2), 0.0, 1e-9);
  }
}

TEST_F(sim_world_World, CurrentCarriesAnUnpoweredShip) {
  sc::Scenario s = base_scenario(100);
  s.own_ship.start.speed_mps = 0.0;
  s.environment.current_east_mps = 0.5;
  World w(s, WorldConfig{});
  w.advance_to(100.0);
  const auto t = w.truth()[0];
  // Damping drags the hull along with the water: after 100 s it moves with the
  // current (the Telemetron's sway time constant is ~20 s).
  EXPECT_NEAR(t.v_east, 0.5, 0.05);
  EXPECT_GT(t.east, 20.0);
  EXPECT_NEAR(t.north, 0.0, 1.0);
}

TEST_F(sim_world_World, NoiseIsSeededAndDeterministic) {
  sc::Scenario s = base_scenario(60);
  s.environment.nav_noise = {1.0, 0.01, 0.1, 0.01, 0.01};
  s.vessels.push_back(target("cv", {1000, 100, -sc::kPi, 0, 3.0}, sc::BehaviourType::kColregs));
  auto run = [&](uint64_t seed) {
    WorldConfig c;
    c.seed = seed;
    World w(s, c);
    Loop loop(w, s);
    std::vector<double> trace;
    for (int k = 0; k < 600; ++k) {
      loop.tick();
      const NavSolution n = w.nav();
      for (const Truth& t : w.truth()) {
        trace.push_back(t.north);
        trace.push_back(t.east);
        trace.push_back(t.heading);
      }
      trace.push_back(n.north);
      trace.push_back(n.heading);
    }
    return trace;
  };
  const auto a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i)
    ASSERT_EQ(a[i], b[i]) << "differs at " << i;  // bit-identical
  size_t differing = 0;
  for (size_t i = 0; i < a.size(); ++i) differing += a[i] != c[i];
  EXPECT_GT(differing, a.size() / 4);
}

TEST_F(sim_world_World, NoiseHasTheRequestedSpread) {
  sc::Scenario s = base_scenario(10);
  s.environment.nav_noise.position_m = 2.0;
  World w(s, WorldConfig{});
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int i = 0; i < n; ++i) {
    const double e = w.nav().north - w.own_state().north;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.15);  // 5 sigma of the mean estimate
  EXPECT_NEAR(sd, 2.0, 0.15);
  WorldConfig quiet;
  quiet.nav_noise = false;
  World q(s, quiet);
  EXPECT_EQ(q.nav().north, q.own_state().north);
}

TEST_F(sim_world_World, UnreachableImazuSpeedIsReportedOnce) {
  sc::LoadOptions opt;
  opt.vessel_dir = kVessels;
  const sc::Scenario s =
      sc::load_scenario(std::string(PELORUS_DATA_DIR) + "/imazu/imazu_cases/imazu01.yaml", opt);
  World w(s, WorldConfig{});
  int n = 0;
  for (const auto& m : w.warnings()) n += m.find("reaches at most") != std::string::npos;
  EXPECT_EQ(n, 1);
  // ...and sailed as close as possible: full thrust gives the model's top speed.
  Loop loop(w, s);
  for (int k = 0; k < 2000; ++k) loop.tick();
  EXPECT_NEAR(w.truth()[0].speed, w.own_model().max_surge_speed(), 0.05);
  EXPECT_LT(w.own_model().max_surge_speed(), 10.0);
}

TEST_F(sim_world_World, PaperScenariosNeedAvoidance) {
  // Without any avoidance (own ship on its mission, obstacles on their
  // routes/schedules, no COLREGs reactions) every obstacle comes within
  // d_safe = 185.2 m, and none is within d_init = 1852 m at the start.
  for (const char* f : {"fig3_headon_crossing_starboard",
                        "fig4_noncooperating_headon_crossing_port", "fig5_crossing_both_sides"}) {
    SCOPED_TRACE(f);
    const sc::Scenario s = sc::load_scenario(kSrc + "/scenarios/paper/" + f + ".yaml");
    ASSERT_EQ(s.vessels.size(), 2u);
    WorldConfig c;
    c.obstacle_reactions = false;
    c.nav_noise = false;
    World w(s, c);
    for (const Truth& t : w.truth()) {
      if (t.own_ship) continue;
      EXPECT_GT(std::hypot(t.north, t.east), 1852.0) << t.name;
    }
    Loop loop(w, s);
    while (!w.finished()) loop.tick();
    for (const Encounter& e : w.summary().encounters) EXPECT_LT(e.closest_m, 185.2) << e.name;
  }
}

TEST_F(sim_world_World, SummaryJson) {
  sc::Scenario s = base_scenario(100);
  s.vessels.push_back(target("a \"quoted\" name", {500, 0, -sc::kPi, 0, 0.0},
                             sc::BehaviourType::kConstantVelocity));
  s.areas.push_back({"rock", sc::AreaType::kLand, {{300, -50}, {300, 50}, {350, 50}, {350, -50}}});
  World w(s, WorldConfig{});
  Loop loop(w, s);
  while (!w.finished()) loop.tick();
  const Summary sum = w.summary();
  EXPECT_NEAR(sum.duration_s, 100.0, 1e-9);
  EXPECT_GT(sum.distance_sailed_m, 400.0);
  ASSERT_EQ(sum.area_entries.size(), 1u);
  EXPECT_EQ(sum.area_entries[0].area, "rock");
  const std::string j = sum.to_json();
  EXPECT_NE(j.find("\"closest_approach_m\""), std::string::npos);
  EXPECT_NE(j.find("a \\\"quoted\\\" name"), std::string::npos);
}

// A start speed far beyond the model made the state NaN from the first step,
// which eval then scored as "no collision": it is refused naming the scenario.
TEST_F(sim_world_World, StartSpeedFarBeyondTheModelIsRefused) {
  sc::Scenario s = base_scenario();
  s.own_ship.start.speed_mps = 3000.0;
  try {
    World w(s, WorldConfig{});
    FAIL() << "a 3000 m/s start was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("own ship start speed 3000 m/s is beyond"),
              std::string::npos)
        << e.what();
  }
  s.own_ship.start.speed_mps = 15.0;  // above the top speed but reachable downwards: accepted
  World ok(s, WorldConfig{});
  ok.advance_to(10.0);
  EXPECT_TRUE(std::isfinite(ok.nav().north));
}

namespace {

// Sails a scenario file with LOS + autopilot and no avoidance; returns the truth at 1 Hz
// (every field, so that two worlds compare bit for bit) and the summary.
struct Sailed {
  std::vector<std::vector<Truth>> truth;
  Summary summary;
};
Sailed sail(const sc::Scenario& s, const WorldConfig& c) {
  World w(s, c);
  Loop loop(w, s);
  Sailed r;
  int k = 0;
  while (!w.finished()) {
    if (k++ % 10 == 0) r.truth.push_back(w.truth());
    loop.tick();
  }
  r.summary = w.summary();
  return r;
}

bool same(const Sailed& a, const Sailed& b) {
  if (a.truth.size() != b.truth.size()) return false;
  for (size_t i = 0; i < a.truth.size(); ++i)
    for (size_t j = 0; j < a.truth[i].size(); ++j) {
      const Truth &x = a.truth[i][j], &y = b.truth[i][j];
      if (x.north != y.north || x.east != y.east || x.heading != y.heading || x.speed != y.speed)
        return false;
    }
  return true;
}

WorldConfig realistic(uint64_t seed) {
  WorldConfig c;
  c.perturb.seed = seed;
  c.perturb.bounds.mismatch_frac = 0.15;
  c.perturb.bounds.current_max_mps = 0.3;
  return c;
}

}  // namespace

TEST_F(sim_world_World, PerturbSeedZeroIsTheNominalScenario) {
  const sc::Scenario s = sc::load_scenario(kSrc + "/scenarios/imazu/imazu12.yaml");
  WorldConfig plain;  // no perturbation configured at all
  const Sailed nominal = sail(s, plain);
  // Seed 0 with every bound on, or geometry switched off, is the same world bit for bit.
  const Sailed zero = sail(s, realistic(0));
  EXPECT_TRUE(same(nominal, zero));
  WorldConfig zero_flat = realistic(0);
  zero_flat.perturb.geometry = false;
  EXPECT_TRUE(same(nominal, sail(s, zero_flat)));
  EXPECT_EQ(zero.summary.perturbation.seed, 0u);
}

TEST_F(sim_world_World, PerturbSeedsGiveDistinctReproducibleWorldsWithinBounds) {
  const sc::Scenario s = sc::load_scenario(kSrc + "/scenarios/imazu/imazu12.yaml");
  const WorldConfig c0 = realistic(1);
  const PerturbBounds& b = c0.perturb.bounds;
  std::vector<Sailed> runs;
  for (uint64_t k = 1; k <= 5; ++k) {
    runs.push_back(sail(s, realistic(k)));
    const PerturbDraw& d = runs.back().summary.perturbation;
    EXPECT_EQ(d.seed, k);
    ASSERT_EQ(d.vessels.size(), 3u);
    for (const auto& v : d.vessels) {
      EXPECT_LE(std::abs(v.course_rad), b.course_rad);
      EXPECT_LE(std::abs(v.speed_frac), b.speed_frac);
      EXPECT_LE(std::abs(v.cross_track_m), b.cross_track_m);
      EXPECT_LE(std::abs(v.timing_s), b.timing_s);
    }
    EXPECT_LE(std::abs(d.own_heading_rad), b.own_heading_rad);
    for (double f : {d.mass_frac, d.damping_frac, d.thrust_frac}) EXPECT_LE(std::abs(f), 0.15);
    EXPECT_LE(std::hypot(d.current_north_mps, d.current_east_mps), 0.3 + 1e-12);
  }
  for (size_t i = 0; i < runs.size(); ++i)
    for (size_t j = i + 1; j < runs.size(); ++j) EXPECT_FALSE(same(runs[i], runs[j])) << i << j;
  EXPECT_TRUE(same(runs[2], sail(s, realistic(3))));  // seed 3 again: the same world
  // Geometry off: the vessels sail their nominal plans; the own hull and current still vary.
  WorldConfig flat = realistic(2);
  flat.perturb.geometry = false;
  World w(s, flat);
  World w0(s, WorldConfig{});
  for (size_t i = 1; i < w.truth().size(); ++i) {
    EXPECT_EQ(w.truth()[i].north, w0.truth()[i].north);
    EXPECT_EQ(w.truth()[i].course, w0.truth()[i].course);
  }
  EXPECT_NE(w.own_model().max_surge_speed(), w0.own_model().max_surge_speed());
}

TEST_F(sim_world_World, PerturbedImazuEncountersStayConflicts) {
  // The perturbation moves each vessel's closest point of approach by a bounded amount (at
  // most ~ cross-track + timing x relative speed): a vessel that nominally passes within
  // d_safe / 2 of an own ship that does not avoid still comes within d_safe in every seed,
  // and a perturbed CPA differs from the nominal one by less than that bound.
  for (int i = 1; i <= 21; ++i) {
    char f[64];
    std::snprintf(f, sizeof f, "/scenarios/imazu/imazu%02d.yaml", i);
    const sc::Scenario s = sc::load_scenario(kSrc + f);
    WorldConfig c;
    c.obstacle_reactions = false;
    const Summary nominal = sail(s, c).summary;
    for (uint64_t k = 1; k <= 3; ++k) {
      c.perturb = realistic(k).perturb;
      const Summary p = sail(s, c).summary;
      for (size_t v = 0; v < nominal.encounters.size(); ++v) {
        SCOPED_TRACE(std::string(f) + " seed " + std::to_string(k) + " vessel " +
                     std::to_string(v + 1));
        const double n = nominal.encounters[v].closest_m, q = p.encounters[v].closest_m;
        if (n < 92.6) {
          EXPECT_LT(q, 185.2);
        }
        EXPECT_LT(std::abs(q - n), 40.0 + 10.0 * 20.0 + 25.0);
      }
    }
  }
}

// The encounter generator: every generated file loads and validates, its
// label agrees with an independent geometric check of the file (straight-line
// motion stepped in time, sectors by dot and cross products rather than the
// generator's angles), the CPA lies in the asked range, the own ship's speeds
// are sailable by the Telemetron model, and a seed gives the same files.
#include "pelorus/scenario/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <pelorus/marine/vessel_model.hpp>
#include <pelorus/marine/vessel_params.hpp>
#include <sstream>
#include <string>
#include <tuple>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace fs = std::filesystem;
using namespace pelorus::scenario;

namespace {

const std::string kTelemetron =
    (fs::path(PELORUS_SOURCE_DIR) / "configs" / "vessels" / "telemetron.yaml").string();

GeneratorParams params(int count, uint64_t seed) {
  GeneratorParams p;
  p.types = {EncounterType::kHeadOn,          EncounterType::kCrossingGiveWay,
             EncounterType::kCrossingStandOn, EncounterType::kOvertaking,
             EncounterType::kOvertaken,       EncounterType::kMultiShip};
  p.count = count;
  p.seed = seed;
  p.own_vessel_file = kTelemetron;
  return p;
}

struct Kin {
  double n, e, vn, ve, course, speed;
};
Kin kin(const StartState& s) {
  return {s.north_m,
          s.east_m,
          s.speed_mps * std::cos(s.course_rad),
          s.speed_mps * std::sin(s.course_rad),
          s.course_rad,
          s.speed_mps};
}

// Independent classification: sample straight-line motion every 0.05 s until
// the range is 1852 m, then test the sectors with unit vectors.
std::string check_type(const Kin& own, const Kin& obs, double* cpa_out, double* tcpa_out) {
  const double dt = 0.05;
  double t = 0;
  auto rel = [&](double tt, double& dn, double& de) {
    dn = (obs.n + obs.vn * tt) - (own.n + own.vn * tt);
    de = (obs.e + obs.ve * tt) - (own.e + own.ve * tt);
  };
  double dn, de;
  rel(0, dn, de);
  while (std::hypot(dn, de) > 1852.0 && t < 1e5) {
    t += dt;
    rel(t, dn, de);
  }
  // CPA by stepping too.
  double best = 1e18, tbest = 0;
  for (double tt = 0; tt < 4000; tt += 0.05) {
    double a, b;
    rel(tt, a, b);
    if (std::hypot(a, b) < best) best = std::hypot(a, b), tbest = tt;
  }
  *cpa_out = best;
  *tcpa_out = tbest;
  const double r = std::hypot(dn, de);
  const double los_n = dn / r, los_e = de / r;  // own -> obstacle
  const double ho = std::cos(22.5 * kDegToRad), stern = std::cos(112.5 * kDegToRad);
  const double own_h_n = std::cos(own.course), own_h_e = std::sin(own.course);
  const double obs_h_n = std::cos(obs.course), obs_h_e = std::sin(obs.course);
  const double c_own = own_h_n * los_n + own_h_e * los_e;        // cos(beta)
  const double c_obs = obs_h_n * (-los_n) + obs_h_e * (-los_e);  // cos(alpha)
  const double starboard = own_h_n * los_e - own_h_e * los_n;    // sin(beta) > 0: starboard side
  if (c_own > ho && c_obs > ho) return "HO";
  if (c_obs < stern && own.speed > obs.speed) return "OT_ing";
  if (c_own < stern && obs.speed > own.speed) return "OT_en";
  if (c_own > stern && starboard > 0) return "CR_GW";
  if (c_own > stern && starboard < 0) return "CR_SO";
  return "none";
}

struct LabelInfo {
  std::string type;
  std::vector<std::string> pairwise;
};

}  // namespace

TEST(Generator, ClassifyPairBoundaries) {
  const double d = kDegToRad;
  EXPECT_EQ(classify_pair(10 * d, -20 * d, 5, 5), EncounterType::kHeadOn);
  EXPECT_EQ(classify_pair(23 * d, -20 * d, 5, 5), EncounterType::kCrossingGiveWay);
  EXPECT_EQ(classify_pair(-23 * d, 5 * d, 5, 5), EncounterType::kCrossingStandOn);
  EXPECT_EQ(classify_pair(112 * d, 30 * d, 5, 5), EncounterType::kCrossingGiveWay);
  EXPECT_EQ(classify_pair(113 * d, 30 * d, 5, 6), EncounterType::kOvertaken);
  EXPECT_EQ(classify_pair(113 * d, 30 * d, 5, 4), std::nullopt);  // slower, astern
  EXPECT_EQ(classify_pair(10 * d, 170 * d, 6, 4), EncounterType::kOvertaking);
  EXPECT_EQ(classify_pair(10 * d, 170 * d, 4, 6), EncounterType::kCrossingGiveWay);
  // Inside the margin of a boundary: no label.
  EXPECT_EQ(classify_pair(22.0 * d, 0, 5, 5, 1 * d), std::nullopt);
  EXPECT_EQ(classify_pair(30 * d, 112.2 * d, 6, 4, 1 * d), std::nullopt);
  EXPECT_EQ(classify_pair(30 * d, 150 * d, 5.1, 5, 1 * d), std::nullopt);  // speeds within 5 %
}

TEST(Generator, ExpectedFirstSide) {
  using E = EncounterType;
  EXPECT_EQ(expected_first_side({E::kHeadOn}), "starboard");
  EXPECT_EQ(expected_first_side({E::kCrossingGiveWay}), "not-port");
  EXPECT_EQ(expected_first_side({E::kCrossingStandOn}), "not-port");
  EXPECT_EQ(expected_first_side({E::kOvertaking}), std::nullopt);
  EXPECT_EQ(expected_first_side({E::kOvertaken}), std::nullopt);
  EXPECT_EQ(expected_first_side({E::kOvertaking, E::kCrossingStandOn}), "not-port");
  EXPECT_EQ(expected_first_side({E::kCrossingGiveWay, E::kHeadOn, E::kOvertaken}), "starboard");
}

TEST(Generator, LabelsAgreeWithAnIndependentGeometricCheck) {
  const GeneratorParams p = params(240, 11);
  const auto suite = generate_encounters(p);
  ASSERT_EQ(suite.size(), 240u);
  const fs::path dir = fs::path(PELORUS_BINARY_DIR) / "test-tmp" / "generator_labels";
  fs::remove_all(dir);
  write_suite(suite, dir.string());
  const double max_speed =
      pelorus::marine::VesselModel(pelorus::marine::load_vessel_params(kTelemetron))
          .max_surge_speed();
  std::map<std::string, int> per_type;
  int near_stern = 0, near_ho = 0, cpa_low = 0, cpa_high = 0, non_coop = 0;
  for (const auto& g : suite) {
    SCOPED_TRACE(g.scenario.name);
    // Loads and validates with the ordinary loader.
    const Scenario s = load_scenario((dir / (g.scenario.name + ".yaml")).string());
    ++per_type[encounter_type_name(g.type)];
    EXPECT_LE(s.own_ship.start.speed_mps, max_speed);
    for (const auto& w : s.own_mission) EXPECT_LE(w.speed_mps, max_speed);
    EXPECT_GE(s.own_ship.start.speed_mps, p.own_speed_min_mps);
    ASSERT_EQ(s.vessels.size(), g.encounters.size());
    if (g.type == EncounterType::kMultiShip) {
      EXPECT_GE(s.vessels.size(), 2u);
      EXPECT_LE(s.vessels.size(), 4u);
    } else {
      ASSERT_EQ(s.vessels.size(), 1u);
      EXPECT_EQ(g.encounters[0].type, g.type);
    }
    double last_tcpa = 0;
    for (size_t k = 0; k < s.vessels.size(); ++k) {
      const auto& l = g.encounters[k];
      double cpa = 0, tcpa = 0;
      const std::string got =
          check_type(kin(s.own_ship.start), kin(s.vessels[k].start), &cpa, &tcpa);
      EXPECT_EQ(got, encounter_type_name(l.type)) << "vessel " << k + 1;
      EXPECT_EQ(l.role, (got == "CR_SO" || got == "OT_en") ? "stand_on" : "give_way");
      EXPECT_LE(cpa, p.cpa_max_factor * p.d_safe_m + 0.5);
      EXPECT_NEAR(cpa, l.cpa_m, 0.5);
      EXPECT_NEAR(tcpa, l.tcpa_s, 0.1);
      EXPECT_GE(tcpa, p.tcpa_min_s - 0.1);
      EXPECT_LE(tcpa, p.overtaking_tcpa_max_s + 0.1);
      last_tcpa = std::max(last_tcpa, tcpa);
      const double ab = std::fabs(l.bearing_rad) / kDegToRad,
                   aa = std::fabs(l.aspect_rad) / kDegToRad;
      if (std::fabs(ab - 112.5) < 6 || std::fabs(aa - 112.5) < 6) ++near_stern;
      if ((std::fabs(ab - 22.5) < 6 || std::fabs(aa - 22.5) < 6)) ++near_ho;
      cpa_low += cpa < 0.1 * p.d_safe_m;
      cpa_high += cpa > 1.3 * p.d_safe_m;
      non_coop += l.behaviour != "colregs";
      EXPECT_EQ(s.vessels[k].cooperating, l.behaviour == "colregs");
    }
    EXPECT_GT(s.duration_s, last_tcpa);  // the run reaches every CPA
  }
  for (const char* t : {"HO", "CR_GW", "CR_SO", "OT_ing", "OT_en", "MS"})
    EXPECT_EQ(per_type[t], 40) << t;
  // The suite spans the rule boundaries, passing distances and behaviours.
  EXPECT_GT(near_stern, 10);
  EXPECT_GT(near_ho, 10);
  EXPECT_GT(cpa_low, 5);
  EXPECT_GT(cpa_high, 5);
  EXPECT_GT(non_coop, 20);
  // labels.json names every file and carries the contract fields.
  std::ifstream f(dir / "labels.json");
  std::stringstream ss;
  ss << f.rdbuf();
  for (const auto& g : suite)
    EXPECT_NE(ss.str().find("\"" + g.scenario.name + "\": {\"type\""), std::string::npos);
  EXPECT_NE(ss.str().find("\"expected_first_side\": \"starboard\""), std::string::npos);
  EXPECT_NE(ss.str().find("\"expected_first_side\": null"), std::string::npos);
}

TEST(Generator, DeterministicBySeedAndIndependentOfCount) {
  auto text = [](const std::vector<GeneratedScenario>& s, size_t n) {
    std::string out;
    for (size_t i = 0; i < n; ++i) out += write_scenario(s[i].scenario);
    return out;
  };
  const auto a = generate_encounters(params(24, 5));
  const auto b = generate_encounters(params(24, 5));
  const auto c = generate_encounters(params(24, 6));
  const auto d = generate_encounters(params(12, 5));
  EXPECT_EQ(text(a, 24), text(b, 24));
  EXPECT_EQ(labels_json(a), labels_json(b));
  EXPECT_NE(text(a, 24), text(c, 24));
  EXPECT_EQ(text(a, 12), text(d, 12));  // scenario k does not depend on --count
}

TEST(Generator, CpaRangeFollowsTheParameters) {
  GeneratorParams p = params(30, 3);
  p.cpa_max_factor = 0.25;
  p.d_safe_m = 300;
  for (const auto& g : generate_encounters(p))
    for (const auto& l : g.encounters) {
      EXPECT_GE(l.cpa_m, 0.0);
      EXPECT_LE(l.cpa_m, 75.0);
    }
}

TEST(Generator, RejectsBadParameters) {
  GeneratorParams p = params(3, 1);
  p.types.clear();
  EXPECT_THROW(generate_encounters(p), std::invalid_argument);
  p = params(0, 1);
  EXPECT_THROW(generate_encounters(p), std::invalid_argument);
  p = params(3, 1);
  p.own_speed_min_mps = 5, p.own_speed_max_mps = 4;
  EXPECT_THROW(generate_encounters(p), std::invalid_argument);
  p = params(3, 1);
  p.multi_min_vessels = 1;
  EXPECT_THROW(generate_encounters(p), std::invalid_argument);
}

// scenarios/generated/{dev,test,dev2} are exactly what the documented commands
// (scenarios/generated/README.md) produce.
TEST(Generator, CommittedSuitesAreTheDocumentedCommandsOutput) {
  for (auto [suite, count, seed] : {std::tuple{"dev", 120, 1001}, std::tuple{"test", 300, 2002},
                                    std::tuple{"dev2", 300, 3003}}) {
    SCOPED_TRACE(suite);
    const fs::path dir = fs::path(PELORUS_SOURCE_DIR) / "scenarios" / "generated" / suite;
    GeneratorParams gp = params(count, uint64_t(seed));
    if (std::string(suite) == "dev2")  // give-way tuning suite: --types HO,CR_GW
      gp.types = {EncounterType::kHeadOn, EncounterType::kCrossingGiveWay};
    const auto gen = generate_encounters(gp);
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(dir)) files += e.path().extension() == ".yaml";
    EXPECT_EQ(files, size_t(count));
    for (const auto& g : gen) {
      std::ifstream f(dir / (g.scenario.name + ".yaml"), std::ios::binary);
      std::stringstream ss;
      ss << f.rdbuf();
      ASSERT_EQ(ss.str(), write_scenario(g.scenario, dir.string())) << g.scenario.name;
    }
    std::ifstream f(dir / "labels.json", std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_EQ(ss.str(), labels_json(gen));
  }
}

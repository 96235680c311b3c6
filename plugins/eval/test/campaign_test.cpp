// Campaign statistics: the interval and percentile formulas against published
// values, the aggregation of per-run JSON objects by situation type, and the
// label-dependent judgements (wrong first side, stand-on broken) on synthetic
// trajectories with known answers.
#include "pelorus/eval/campaign.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "trajectories.hpp"

namespace pelorus::eval {
namespace {

TEST(CampaignStats, WilsonIntervalMatchesKnownValues) {
  // Reference values: Wilson (1927) score interval, z = 1.96 (e.g. Newcombe 1998, Table I).
  auto w = wilson_interval(0, 10);
  EXPECT_EQ(w.lo, 0.0);
  EXPECT_NEAR(w.hi, 0.2775, 1e-4);
  w = wilson_interval(5, 10);
  EXPECT_NEAR(w.lo, 0.2366, 1e-4);
  EXPECT_NEAR(w.hi, 0.7634, 1e-4);
  w = wilson_interval(10, 10);
  EXPECT_NEAR(w.lo, 0.7225, 1e-4);
  EXPECT_EQ(w.hi, 1.0);
  w = wilson_interval(0, 300);  // "0 of 300" still allows ~1.3 %
  EXPECT_NEAR(w.hi, 0.01264, 1e-5);
  w = wilson_interval(3, 300);
  EXPECT_NEAR(w.lo, 0.003407, 1e-6);
  EXPECT_NEAR(w.hi, 0.028983, 1e-6);
  EXPECT_THROW(wilson_interval(0, 0), std::invalid_argument);
}

TEST(CampaignStats, PercentilesInterpolateLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [5, 50, 100]) = 1.15, 2.5, 4.
  const std::vector<double> v = {4, 1, 3, 2};
  EXPECT_NEAR(percentile(v, 5), 1.15, 1e-12);
  EXPECT_NEAR(percentile(v, 50), 2.5, 1e-12);
  EXPECT_NEAR(percentile(v, 100), 4.0, 1e-12);
  EXPECT_NEAR(percentile(v, 0), 1.0, 1e-12);
  EXPECT_NEAR(percentile({7}, 95), 7.0, 1e-12);
  // numpy.percentile(range(1, 101), 1) = 1.99; 95 -> 95.05.
  std::vector<double> h;
  for (int i = 1; i <= 100; ++i) h.push_back(i);
  EXPECT_NEAR(percentile(h, 1), 1.99, 1e-12);
  EXPECT_NEAR(percentile(h, 95), 95.05, 1e-12);
  EXPECT_THROW(percentile({}, 50), std::invalid_argument);
}

TEST(CampaignStats, StudentTAndMeanInterval) {
  EXPECT_NEAR(student_t975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t975(4), 2.7764, 1e-4);
  EXPECT_NEAR(student_t975(31), 2.0395, 2e-4);
  EXPECT_NEAR(student_t975(60), 2.0003, 2e-4);
  EXPECT_NEAR(student_t975(120), 1.9799, 2e-4);
  EXPECT_NEAR(student_t975(1000), 1.9623, 2e-4);
  // mean 3, s = sqrt(2.5), se = s / sqrt(5), t(4) = 2.7764 -> [1.0368, 4.9632].
  auto m = mean_ci95({1, 2, 3, 4, 5});
  EXPECT_NEAR(m.mean, 3.0, 1e-12);
  EXPECT_NEAR(m.ci95.lo, 1.0368, 1e-4);
  EXPECT_NEAR(m.ci95.hi, 4.9632, 1e-4);
  m = mean_ci95({0.4});
  EXPECT_DOUBLE_EQ(m.ci95.lo, 0.4);
  EXPECT_DOUBLE_EQ(m.ci95.hi, 0.4);
}

TEST(CampaignStats, WrongFirstSide) {
  EXPECT_EQ(wrong_first_side(std::string("starboard"), "starboard"), false);
  EXPECT_EQ(wrong_first_side(std::string("starboard"), "port"), true);
  EXPECT_EQ(wrong_first_side(std::string("starboard"), "speed"), true);
  EXPECT_EQ(wrong_first_side(std::string("starboard"), "none"), false);
  EXPECT_EQ(wrong_first_side(std::string("not-port"), "speed"), false);
  EXPECT_EQ(wrong_first_side(std::string("not-port"), "port"), true);
  EXPECT_EQ(wrong_first_side(std::nullopt, "port"), std::nullopt);
}

Json run(const std::string& type, bool coll, double ratio, int switches, double score,
         std::optional<bool> wrong, std::optional<bool> so, std::optional<bool> ground = {}) {
  Json r = Json::object();
  r.set("error", Json());
  r.set("situation_type", type);
  r.set("collision", coll);
  if (ground) r.set("grounding", *ground);
  r.set("min_distance_ratio", ratio);
  r.set("decisions_switched", switches);
  r.set("colregs_score", score);
  r.set("wrong_side", wrong ? Json(*wrong) : Json());
  r.set("stand_on_broken", so ? Json(*so) : Json());
  return r;
}

TEST(CampaignStats, AggregatesOverallAndByType) {
  Json s = Json::array();
  s.push(run("unlabelled", false, 3.0, 0, 0.5, std::nullopt, false));
  s.push(run("CR_SO", false, 0.7, 2, 0.6, false, true, false));
  s.push(run("HO", false, 1.2, 4, 0.8, false, std::nullopt, false));
  s.push(run("HO", true, 0.05, 10, 0.0, true, std::nullopt, true));
  Json failed = Json::object();
  failed.set("error", "run failed (exit 2): bad graph");
  failed.set("situation_type", "CR_SO");
  s.push(failed);
  const Json c = campaign_json(s);
  ASSERT_EQ(c.members()[0].first, "runs");
  ASSERT_EQ(c.members()[1].first, "by_type");
  EXPECT_EQ(c.num_or("runs", 0), 5);
  EXPECT_EQ(c.num_or("analysed", 0), 4);
  const Json* col = c.find("collision");
  EXPECT_EQ(col->num_or("count", -1), 1);
  EXPECT_EQ(col->num_or("n", -1), 4);
  EXPECT_DOUBLE_EQ(col->num_or("rate", -1), 0.25);
  auto w = wilson_interval(1, 4);
  EXPECT_DOUBLE_EQ(col->find("ci95")->items()[0].number(), w.lo);
  EXPECT_DOUBLE_EQ(col->find("ci95")->items()[1].number(), w.hi);
  EXPECT_EQ(c.find("grounding")->num_or("n", -1), 3);  // only runs that report it
  EXPECT_EQ(c.find("grounding")->num_or("count", -1), 1);
  EXPECT_EQ(c.find("below_half_dsafe")->num_or("count", -1), 1);
  EXPECT_EQ(c.find("below_dsafe")->num_or("count", -1), 2);
  EXPECT_EQ(c.find("wrong_side")->num_or("n", -1), 3);
  EXPECT_EQ(c.find("wrong_side")->num_or("count", -1), 1);
  EXPECT_EQ(c.find("stand_on_broken")->num_or("n", -1), 2);
  EXPECT_EQ(c.find("stand_on_broken")->num_or("count", -1), 1);
  EXPECT_NEAR(c.find("min_distance_ratio")->num_or("p50", -1),
              percentile({1.2, 0.05, 0.7, 3.0}, 50), 1e-12);
  EXPECT_NEAR(c.find("min_distance_ratio")->num_or("p1", -1), percentile({1.2, 0.05, 0.7, 3.0}, 1),
              1e-12);
  EXPECT_NEAR(c.find("switches")->num_or("p95", -1), percentile({4, 10, 2, 0}, 95), 1e-12);
  EXPECT_EQ(c.find("switches")->num_or("max", -1), 10);
  EXPECT_NEAR(c.find("colregs_score")->num_or("mean", -1), 0.475, 1e-12);
  const Json* bt = c.find("by_type");
  ASSERT_TRUE(bt && bt->is_object());
  ASSERT_EQ(bt->members().size(), 3u);
  EXPECT_EQ(bt->members()[0].first, "HO");  // the generator's order, whatever the run order
  EXPECT_EQ(bt->members()[1].first, "CR_SO");
  EXPECT_EQ(bt->members().back().first, "unlabelled");
  const Json* ho = bt->find("HO");
  EXPECT_EQ(ho->num_or("runs", 0), 2);
  EXPECT_EQ(ho->find("collision")->num_or("count", -1), 1);
  EXPECT_TRUE(ho->find("stand_on_broken")->find("rate")->is_null());  // not applicable
  const Json* so = bt->find("CR_SO");
  EXPECT_EQ(so->num_or("runs", 0), 2);
  EXPECT_EQ(so->num_or("analysed", 0), 1);
  // Every contract key is there at both levels.
  for (const Json* lvl : {&c, ho})
    for (const char* k : {"collision", "grounding", "below_half_dsafe", "below_dsafe", "wrong_side",
                          "stand_on_broken", "min_distance_ratio", "switches", "colregs_score"})
      EXPECT_TRUE(lvl->find(k)) << k;
  const std::string table = campaign_table(c);
  EXPECT_NE(table.find("HO"), std::string::npos);
  EXPECT_NE(table.find("1/4 ["), std::string::npos);
  EXPECT_NE(campaign_html(c).find("<td>unlabelled</td>"), std::string::npos);
}

TEST(CampaignLabels, ReadsAndRejects) {
  namespace fs = std::filesystem;
  const fs::path d = fs::path(PELORUS_BINARY_DIR) / "test-tmp" / "campaign_labels";
  fs::create_directories(d);
  {
    std::ofstream(d / "labels.json")
        << R"({"ho_000": {"type": "HO", "roles": ["give_way"], "expected_first_side": "starboard"},
               "ot_en_001": {"type": "OT_en", "roles": ["stand_on"], "expected_first_side": null}})";
  }
  auto l = label_for_scenario((d / "ho_000.yaml").string());
  ASSERT_TRUE(l);
  EXPECT_EQ(l->type, "HO");
  EXPECT_EQ(l->expected_first_side, "starboard");
  l = label_for_scenario((d / "ot_en_001.yaml").string());
  ASSERT_TRUE(l);
  EXPECT_EQ(l->roles, std::vector<std::string>{"stand_on"});
  EXPECT_FALSE(l->expected_first_side);
  EXPECT_FALSE(label_for_scenario((d / "other.yaml").string()));
  { std::ofstream(d / "bad.json") << R"({"x": {"type": "HO", "expected_first_side": "left"}})"; }
  try {
    load_labels((d / "bad.json").string());
    FAIL() << "accepted a bad side";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("entry 'x'"), std::string::npos) << e.what();
  }
  { std::ofstream(d / "bad2.json") << R"({"x": {"type": "HO",)"; }
  EXPECT_THROW(load_labels((d / "bad2.json").string()), std::runtime_error);
}

Trajectory straight(uint32_t id, bool own, double n0, double e0, double course, double speed) {
  return test::straight_line({id, own, own ? "own" : "obs", 10, 3}, n0, e0, course, speed, 800, 1);
}

std::vector<ColavSample> manoeuvre_at(double t_man) {
  std::vector<ColavSample> v;
  for (double t = 0; t <= 800; t += 5)
    v.push_back({t, (t >= t_man && t < t_man + 30) ? 30 * kDeg : 0.0, 1.0, true, 0});
  return v;
}

// Own ship north at 5 m/s; obstacle 1 crosses from port (east-bound) on a
// collision course at t = 600 s: range sqrt(2) (3000 - 5 t), 2500 m at 246 s,
// 1100 m at 444 s. Obstacle 2 (optional) head-on from the north: 2500 m at 350 s.
TEST(CampaignStandOn, ManoeuvreBeforeTheRule17PointBreaksStandOn) {
  const Trajectory own = straight(0, true, 0, 0, 0, 5);
  const Trajectory cross = straight(1, false, 3000, -3000, 90 * kDeg, 5);
  const Trajectory ho = straight(2, false, 6000, 0, 180 * kDeg, 5);
  MetricParams p;
  auto judge = [&](const std::vector<Trajectory>& v, double t_man,
                   const std::optional<ScenarioLabel>& label) {
    const auto cmds = manoeuvre_at(t_man);
    const RunMetrics m = compute_metrics(v, cmds, {}, {}, p);
    return stand_on_broken(v, cmds, m, own_roles(m, label), p);
  };
  // Unlabelled: the role comes from the metrics' situation (crossing stand-on).
  auto r = judge({own, cross}, 300, std::nullopt);
  EXPECT_TRUE(r.applicable);
  EXPECT_TRUE(r.broken);
  EXPECT_EQ(r.obstacle, 1u);
  EXPECT_NEAR(r.t_s, 300, 1e-9);
  EXPECT_NEAR(r.range_m, std::sqrt(2.0) * 1500, 1.0);
  // Acting inside the Rule 17 point is allowed.
  r = judge({own, cross}, 460, std::nullopt);
  EXPECT_TRUE(r.applicable);
  EXPECT_FALSE(r.broken);
  // Before the encounter began (outside r_detect) is not a stand-on breach either.
  r = judge({own, cross}, 100, std::nullopt);
  EXPECT_FALSE(r.broken);
  // Giving way to the head-on vessel (detected at 350 s) excuses the manoeuvre ...
  ScenarioLabel lab;
  lab.type = "MS";
  lab.roles = {"stand_on", "give_way"};
  r = judge({own, cross, ho}, 400, lab);
  EXPECT_TRUE(r.applicable);
  EXPECT_FALSE(r.broken);
  // ... but not before that encounter began.
  r = judge({own, cross, ho}, 300, lab);
  EXPECT_TRUE(r.broken);
  // The label decides the role: as give-way there is no stand-on duty.
  lab.roles = {"give_way"};
  r = judge({own, cross}, 300, lab);
  EXPECT_FALSE(r.applicable);
  EXPECT_FALSE(r.broken);
}

}  // namespace
}  // namespace pelorus::eval

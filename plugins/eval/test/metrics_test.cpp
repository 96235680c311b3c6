// Metrics on synthetic trajectories whose answers are known in closed form.
#include "pelorus/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "trajectories.hpp"

namespace pelorus::eval {
namespace {

using test::at;

// Straight-line vessel sampled every dt from t=0 to t_end.
Trajectory straight(uint32_t id, bool own, double n0, double e0, double course, double speed,
                    double t_end, double dt = 0.5, double length = 20, double width = 6) {
  return test::straight_line({id, own, own ? "own" : "obs" + std::to_string(id), length, width}, n0,
                             e0, course, speed, t_end, dt);
}

// Own ship sailing north at `speed`, turning by `turn` (signed, + = starboard)
// at rate 3 deg/s starting at t_turn, then holding the new course.
Trajectory turning_own(double speed, double t_turn, double turn, double t_end, double dt = 0.5) {
  Trajectory tr;
  tr.info = {0, true, "own", 20, 6};
  double n = 0, e = 0, chi = 0;
  const double rate = 3 * kDeg;
  for (double t = 0; t <= t_end + 1e-9; t += dt) {
    tr.t_s.push_back(t);
    tr.states.push_back(at(n, e, chi, speed));
    if (t >= t_turn) {
      double target = turn;
      double step = std::copysign(std::min(rate * dt, std::fabs(target - chi)), target - chi);
      chi += step;
    }
    n += speed * std::cos(chi) * dt;
    e += speed * std::sin(chi) * dt;
  }
  return tr;
}

std::vector<ColavSample> offsets(const std::vector<std::pair<double, double>>& t_off,
                                 double factor = 1.0) {
  std::vector<ColavSample> v;
  for (auto [t, o] : t_off) v.push_back({t, o, factor, true, 0});
  return v;
}

TEST(eval_geometry, WrapAndRelativeBearings) {
  EXPECT_NEAR(wrap_pi(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_pi(-3 * kPi / 2), kPi / 2, 1e-12);
  // Obstacle due east of a north-going own ship is on the starboard beam:
  // beta = +90 deg (clockwise positive). The own ship is then due west of the
  // obstacle; for an obstacle heading south that is on its starboard beam too.
  auto g = relative_geometry(at(0, 0, 0, 5), at(0, 1000, kPi, 5));
  EXPECT_NEAR(g.range_m, 1000, 1e-9);
  EXPECT_NEAR(g.beta_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(g.alpha_rad, kPi / 2, 1e-12);
}

TEST(eval_geometry, Classification) {
  MetricParams p;
  VesselState own = at(0, 0, 0, 10);
  EXPECT_EQ(classify(own, at(5000, 0, kPi, 10), p), Situation::kHeadOn);
  // From starboard heading west: own ship gives way.
  EXPECT_EQ(classify(own, at(3000, 3000, -kPi / 2, 10), p), Situation::kCrossingGiveWay);
  // From port heading east: own ship stands on.
  EXPECT_EQ(classify(own, at(3000, -3000, kPi / 2, 10), p), Situation::kCrossingStandOn);
  EXPECT_EQ(classify(own, at(1000, 0, 0, 4), p), Situation::kOvertaking);
  EXPECT_EQ(classify(own, at(-1000, 0, 0, 15), p), Situation::kOvertaken);
  // Opening range: not an encounter.
  EXPECT_EQ(classify(own, at(-1000, 0, kPi, 10), p), Situation::kNone);
}

TEST(eval_collision, OrientedRectanglesVersusCircle) {
  VesselState a = at(0, 0, 0, 0);
  // Side by side, 8 m apart centre to centre, 10 m wide each: the hulls touch.
  EXPECT_TRUE(hulls_overlap(a, 40, 10, at(0, 8, 0, 0), 40, 10));
  // 12 m apart, parallel: clear, although the circle test (40 m) would say contact.
  EXPECT_FALSE(hulls_overlap(a, 40, 10, at(0, 12, 0, 0), 40, 10));
  // Same centre distance but the second hull lies east-west: its bow reaches over.
  EXPECT_TRUE(hulls_overlap(a, 40, 10, at(0, 12, kPi / 2, 0), 40, 10));
  // Diagonal corner case: rotated 45 deg, centres 30 m apart along the diagonal.
  EXPECT_FALSE(
      hulls_overlap(a, 20, 20, at(30 / std::sqrt(2.0), 30 / std::sqrt(2.0), 0, 0), 20, 20));
  EXPECT_TRUE(hulls_overlap(a, 20, 20, at(19 / std::sqrt(2.0), 19 / std::sqrt(2.0), 0, 0), 20, 20));
}

TEST(eval_metrics, HeadOnThroughEachOtherIsCollision) {
  std::vector<Trajectory> v = {straight(0, true, 0, 0, 0, 10, 200),
                               straight(1, false, 3000, 0, kPi, 10, 200)};
  MetricParams p;
  auto m = compute_metrics(v, {}, {}, {}, p);
  EXPECT_TRUE(m.collision);
  EXPECT_TRUE(m.collision_circle);
  EXPECT_LT(m.min_distance_m, 10.0);
  EXPECT_EQ(m.manoeuvre.side, "none");
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_EQ(m.obstacles[0].situation, Situation::kHeadOn);
  // No manoeuvre at all: full delay penalty and a zero safety score.
  EXPECT_DOUBLE_EQ(m.obstacles[0].p_delay, 1.0);
  ASSERT_TRUE(m.colregs_score.has_value());
  EXPECT_DOUBLE_EQ(*m.colregs_score, 0.0);
}

TEST(eval_metrics, CpaOfCrossingMatchesClosedForm) {
  // Relative position (1000, 1500), relative velocity (-10, -10):
  // t_cpa = 125 s, d_cpa = |(-250, 250)| = 353.55 m.
  std::vector<Trajectory> v = {straight(0, true, 0, 0, 0, 10, 300),
                               straight(1, false, 1000, 1500, -kPi / 2, 10, 300)};
  MetricParams p;
  auto m = compute_metrics(v, {}, {}, {}, p);
  EXPECT_FALSE(m.collision);
  EXPECT_FALSE(m.collision_circle);
  EXPECT_NEAR(m.min_distance_m, 250 * std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(m.min_distance_time_s, 125.0, 1e-9);
  EXPECT_NEAR(m.min_distance_ratio, 250 * std::sqrt(2.0) / 185.2, 1e-6);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_EQ(m.obstacles[0].situation, Situation::kCrossingGiveWay);
  // No manoeuvre at all: full delay penalty.
  ASSERT_TRUE(m.obstacles[0].s15.has_value());
  EXPECT_DOUBLE_EQ(*m.obstacles[0].s15, 0.0);
}

// Rule 15's ahead penalty: crossing the give-way vessel's bow costs 0.5,
// passing astern costs nothing. (The own ship sails straight; an early
// command makes the delay small, and the not-apparent penalty is switched off
// so only the ahead term differs.)
TEST(eval_metrics, CrossingAheadVersusAstern) {
  MetricParams p;
  p.r_max_na = 0;
  auto cmds = offsets({{0, 0}, {1, 20 * kDeg}});
  auto ahead = compute_metrics(
      {straight(0, true, 0, 0, 0, 10, 300), straight(1, false, 1000, 1500, -kPi / 2, 10, 300)},
      cmds, {}, {}, p);
  auto astern = compute_metrics(
      {straight(0, true, 0, 0, 0, 10, 300), straight(1, false, 1000, 500, -kPi / 2, 10, 300)}, cmds,
      {}, {}, p);
  const auto& a = ahead.obstacles.at(0);
  const auto& b = astern.obstacles.at(0);
  EXPECT_EQ(a.situation, Situation::kCrossingGiveWay);
  EXPECT_EQ(b.situation, Situation::kCrossingGiveWay);
  EXPECT_NEAR(a.alpha_cpa_rad, 45 * kDeg, 1e-6);    // own ship on its starboard bow
  EXPECT_NEAR(b.alpha_cpa_rad, -135 * kDeg, 1e-6);  // own ship on its port quarter
  ASSERT_TRUE(a.s15 && a.s16 && b.s15 && b.s16);
  EXPECT_GT(*a.s16, 0.9);
  EXPECT_NEAR(*a.s15, *a.s16 - 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(*b.s15, *b.s16);
}

// A vessel that comes into range while the own ship is already turning for
// another one is classified from the geometry before the turn.
TEST(eval_metrics, ClassifiedBeforeAnOngoingManoeuvre) {
  MetricParams p;
  p.r_detect_m = 3000;
  // Head-on vessel 4 km ahead; the own ship starts a 90 deg starboard turn
  // at t=10 (for some other reason) and the head-on vessel enters r_detect at
  // t=50, when the own ship already heads east.
  auto own = turning_own(10, 10, 90 * kDeg, 300);
  auto obs = straight(1, false, 4000, 0, kPi, 10, 300);
  auto m = compute_metrics({own, obs}, offsets({{0, 0}, {5, 0}, {10, 90 * kDeg}}), {}, {}, p);
  ASSERT_EQ(m.obstacles.size(), 1u);
  EXPECT_GT(m.obstacles[0].t_detect_s, 40);
  EXPECT_DOUBLE_EQ(m.obstacles[0].t_classified_s, 5);
  EXPECT_EQ(m.obstacles[0].situation, Situation::kHeadOn);
}

TEST(eval_metrics, FirstManoeuvreSideAndSignConvention) {
  MetricParams p;
  // 10 deg is below the 15 deg threshold; 20 deg starboard (positive) at t=20.
  auto f =
      first_manoeuvre(offsets({{0, 0}, {10, 10 * kDeg}, {20, 20 * kDeg}, {30, -40 * kDeg}}), p);
  EXPECT_TRUE(f.found);
  EXPECT_EQ(f.side, "starboard");
  EXPECT_DOUBLE_EQ(f.t_s, 20);
  f = first_manoeuvre(offsets({{0, 0}, {5, -15 * kDeg}}), p);
  EXPECT_EQ(f.side, "port");
  EXPECT_DOUBLE_EQ(f.t_s, 5);
  // A speed reduction with a small course offset is a speed manoeuvre.
  f = first_manoeuvre(offsets({{0, 5 * kDeg}}, 0.5), p);
  EXPECT_EQ(f.side, "speed");
  f = first_manoeuvre(offsets({{0, 0}, {1, 14 * kDeg}}), p);
  EXPECT_FALSE(f.found);
  EXPECT_EQ(f.side, "none");
}

TEST(eval_metrics, ChatteringCount) {
  MetricParams p;
  auto s = count_switching(
      offsets({{0, 0}, {1, 0.5}, {2, 0.5}, {3, -0.5}, {4, 0.5}, {5, 0.5}, {6, 0}}), p);
  EXPECT_EQ(s.decisions_switched, 4);  // 0->.5, .5->-.5, -.5->.5, .5->0
  EXPECT_EQ(s.side_reversals, 2);      // S->P, P->S (returning to 0 is no reversal)
  auto steady = count_switching(offsets({{0, 0.3}, {1, 0.3}, {2, 0.3}}), p);
  EXPECT_EQ(steady.decisions_switched, 0);
  EXPECT_EQ(steady.side_reversals, 0);
}

TEST(eval_metrics, RangeScorePieces) {
  MetricParams p;
  EXPECT_DOUBLE_EQ(range_score(200, 185.2, 92.6, 20, p), 1.0);
  EXPECT_NEAR(range_score(138.9, 185.2, 92.6, 20, p), 1 - 0.3 * 0.5, 1e-9);
  EXPECT_NEAR(range_score(56.3, 185.2, 92.6, 20, p), 1 - 0.3 - 0.5 * 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(range_score(10, 185.2, 92.6, 20, p), 0.0);
}

// Head-on at 10 m/s each, 6 km apart: the own ship turns 35 deg at t=60 s
// to starboard or to port. The starboard turn must score better on rule 14,
// and both must count as clear manoeuvres at the same range.
TEST(eval_metrics, HeadOnStarboardBeatsPort) {
  MetricParams p;
  p.r_detect_m = 5000;
  auto obs = straight(1, false, 6000, 0, kPi, 10, 600);
  auto run = [&](double turn) {
    std::vector<Trajectory> v = {turning_own(10, 60, turn, 600), obs};
    auto cmds = offsets({{0, 0}, {60, turn}, {400, 0}});
    return compute_metrics(v, cmds, {}, {}, p);
  };
  auto sb = run(35 * kDeg);
  auto port = run(-35 * kDeg);
  EXPECT_EQ(sb.manoeuvre.side, "starboard");
  EXPECT_EQ(port.manoeuvre.side, "port");
  ASSERT_TRUE(sb.range_at_manoeuvre_m && port.range_at_manoeuvre_m);
  EXPECT_NEAR(*sb.range_at_manoeuvre_m, 6000 - 20 * 60, 1e-6);
  EXPECT_TRUE(sb.manoeuvre_clear.value_or(false));
  ASSERT_TRUE(sb.rule14 && port.rule14);
  EXPECT_GT(*sb.rule14, *port.rule14 + 0.3);
  EXPECT_FALSE(sb.collision);
  EXPECT_GT(sb.min_distance_m, p.d_safe_m);
  // The starboard turn ends port-to-port: obstacle on our port side at CPA.
  EXPECT_LT(sb.obstacles[0].beta_cpa_rad, 0);
  EXPECT_EQ(sb.switching.decisions_switched, 2);
}

TEST(eval_metrics, SmallCourseChangeIsNotClear) {
  MetricParams p;
  auto obs = straight(1, false, 6000, 0, kPi, 10, 600);
  std::vector<Trajectory> v = {turning_own(10, 60, 16 * kDeg, 600), obs};
  auto m = compute_metrics(v, offsets({{0, 0}, {60, 16 * kDeg}}), {}, {}, p);
  EXPECT_EQ(m.manoeuvre.side, "starboard");
  ASSERT_TRUE(m.manoeuvre_clear.has_value());
  EXPECT_FALSE(*m.manoeuvre_clear);
  EXPECT_NEAR(*m.manoeuvre_course_change_rad, 16 * kDeg, 1e-6);
}

TEST(eval_metrics, PathDeviationAndTimeLost) {
  MetricParams p;
  // Own ship sails 30 deg off a north-going path at u_d = 10 m/s for 100 s:
  // progress along the path is 10 cos 30, so (1 - cos 30) * 100 s are lost.
  Trajectory own;
  own.info = {0, true, "own", 20, 6};
  std::vector<GuidanceSample> g;
  for (int i = 0; i <= 100; ++i) {
    double t = i;
    own.t_s.push_back(t);
    own.states.push_back(
        at(10 * std::cos(30 * kDeg) * t, 10 * std::sin(30 * kDeg) * t, 30 * kDeg, 10));
    g.push_back({t, 0.0, 10.0, 5.0 * t, 0, false});
  }
  PathInfo path;
  path.leg_course_rad = {0.0};
  auto m = compute_metrics({own}, {}, g, path, p);
  EXPECT_NEAR(m.path_deviation_m, 500, 1e-9);
  ASSERT_TRUE(m.time_lost_s.has_value());
  EXPECT_NEAR(*m.time_lost_s, (1 - std::cos(30 * kDeg)) * 100, 1e-6);
}

TEST(eval_metrics, RunJsonHasSchemaKeys) {
  MetricParams p;
  std::vector<Trajectory> v = {straight(0, true, 0, 0, 0, 10, 100),
                               straight(1, false, 1000, 1500, -kPi / 2, 10, 100)};
  auto m = compute_metrics(v, offsets({{0, 0}, {10, 0.5}}), {}, {}, p);
  RunIdentity id{"x_s1", "/abs/x.yaml", "configs/default.yaml", 1, 0, "runs/x_s1.mcap", ""};
  Json j = run_json(id, &m);
  for (const auto& k : run_json_required_keys()) EXPECT_NE(j.find(k), nullptr) << k;
  EXPECT_TRUE(j.find("collision")->is_bool());
  EXPECT_EQ(j.find("first_manoeuvre_side")->str(), "starboard");
  // A failed run keeps the schema.
  id.error = "recording missing";
  Json f = run_json(id, nullptr);
  for (const auto& k : run_json_required_keys()) EXPECT_NE(f.find(k), nullptr) << k;
  // And the JSON round-trips through the parser.
  Json back = Json::parse(j.dump(2));
  EXPECT_EQ(back.find("seed")->number(), 1);
  EXPECT_NEAR(back.find("min_distance_m")->number(), m.min_distance_m, 1e-6);
}

}  // namespace
}  // namespace pelorus::eval

namespace pelorus::eval {
namespace {

TEST(eval_tracking, AssociationCoverageFalseTracksAndSwitches) {
  MetricParams p;
  std::vector<Trajectory> v = {straight(0, true, 0, 0, 0, 0, 100, 1.0),
                               straight(1, false, 1000, 0, kPi / 2, 5, 100, 1.0)};
  std::vector<TrackPoint> tracks;
  for (int i = 0; i <= 100; i += 2) {
    double t = i;
    // Track 5 follows the obstacle 30 m north of it until t=50, then track 6
    // takes over (an id switch); no track at all in scans 90..100.
    if (i < 90) tracks.push_back({t, uint64_t(i < 50 ? 5 : 6), 1, 1030, 5 * t});
    // Track 9 is confirmed far from anything: a false track.
    tracks.push_back({t, 9, 1, -3000, 0});
    // Preliminary tracks are ignored.
    tracks.push_back({t, 11, 0, 1000, 5 * t});
  }
  auto m = tracking_metrics(v, tracks, p);
  EXPECT_TRUE(m.present);
  EXPECT_EQ(m.scans, 51);
  EXPECT_EQ(m.confirmed_tracks, 3);
  EXPECT_EQ(m.false_tracks, 1);
  EXPECT_EQ(m.id_switches, 1);
  EXPECT_NEAR(m.position_rmse_m, 30, 1e-9);
  EXPECT_NEAR(m.coverage, 45.0 / 51.0, 1e-12);
  EXPECT_FALSE(tracking_metrics(v, {}, p).present);
  // A tracker that published 40 empty scans: figures present, nothing false.
  auto quiet = tracking_metrics(v, {}, p, 40);
  EXPECT_TRUE(quiet.present);
  EXPECT_EQ(quiet.scans, 40);
  EXPECT_EQ(quiet.false_tracks, 0);
  EXPECT_EQ(quiet.confirmed_tracks, 0);
}

}  // namespace
}  // namespace pelorus::eval

namespace pelorus::eval {
namespace {

// Rule 17: a stand-on vessel must keep its course, but not when it is at the
// same time giving way to another vessel (head-on here).
TEST(eval_metrics, StandOnCourseChangeExcusedWhileGivingWay) {
  MetricParams p;
  p.r_detect_m = 5000;
  auto own = turning_own(10, 60, 35 * kDeg, 700);
  auto crossing_from_port = straight(2, false, 3000, -3000, kPi / 2, 10, 700);
  auto head_on = straight(1, false, 6000, 0, kPi, 10, 700);
  auto cmds = offsets({{0, 0}, {60, 35 * kDeg}});
  auto alone = compute_metrics({own, crossing_from_port}, cmds, {}, {}, p);
  auto both = compute_metrics({own, head_on, crossing_from_port}, cmds, {}, {}, p);
  const ObstacleResult* b_alone = nullptr;
  const ObstacleResult* b_both = nullptr;
  for (const auto& r : alone.obstacles)
    if (r.id == 2) b_alone = &r;
  for (const auto& r : both.obstacles)
    if (r.id == 2) b_both = &r;
  ASSERT_TRUE(b_alone && b_both);
  EXPECT_EQ(b_alone->situation, Situation::kCrossingStandOn);
  EXPECT_EQ(b_both->situation, Situation::kCrossingStandOn);
  ASSERT_TRUE(b_alone->s17 && b_both->s17);
  EXPECT_LT(*b_alone->s17, 0.1);  // a 35 deg turn at 3.4 km: not standing on
  EXPECT_GT(*b_both->s17, 0.9);   // the same turn, required by rule 14
}

// Groundings: a square island 100 m x 100 m centred at (500, 0); own ship 20 m x 6 m.
TEST(eval_Land, HullToPolygonDistanceAndContact) {
  const std::vector<std::array<double, 2>> island = {{450, -50}, {450, 50}, {550, 50}, {550, -50}};
  // Heading north, bow 10 m ahead of the centre: 30 m of water between bow and shore.
  EXPECT_NEAR(hull_to_polygon_distance(at(410, 0, 0, 5), 20, 6, island), 30.0, 1e-9);
  // Broadside (heading east), the hull's side is 3 m from its centre.
  EXPECT_NEAR(hull_to_polygon_distance(at(440, 0, kPi / 2, 5), 20, 6, island), 7.0, 1e-9);
  // Bow just inside the shore: contact although the centre is in the water.
  EXPECT_EQ(hull_to_polygon_distance(at(441, 0, 0, 5), 20, 6, island), 0.0);
  // A pier tip poking into the side of a long hull (no hull corner on land): contact.
  const std::vector<std::array<double, 2>> pier = {{500, 40}, {520, 100}, {480, 100}};
  EXPECT_EQ(hull_to_polygon_distance(at(500, 42, 0, 5), 60, 6, pier), 0.0);
  EXPECT_NEAR(hull_to_polygon_distance(at(500, 36, 0, 5), 60, 6, pier), 1.0, 1e-9);
  // Bow-starboard corner (450, -53) to the island corner (450, -50).
  EXPECT_NEAR(hull_to_polygon_distance(at(440, -56, 0, 5), 20, 6, island), 3.0, 1e-9);
}

TEST(eval_Land, GroundingIsDetectedAtTheFirstContact) {
  std::vector<LandPolygon> land = {{"island", {{450, -50}, {450, 50}, {550, 50}, {550, -50}}}};
  // Straight at the island at 5 m/s: the bow (10 m ahead) touches the shore at n = 440, t = 88 s.
  const Trajectory into = straight(0, true, 0, 0, 0, 5, 120, 0.5);
  const LandMetrics g = land_metrics(into, land);
  EXPECT_TRUE(g.present);
  EXPECT_TRUE(g.grounding);
  ASSERT_TRUE(g.grounding_time_s.has_value());
  EXPECT_NEAR(*g.grounding_time_s, 88.0, 0.5 + 1e-9);
  EXPECT_EQ(g.grounding_area, "island");
  EXPECT_EQ(g.min_distance_m, 0.0);
  // Passing 80 m east of the island's east shore: no grounding, closest approach = 80 - 3 m.
  const Trajectory past = straight(0, true, 0, 130, 0, 5, 200, 0.5);
  const LandMetrics p = land_metrics(past, land);
  EXPECT_FALSE(p.grounding);
  EXPECT_FALSE(p.grounding_time_s.has_value());
  EXPECT_NEAR(p.min_distance_m, 77.0, 1e-9);
  EXPECT_GE(p.min_distance_time_s, 88.0);
  EXPECT_LE(p.min_distance_time_s, 112.0);
  // No land: the metric is absent, never a grounding.
  EXPECT_FALSE(land_metrics(into, {}).present);
  EXPECT_FALSE(land_metrics(into, {}).grounding);
}

TEST(eval_Land, RunJsonCarriesGroundingFields) {
  RunMetrics m;
  m.land.present = true;
  m.land.grounding = true;
  m.land.min_distance_m = 0;
  m.land.grounding_time_s = 12.5;
  m.land.grounding_area = "Munkholmen";
  Json j = metrics_json(m);
  ASSERT_NE(j.find("grounding"), nullptr);
  EXPECT_TRUE(j.find("grounding")->boolean());
  EXPECT_EQ(j.find("min_distance_to_land_m")->number(), 0.0);
  EXPECT_EQ(j.find("grounding_area")->str(), "Munkholmen");
  RunMetrics none;
  Json k = metrics_json(none);
  EXPECT_FALSE(k.find("grounding")->boolean());
  EXPECT_TRUE(k.find("min_distance_to_land_m")->is_null());
}

}  // namespace
}  // namespace pelorus::eval

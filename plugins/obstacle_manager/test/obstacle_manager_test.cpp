// Tests of the obstacle manager core: eq. (4), drop rules, KF behaviour and
// rejection of bad data. Frame NED; none of these tests depend on a side.
#include "pelorus/obstacle_manager/obstacle_manager.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pelorus::obstacle_manager {
namespace {

constexpr int64_t kS = 1000000000LL;

struct Log {
  std::vector<std::string> lines;
  Logger fn() {
    return [this](Severity, const std::string& s) { lines.push_back(s); };
  }
  bool contains(const std::string& needle) const {
    for (auto& l : lines)
      if (l.find(needle) != std::string::npos) return true;
    return false;
  }
};

Measurement meas(uint64_t id, double t_s, double n, double e, double vn, double ve,
                 double first_s = 0, bool term = false) {
  Measurement m;
  m.id = id;
  m.north_m = n;
  m.east_m = e;
  m.v_north_mps = vn;
  m.v_east_mps = ve;
  m.stamp_ns = int64_t(t_s * kS);
  m.first_stamp_ns = int64_t(first_s * kS);
  m.terminated = term;
  return m;
}

// Feeds a vessel moving north at 3 m/s from t0 to t1 (1 s scans).
void feed_straight(ObstacleManager& om, uint64_t id, double t0, double t1, double first = -1) {
  for (double t = t0; t <= t1 + 1e-9; t += 1.0) {
    om.update(Source::kTrack, int64_t(t * kS),
              {meas(id, t, 1000 + 3 * t, 500, 3, 0, first < 0 ? t0 : first)}, true);
  }
}

TEST(obstacle_manager_loss_factor, MatchesEquation4ByHand) {
  EXPECT_DOUBLE_EQ(loss_factor(0.0, 5.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(loss_factor(4.99, 5.0, 1.0), 1.0);  // eq. (4) only for t_lost >= T_s
  EXPECT_DOUBLE_EQ(loss_factor(5.0, 5.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(loss_factor(10.0, 5.0, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(loss_factor(10.0, 5.0, 2.0), 0.05);  // 5 / 100
  EXPECT_NEAR(loss_factor(12.0, 5.0, 1.5), 5.0 / std::pow(12.0, 1.5), 1e-15);
}

TEST(obstacle_manager_speed_course, PropagatesVelocityCovariance) {
  double u, c, su, sc;
  // Moving east at 4 m/s with sigma 0.2 m/s per axis: sigma_u = 0.2, sigma_chi = 0.2/4.
  speed_course(0.0, 4.0, 0.04, 0.0, 0.04, &u, &c, &su, &sc);
  EXPECT_DOUBLE_EQ(u, 4.0);
  EXPECT_NEAR(c, M_PI / 2, 1e-15);
  EXPECT_NEAR(su, 0.2, 1e-12);
  EXPECT_NEAR(sc, 0.05, 1e-12);
  speed_course(0.0, 0.0, 0.04, 0.0, 0.04, &u, &c, &su, &sc);
  EXPECT_NEAR(sc, M_PI, 1e-12);
}

TEST(obstacle_manager_filter, FollowsTrackCloselyAndReportsSigmas) {
  ObstacleManager om({});
  feed_straight(om, 7, 0, 60);
  auto obs = om.obstacles(60 * kS);
  ASSERT_EQ(obs.size(), 1u);
  EXPECT_EQ(obs[0].id, 7u);
  EXPECT_NEAR(obs[0].north_m, 1180, 1.0);
  EXPECT_NEAR(obs[0].east_m, 500, 1.0);
  EXPECT_NEAR(obs[0].speed_mps, 3.0, 0.01);
  EXPECT_NEAR(obs[0].course_rad, 0.0, 0.01);
  EXPECT_GT(obs[0].sigma_speed_mps, 0.0);
  EXPECT_LT(obs[0].sigma_speed_mps, 0.5);
  EXPECT_GT(obs[0].sigma_course_rad, 0.0);
  EXPECT_NEAR(obs[0].age_s, 60, 1e-9);
  EXPECT_FALSE(obs[0].lost);
  EXPECT_DOUBLE_EQ(obs[0].loss_factor, 1.0);
  EXPECT_DOUBLE_EQ(obs[0].length_m, Config{}.default_length_m);
}

TEST(obstacle_manager_filter, SmoothsNoisyMeasurements) {
  // Deliberately high R: a 30 m position outlier moves the estimate far less than 30 m.
  ObstacleManager om({});
  feed_straight(om, 1, 0, 30);
  om.update(Source::kTrack, 31 * kS, {meas(1, 31, 1000 + 93 + 30, 500, 3, 0, 0)}, true);
  auto o = om.obstacles(31 * kS)[0];
  EXPECT_LT(std::abs(o.north_m - (1000 + 93)), 15.0);
  EXPECT_GT(std::abs(o.north_m - (1000 + 93)), 0.5);
}

TEST(obstacle_manager_lifecycle, ShortTerminatedTrackDroppedAtOnce) {
  Log log;
  ObstacleManager om({}, log.fn());
  feed_straight(om, 3, 0, 10);  // alive 10 s < t_min_track 15 s
  om.update(Source::kTrack, 11 * kS, {meas(3, 11, 1033, 500, 3, 0, 0, true)}, true);
  EXPECT_TRUE(om.obstacles(11 * kS).empty());
  EXPECT_TRUE(log.contains("t_min_track"));
}

TEST(obstacle_manager_lifecycle, LongTerminatedTrackKeptWithLossFactorThenDropped) {
  ObstacleManager om({});
  feed_straight(om, 4, 0, 40);
  om.update(Source::kTrack, 41 * kS, {meas(4, 41, 1123, 500, 3, 0, 0, true)}, true);
  auto o = om.obstacles(44 * kS);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(o[0].lost);
  EXPECT_NEAR(o[0].time_lost_s, 3.0, 1e-9);
  EXPECT_DOUBLE_EQ(o[0].loss_factor, 1.0);  // t_lost < T_s
  // Open-loop prediction keeps moving the obstacle at its estimated velocity.
  EXPECT_NEAR(o[0].north_m, 1123 + 9, 2.0);
  o = om.obstacles(51 * kS);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].loss_factor, 5.0 / 10.0, 1e-9);
  EXPECT_NEAR(o[0].time_lost_s, 10.0, 1e-9);
  // Covariance grows while lost.
  auto o2 = om.obstacles(55 * kS);
  EXPECT_GT(o2[0].cov[0], o[0].cov[0]);
  ASSERT_EQ(om.obstacles(57 * kS).size(), 1u);  // t_lost 16 s: kept (default t_lost_max 60 s)
  // Kept through 60 s of loss (long enough to finish an avoidance), with the position
  // sigma still below max_position_sigma_m, then dropped.
  o = om.obstacles(99 * kS);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(o[0].lost);
  EXPECT_GE(o[0].time_lost_s, 58.0);
  EXPECT_NEAR(o[0].loss_factor, 5.0 / o[0].time_lost_s, 1e-9);
  EXPECT_LT(std::sqrt(std::max(o[0].cov[0], o[0].cov[5])), Config{}.max_position_sigma_m);
  EXPECT_TRUE(om.obstacles(103 * kS).empty());  // t_lost > t_lost_max 60 s
}

TEST(obstacle_manager_lifecycle, ShorterLossLimitStillHonoured) {
  Config c;
  c.t_lost_max_s = 15;
  ObstacleManager om(c);
  feed_straight(om, 4, 0, 40);
  om.update(Source::kTrack, 41 * kS, {meas(4, 41, 1123, 500, 3, 0, 0, true)}, true);
  EXPECT_EQ(om.obstacles(55 * kS).size(), 1u);  // t_lost 14 s: kept
  EXPECT_TRUE(om.obstacles(57 * kS).empty());   // 16 s: dropped
}

TEST(obstacle_manager_lifecycle, CovarianceThresholdDropsLostObstacleEarly) {
  Config c;
  c.t_lost_max_s = 1000;
  c.max_position_sigma_m = 12;  // just above the steady-state sigma
  ObstacleManager om(c);
  feed_straight(om, 4, 0, 40);
  om.update(Source::kTrack, 41 * kS, {meas(4, 41, 1123, 500, 3, 0, 0, true)}, true);
  ASSERT_EQ(om.obstacles(41 * kS).size(), 1u);
  EXPECT_TRUE(om.obstacles(200 * kS).empty());
}

TEST(obstacle_manager_lifecycle, MissingFromCompleteScanMeansLost) {
  ObstacleManager om({});
  feed_straight(om, 5, 0, 30);
  feed_straight(om, 6, 0, 30);
  om.update(Source::kTrack, 31 * kS, {meas(6, 31, 1093, 500, 3, 0, 0)}, true);
  auto o = om.obstacles(31 * kS);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].id, 5u);
  EXPECT_TRUE(o[0].lost);
  EXPECT_FALSE(o[1].lost);
}

TEST(obstacle_manager_lifecycle, AgeCountsFromTrackStart) {
  ObstacleManager om({});
  feed_straight(om, 8, 20, 30, /*first=*/5);
  EXPECT_NEAR(om.obstacles(30 * kS)[0].age_s, 25.0, 1e-9);
}

TEST(obstacle_manager_lifecycle, OutputSortedByIdWhateverTheArrivalOrder) {
  ObstacleManager om({});
  om.update(Source::kTrack, 0,
            {meas(9, 0, 0, 0, 1, 0), meas(2, 0, 10, 0, 1, 0), meas(5, 0, 20, 0, 1, 0)}, true);
  auto o = om.obstacles(0);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].id, 2u);
  EXPECT_EQ(o[1].id, 5u);
  EXPECT_EQ(o[2].id, 9u);
}

TEST(obstacle_manager_bad_data, NaNMeasurementRejectedWithReason) {
  Log log;
  ObstacleManager om({}, log.fn());
  feed_straight(om, 1, 0, 10);
  om.update(Source::kTrack, 11 * kS, {meas(1, 11, NAN, 500, 3, 0, 0)}, true);
  auto o = om.obstacles(11 * kS);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_TRUE(std::isfinite(o[0].north_m));
  EXPECT_FALSE(o[0].lost);
  EXPECT_TRUE(log.contains("non-finite"));
}

TEST(obstacle_manager_bad_data, ImpossibleSpeedRejected) {
  Log log;
  ObstacleManager om({}, log.fn());
  om.update(Source::kTrack, 0, {meas(1, 0, 0, 0, 500, 0)}, true);
  EXPECT_TRUE(om.obstacles(0).empty());
  EXPECT_TRUE(log.contains("max_speed_mps"));
}

TEST(obstacle_manager_bad_data, NegativeLengthSanitisedToDefault) {
  Log log;
  ObstacleManager om({}, log.fn());
  auto m = meas(1, 0, 0, 0, 1, 0);
  m.length_m = -4;
  om.update(Source::kTrack, 0, {m}, true);
  EXPECT_DOUBLE_EQ(om.obstacles(0)[0].length_m, Config{}.default_length_m);
  EXPECT_TRUE(log.contains("length"));
  m.length_m = 14;
  om.update(Source::kTrack, kS, {m}, true);
  EXPECT_DOUBLE_EQ(om.obstacles(kS)[0].length_m, 14.0);
}

TEST(obstacle_manager_bad_data, ReusedIdJumpRestartsObstacle) {
  Log log;
  ObstacleManager om({}, log.fn());
  feed_straight(om, 1, 0, 30);
  om.update(Source::kTrack, 31 * kS, {meas(1, 31, -3000, 4000, 0, -5, 0)}, true);
  auto o = om.obstacles(31 * kS);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].north_m, -3000, 1e-9);
  EXPECT_NEAR(o[0].east_m, 4000, 1e-9);
  EXPECT_NEAR(o[0].age_s, 0.0, 1e-9);  // a new vessel: young, so a quick termination drops it
  EXPECT_TRUE(log.contains("jumped"));
}

TEST(obstacle_manager_bad_data, TimeGoingBackwardsRejected) {
  Log log;
  ObstacleManager om({}, log.fn());
  feed_straight(om, 1, 0, 10);
  EXPECT_FALSE(om.update(Source::kTrack, 5 * kS, {meas(1, 5, 0, 0, 0, 0, 0)}, true));
  EXPECT_TRUE(log.contains("backwards"));
  EXPECT_NEAR(om.obstacles(10 * kS)[0].north_m, 1030, 1.0);
}

TEST(obstacle_manager_config, RejectsBadParametersByName) {
  Config c;
  c.q_l = 0.5;
  try {
    ObstacleManager om(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("q_l"), std::string::npos);
  }
  c = Config{};
  c.sample_time_s = NAN;
  EXPECT_THROW(ObstacleManager{c}, std::invalid_argument);
}

TEST(obstacle_manager_truth, TruthAndTrackIdsDoNotCollide) {
  ObstacleManager om({});
  om.update(Source::kTrack, 0, {meas(1, 0, 0, 0, 1, 0)}, true);
  om.update(Source::kTruth, 0, {meas(1, 0, 5000, 0, 1, 0)}, true);
  auto o = om.obstacles(0);
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].source, Source::kTrack);
  EXPECT_EQ(o[1].source, Source::kTruth);
}

TEST(obstacle_manager_range, FarMeasurementsIgnoredWhenGated) {
  Config c;
  c.max_range_m = 1000;
  ObstacleManager om(c);
  om.set_own_position(0, 0);
  om.update(Source::kTruth, 0, {meas(1, 0, 5000, 0, 1, 0), meas(2, 0, 500, 0, 1, 0)}, true);
  auto o = om.obstacles(0);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o[0].id, 2u);
}

}  // namespace
}  // namespace pelorus::obstacle_manager

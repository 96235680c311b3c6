// The JIPDA association: joint events against their definition, the cluster
// split, the reduction to IPDA for a track alone, the cap fallback, crossing
// targets and parameter errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "pelorus/ipda/tracker.hpp"
#include "pelorus/jipda/tracker.hpp"
#include "test_scenes.hpp"

using pelorus::ipda::Mat2;
using pelorus::ipda::Plot;
using pelorus::ipda::Scan;
using pelorus::ipda::ScanResult;
using pelorus::ipda::TrackerParams;
using pelorus::ipda::TrackEstimate;
using namespace pelorus::jipda;

namespace {

using pelorus::ipda::test::scan_at;

TrackerParams base_params() {
  return pelorus::ipda::test::base_params(3.0, 0.1);
}

// A plot seen from an antenna at (sensor_n, sensor_e) with the tracker's noise.
Plot plot_at(double n, double e, double sensor_n = -1000.0, double sensor_e = 0.0) {
  return pelorus::ipda::test::plot_at(n, e, 3.0, 0.1, sensor_n, sensor_e);
}

ClusterTrack ct(double pv, double pi, std::vector<uint32_t> plots, std::vector<double> ratios) {
  ClusterTrack t;
  t.p_visible = pv;
  t.p_invisible = pi;
  t.plots = std::move(plots);
  t.ratios = std::move(ratios);
  return t;
}

TEST(JipdaEvents, ProbabilitiesSumToOneAndMarginalsAreConsistent) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.01, 0.99), lr(0.01, 50.0);
  for (int trial = 0; trial < 50; ++trial) {
    const size_t n = 1 + trial % 4, plots = 1 + trial % 5;
    std::vector<ClusterTrack> tracks;
    for (size_t t = 0; t < n; ++t) {
      ClusterTrack c;
      c.p_visible = u(rng) * 0.9;
      c.p_invisible = (1.0 - c.p_visible) * u(rng) * 0.5;
      for (uint32_t j = 0; j < plots; ++j) {
        if (u(rng) < 0.7) {
          c.plots.push_back(j);
          c.ratios.push_back(lr(rng));
        }
      }
      tracks.push_back(c);
    }
    std::vector<JointEvent> events;
    const JointResult r = joint_association(tracks, 0.85, 0.99, &events);
    ASSERT_EQ(r.events, events.size());
    ASSERT_EQ(count_joint_events(tracks, 1000000), events.size());
    double sum = 0.0;
    for (const JointEvent& e : events) {
      sum += e.probability;
      // Feasible: no plot taken twice.
      for (size_t a = 0; a < n; ++a)
        for (size_t b = a + 1; b < n; ++b)
          if (e.choice[a] >= 0 && e.choice[b] >= 0) {
            ASSERT_NE(tracks[a].plots[e.choice[a]], tracks[b].plots[e.choice[b]]);
          }
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    std::vector<double> plot_sum(plots, 0.0);
    for (size_t t = 0; t < n; ++t) {
      const TrackPosterior& p = r.tracks[t];
      double s = p.beta0;
      for (size_t k = 0; k < p.beta.size(); ++k) {
        s += p.beta[k];
        plot_sum[tracks[t].plots[k]] += p.beta[k];
      }
      EXPECT_NEAR(s, 1.0, 1e-12);
      // Conditional mixture weights sum to one; existence is a probability.
      double sb = p.b0;
      for (double b : p.b) sb += b;
      EXPECT_NEAR(sb, 1.0, 1e-12);
      EXPECT_GE(p.p_visible + p.p_invisible, 0.0);
      EXPECT_LE(p.p_visible + p.p_invisible, 1.0 + 1e-12);
    }
    // A plot is one target's at most.
    for (double s : plot_sum) EXPECT_LE(s, 1.0 + 1e-12);
  }
}

TEST(JipdaEvents, TwoTracksOnePlotMatchTheHandEnumeration) {
  const double pd = 0.9, pg = 0.99, a = 20.0, b = 5.0, pva = 0.95, pvb = 0.8;
  const JointResult r = joint_association({ct(pva, 0.0, {0}, {a}), ct(pvb, 0.0, {0}, {b})}, pd, pg);
  ASSERT_EQ(r.events, 3u);  // neither, A takes it, B takes it (never both)
  const double wa0 = 1 - pd * pg * pva, wb0 = 1 - pd * pg * pvb;
  const double e00 = wa0 * wb0, e10 = pva * a * wb0, e01 = wa0 * pvb * b;
  const double z = e00 + e10 + e01;
  EXPECT_NEAR(r.tracks[0].beta[0], e10 / z, 1e-14);
  EXPECT_NEAR(r.tracks[1].beta[0], e01 / z, 1e-14);
  EXPECT_NEAR(r.tracks[0].beta[0] + r.tracks[1].beta[0], 1.0 - e00 / z, 1e-14);
  // Parallel IPDAs would give each track the plot with its own odds, here
  // together more than one plot's worth: that is what JIPDA removes.
  const double ipda_a = pva * a / (1 - pd * pg * pva + pva * a);
  const double ipda_b = pvb * b / (1 - pd * pg * pvb + pvb * b);
  EXPECT_GT(ipda_a + ipda_b, 1.0);
  EXPECT_LT(r.tracks[0].beta[0] + r.tracks[1].beta[0], 1.0);
}

TEST(JipdaEvents, OneTrackIsTheIpdaPosterior) {
  const double pd = 0.8, pg = 0.99, pv = 0.6, pi = 0.2;
  const std::vector<double> ratio = {3.0, 0.5};
  const JointResult r = joint_association({ct(pv, pi, {0, 1}, ratio)}, pd, pg);
  const double L = 1 - pd * pg + ratio[0] + ratio[1];
  const double Z = pv * L + pi + (1 - pv - pi);
  EXPECT_NEAR(r.tracks[0].p_visible, pv * L / Z, 1e-14);
  EXPECT_NEAR(r.tracks[0].p_invisible, pi / Z, 1e-14);
  const double wsum = pv * (1 - pd * pg) + pi + pv * (ratio[0] + ratio[1]);
  EXPECT_NEAR(r.tracks[0].b0, (pv * (1 - pd * pg) + pi) / wsum, 1e-14);
  EXPECT_NEAR(r.tracks[0].b[0], pv * ratio[0] / wsum, 1e-14);
}

TEST(JipdaClusters, SplitByWhetherGatesShareAPlot) {
  // 0-1 share plot 2; 2-4 share plot 5; 3 has none; 5 alone; 6 joins 0-1 through 4's... no:
  // 6 shares plot 1 with track 0 only.
  const auto c = make_clusters({{1, 2}, {2}, {5}, {}, {5, 7}, {9}, {1}}, 10);
  const std::vector<std::vector<size_t>> want = {{0, 1, 6}, {2, 4}, {3}, {5}};
  EXPECT_EQ(c, want);
  // A chain links everything it touches.
  EXPECT_EQ(make_clusters({{0}, {0, 1}, {1, 2}, {2}}, 3).size(), 1u);
  EXPECT_EQ(make_clusters({{0}, {1}, {2}, {3}}, 4).size(), 4u);
}

// Two targets on lanes that cross at a shallow angle (lateral speed 1 m/s,
// 5 m/s along): for ~20 s both plots fall in both gates.
struct Crossing {
  double north_a(double t) const { return 30.0 - 0.5 * t; }
  double north_b(double t) const { return -30.0 + 0.5 * t; }
  double east(double t) const { return -300.0 + 5.0 * t; }
};

template <class T>
std::vector<ScanResult> run_crossing(T& tracker, uint32_t seed, std::vector<double>* times) {
  Crossing x;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<ScanResult> out;
  for (int k = 0; k <= 43; ++k) {
    const double t = 2.8 * k;
    std::vector<Plot> plots;
    // Both seen before and after the crossing; near it the radar sees one or both.
    const bool near = std::abs(x.north_a(t) - x.north_b(t)) < 20.0;
    if (!near || u(rng) < 0.8)
      plots.push_back(plot_at(x.north_a(t) + noise(rng), x.east(t) + noise(rng)));
    if (!near || u(rng) < 0.8)
      plots.push_back(plot_at(x.north_b(t) + noise(rng), x.east(t) + noise(rng)));
    out.push_back(tracker.process(scan_at(t, plots)));
    if (times) times->push_back(t);
  }
  return out;
}

bool near_target(const TrackEstimate& e, double n, double east, double tol) {
  return std::hypot(e.x(0) - n, e.x(2) - east) < tol;
}

TEST(JipdaCrossing, KeepsBothTracksWhereParallelIpdasShareThePlots) {
  // The association alone: merging off (merging would hide coalescence by
  // deleting one of two tracks that sit on one target).
  TrackerParams p = base_params();
  p.merge_threshold = 0.0;
  p.merge_speed_diff_mps = 0.0;
  const int seeds = 10;
  int ipda_coalesced = 0;
  for (uint32_t seed = 1; seed <= seeds; ++seed) {
    for (int which = 0; which < 2; ++which) {
      std::unique_ptr<pelorus::ipda::Tracker> tr =
          which ? std::unique_ptr<pelorus::ipda::Tracker>(new Tracker(p))
                : std::make_unique<pelorus::ipda::Tracker>(p);
      std::vector<double> times;
      const auto res = run_crossing(*tr, seed, &times);
      // Tracks 1 and 2 start on the two targets (60 m apart at t = 0) ...
      ASSERT_EQ(res[2].confirmed.size(), 2u) << "seed " << seed;
      Crossing x;
      const double t = times.back();
      const TrackEstimate* t1 = nullptr;
      const TrackEstimate* t2 = nullptr;
      for (const auto& c : res.back().confirmed) {
        if (c.id == 1) t1 = &c;
        if (c.id == 2) t2 = &c;
      }
      const bool both = t1 && t2 &&
                        ((near_target(*t1, x.north_a(t), x.east(t), 15.0) &&
                          near_target(*t2, x.north_b(t), x.east(t), 15.0)) ||
                         (near_target(*t1, x.north_b(t), x.east(t), 15.0) &&
                          near_target(*t2, x.north_a(t), x.east(t), 15.0)));
      if (which) {
        // ... and JIPDA ends with exactly these two, one on each target
        // (60 m apart again), and no duplicate.
        EXPECT_TRUE(both) << "seed " << seed << ": JIPDA lost a target at the crossing";
        EXPECT_EQ(res.back().confirmed.size(), 2u) << "seed " << seed;
      } else {
        ipda_coalesced += t1 && t2 && !both;
      }
    }
  }
  // The reason for the plugin: the parallel IPDAs take the same plots with
  // both tracks and end on one target.
  EXPECT_GE(ipda_coalesced, seeds / 2) << "IPDA coalesced in " << ipda_coalesced << "/" << seeds;
}

TEST(JipdaTracker, SeparatedTargetsGiveExactlyTheIpdaResult) {
  // Also with the IMM (motion_model imm): the mode update takes the association marginals, so
  // a lone track's JIPDA marginals being IPDA's makes the whole IMM state identical too.
  for (const char* motion : {"ncv", "imm"}) {
    SCOPED_TRACE(motion);
    TrackerParams p = base_params();
    p.detection_probability_online = true;
    p.visibility_model = true;
    p.motion_model = motion;
    // No births beside a confirmed track: a target's outlying plot would start a
    // duplicate whose gate shares plots with the target's track (a joint cluster).
    p.init_exclusion_probability = 0.999999;
    pelorus::ipda::Tracker ipda(p);
    Tracker jipda(p);
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 2.0);
    std::uniform_real_distribution<double> clutter(-5000.0, 5000.0);
    for (int k = 0; k < 30; ++k) {
      const double t = 2.8 * k;
      std::vector<Plot> plots = {plot_at(500 + noise(rng), 3 * t + noise(rng)),
                                 plot_at(-500 + noise(rng), -3 * t + noise(rng))};
      for (int c = 0; c < 3; ++c) plots.push_back(plot_at(clutter(rng), clutter(rng)));
      const ScanResult a = ipda.process(scan_at(t, plots));
      const ScanResult b = jipda.process(scan_at(t, plots));
      ASSERT_EQ(jipda.last_stats().joint_clusters, 0u) << "t = " << t;
      ASSERT_EQ(a.confirmed.size(), b.confirmed.size());
      ASSERT_EQ(a.preliminary.size(), b.preliminary.size());
      for (size_t i = 0; i < a.confirmed.size(); ++i) {
        EXPECT_EQ(a.confirmed[i].id, b.confirmed[i].id);
        EXPECT_EQ(a.confirmed[i].x, b.confirmed[i].x);
        EXPECT_EQ(a.confirmed[i].existence, b.confirmed[i].existence);
        EXPECT_EQ(a.confirmed[i].P, b.confirmed[i].P);
        EXPECT_EQ(a.confirmed[i].manoeuvre_probability, b.confirmed[i].manoeuvre_probability);
      }
      EXPECT_EQ(ipda.detection_probability(), jipda.detection_probability());
    }
  }
}

TEST(JipdaTracker, ClusterOverTheCapFallsBackToParallelIpda) {
  // With the cap at one track every shared cluster is approximated, so the
  // result is the parallel IPDAs', scan by scan; uncapped, the same data has
  // clusters enumerated jointly.
  const TrackerParams p = base_params();
  JipdaParams capped;
  capped.max_cluster_tracks = 1;
  Tracker a(p, capped), exact(p);
  pelorus::ipda::Tracker b(p);
  Crossing x;
  size_t approximated = 0, joint = 0;
  for (int k = 0; k <= 43; ++k) {
    const double t = 2.8 * k;
    const std::vector<Plot> plots = {plot_at(x.north_a(t), x.east(t)),
                                     plot_at(x.north_b(t), x.east(t))};
    const ScanResult ra = a.process(scan_at(t, plots));
    const ScanResult rb = b.process(scan_at(t, plots));
    exact.process(scan_at(t, plots));
    approximated += a.last_stats().clusters_approximated;
    joint += exact.last_stats().joint_clusters - exact.last_stats().clusters_approximated;
    ASSERT_EQ(ra.confirmed.size(), rb.confirmed.size()) << "t = " << t;
    for (size_t i = 0; i < ra.confirmed.size(); ++i)
      EXPECT_EQ(ra.confirmed[i].x, rb.confirmed[i].x);
  }
  EXPECT_GT(approximated, 0u);
  EXPECT_GT(joint, 0u);
}

TEST(JipdaParams, BadValuesAreRejectedNamingTheField) {
  const TrackerParams p = base_params();
  JipdaParams j;
  j.max_cluster_tracks = 0;
  try {
    Tracker t(p, j);
    FAIL() << "max_cluster_tracks = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("max_cluster_tracks"), std::string::npos) << e.what();
  }
  j = {};
  j.max_joint_events = std::nan("");
  EXPECT_NE(validate_jipda_params(j).find("max_joint_events"), std::string::npos);
  JipdaParams k;
  EXPECT_NE(set_jipda_param(k, "max_joint_events", "2.5").find("max_joint_events"),
            std::string::npos);
  EXPECT_NE(set_jipda_param(k, "max_cluster_tracks", "65").find("outside [1, 64]"),
            std::string::npos);
  EXPECT_NE(set_jipda_param(k, "max_cluster", "3").find("'max_cluster'"), std::string::npos);
  EXPECT_EQ(set_jipda_param(k, "max_cluster_tracks", "12"), "");
  EXPECT_EQ(k.max_cluster_tracks, 12);
  // The shared IPDA parameters are checked by the same rules as in IPDA.
  TrackerParams bad = p;
  bad.terminate_threshold = 0.99;
  try {
    Tracker t(bad);
    FAIL() << "P_T >= P_C accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("terminate_threshold"), std::string::npos) << e.what();
  }
}

}  // namespace

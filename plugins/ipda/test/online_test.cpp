// Parameters that follow the sensor: the clutter map (both geometries)
// converges to a known clutter density, the online P_D estimate converges to
// the simulated detection probability, and the leave-one-scenario-out
// procedure never lets the search see the scenario it is scored on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "pelorus/ipda/clutter_map.hpp"
#include "pelorus/ipda/cross_validation.hpp"
#include "pelorus/ipda/evaluation.hpp"
#include "pelorus/ipda/tracker.hpp"

using namespace pelorus::ipda;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int64_t kSec = 1000000000LL;

// Poisson clutter in a ring [r0, r1) around (sn, se), `density` per m^2.
void add_ring(std::mt19937_64& rng, double sn, double se, double r0, double r1, double density,
              std::vector<ClutterMap::Hit>* hits) {
  std::poisson_distribution<int> count(density * kPi * (r1 * r1 - r0 * r0));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = count(rng);
  for (int i = 0; i < n; ++i) {
    const double r = std::sqrt(r0 * r0 + u(rng) * (r1 * r1 - r0 * r0));
    const double b = 2.0 * kPi * u(rng);
    hits->push_back({sn + r * std::cos(b), se + r * std::sin(b), 1.0, sn, se});
  }
}

// Mean of the map's density over random points of a ring around the sensor.
double ring_mean(const ClutterMap& m, std::mt19937_64& rng, int64_t now, double sn, double se,
                 double r0, double r1) {
  std::uniform_real_distribution<double> ur(r0, r1), ub(0.0, 2.0 * kPi);
  double s = 0.0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double r = ur(rng), b = ub(rng);
    s += m.density(sn + r * std::cos(b), se + r * std::sin(b), now, sn, se);
  }
  return s / n;
}

}  // namespace

TEST(ipda_online, PolarClutterMapConvergesToRangeDependentDensity) {
  // Sea-clutter-like: dense near the antenna, sparse beyond 600 m, around a
  // sensor moving at 5 m/s (the map must follow it).
  ClutterMap map(50.0, 10.0 * kPi / 180.0, 600.0);
  std::mt19937_64 rng(3);
  const double inner = 2e-5, outer = 1e-6, dt = 2.5;
  double sn = 0.0, se = 0.0;
  int64_t now = 0;
  for (int k = 0; k < 1500; ++k) {
    now = static_cast<int64_t>(k * dt * kSec);
    sn = 5.0 * dt * k;
    se = -2.0 * dt * k;
    std::vector<ClutterMap::Hit> hits;
    add_ring(rng, sn, se, 0.0, 600.0, inner, &hits);
    add_ring(rng, sn, se, 600.0, 3000.0, outer, &hits);
    map.add_scan(now, dt, hits);
  }
  // Away from the 600 m edge (the 3x3 read-out straddles it there).
  const double got_inner = ring_mean(map, rng, now, sn, se, 100.0, 500.0);
  const double got_outer = ring_mean(map, rng, now, sn, se, 800.0, 2900.0);
  EXPECT_NEAR(got_inner / inner, 1.0, 0.1) << got_inner;
  EXPECT_NEAR(got_outer / outer, 1.0, 0.1) << got_outer;
}

TEST(ipda_online, NedClutterMapConvergesToUniformDensity) {
  ClutterMap map(100.0, 300.0);
  std::mt19937_64 rng(5);
  const double density = 5e-6, side = 4000.0, dt = 2.0;
  std::poisson_distribution<int> count(density * side * side);
  std::uniform_real_distribution<double> u(0.0, side);
  int64_t now = 0;
  for (int k = 0; k < 600; ++k) {
    now = static_cast<int64_t>(k * dt * kSec);
    std::vector<ClutterMap::Hit> hits;
    const int n = count(rng);
    for (int i = 0; i < n; ++i) hits.push_back({u(rng), u(rng), 1.0});
    map.add_scan(now, dt, hits);
  }
  double s = 0.0;
  std::uniform_real_distribution<double> q(300.0, side - 300.0);
  for (int i = 0; i < 200; ++i) s += map.density(q(rng), q(rng), now);
  EXPECT_NEAR(s / 200.0 / density, 1.0, 0.1);
}

TEST(ipda_online, ClutterMapStartsAtThePriorAndMovesToTheData) {
  // Prior 4e-5, data 1e-5: after a few scans (history << tau) the estimate is
  // mostly prior, after several tau it is the data.
  std::mt19937_64 rng(9);
  const double prior = 4e-5, truth = 1e-5, tau = 60.0, dt = 2.5;
  auto run = [&](int scans) {
    double s = 0.0;
    for (int rep = 0; rep < 20; ++rep) {
      ClutterMap m(50.0, 10.0 * kPi / 180.0, tau);
      m.set_prior_density(prior);
      int64_t now = 0;
      for (int k = 0; k < scans; ++k) {
        now = static_cast<int64_t>(k * dt * kSec);
        std::vector<ClutterMap::Hit> hits;
        add_ring(rng, 0.0, 0.0, 0.0, 1000.0, truth, &hits);
        m.add_scan(now, dt, hits);
      }
      s += ring_mean(m, rng, now, 0.0, 0.0, 100.0, 900.0);
    }
    return s / 20.0;
  };
  // Expected: truth (1 - e) + prior e with e = exp(-history / tau).
  for (int scans : {4, 120}) {
    const double e = std::exp(-scans * dt / tau);
    EXPECT_NEAR(run(scans), truth * (1.0 - e) + prior * e, 0.1 * truth) << scans;
  }
}

namespace {

// One target on a straight line, detected with probability `pd_true`, plus
// sparse uniform clutter; returns the tracker's P_D estimate at the end.
double run_pd(double pd_true, double pd_prior, uint64_t seed) {
  TrackerParams p;
  p.sigma_range_m = 5.0;
  p.sigma_bearing_deg = 0.5;
  p.detection_probability = pd_prior;
  p.detection_probability_online = true;
  p.detection_probability_time_constant_s = 600.0;
  p.clutter_density = 1e-7;
  p.survival_probability = 0.999;
  // No visibility model (it would explain runs of misses as occlusion, i.e. estimate P_D given
  // visible); a low P_T instead, so misses do not kill the track before P_D has adapted.
  p.terminate_threshold = 1e-3;
  p.init_exclusion_probability = 0.999999;  // no duplicate track beside the target
  p.max_speed_mps = 10.0;
  Tracker tr(p);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nr(0.0, 5.0), nb(0.0, 0.5 * kPi / 180.0);
  std::bernoulli_distribution det(pd_true);
  std::uniform_real_distribution<double> u(-3000.0, 3000.0);
  std::poisson_distribution<int> clutter(1e-7 * 6000.0 * 6000.0);
  for (int k = 0; k < 800; ++k) {
    const double t = 2.5 * k;
    Scan s;
    s.stamp_ns = static_cast<int64_t>(std::llround(t * kSec));
    auto add = [&](double n, double e) {
      Plot pl;
      pl.north = n;
      pl.east = e;
      const Mat2 R = polar_to_ned_covariance_at(n, e, 5.0, 0.5 * kPi / 180.0);
      pl.cov_ne = {R(0, 0), R(0, 1), R(1, 0), R(1, 1)};
      s.plots.push_back(pl);
    };
    const double tn = 1000.0 + 3.0 * t, te = 500.0 - 1.0 * t;
    if (det(rng)) {
      const double r = std::hypot(tn, te) + nr(rng), b = std::atan2(te, tn) + nb(rng);
      add(r * std::cos(b), r * std::sin(b));
    }
    const int nc = clutter(rng);
    for (int i = 0; i < nc; ++i) add(u(rng), u(rng));
    tr.process(s);
  }
  return tr.detection_probability();
}

}  // namespace

TEST(ipda_online, DetectionProbabilityEstimateConverges) {
  for (uint64_t seed : {1u, 2u, 3u, 4u}) {
    EXPECT_NEAR(run_pd(0.6, 0.9, seed), 0.6, 0.05) << seed;
    EXPECT_NEAR(run_pd(0.95, 0.7, seed), 0.95, 0.025) << seed;
  }
}

TEST(ipda_online, DetectionProbabilityStaysAtTheParameterWhenOff) {
  TrackerParams p;
  p.detection_probability = 0.73;
  Tracker tr(p);
  EXPECT_DOUBLE_EQ(tr.detection_probability(), 0.73);
}

TEST(ipda_online, GospaRmsIsTheRootMeanSquareOverScans) {
  Evaluator ev(EvalParams{20.0, 2.0, 2.0, 20.0});
  ev.add_scan(0.0, {{1, 0.0, 0.0}}, {});               // missed: sqrt(c^2 / alpha) = sqrt(200)
  ev.add_scan(1.0, {{1, 0.0, 0.0}}, {{7, 0.0, 0.0}});  // exact: 0
  const EvalResult r = ev.finish();
  EXPECT_NEAR(r.gospa_mean, std::sqrt(200.0) / 2.0, 1e-9);
  EXPECT_NEAR(r.gospa_rms, 10.0, 1e-9);
}

TEST(ipda_cv, EachScenarioIsHeldOutOnceAndNeverTunedOn) {
  const auto folds = leave_one_out_splits(5);
  ASSERT_EQ(folds.size(), 5u);
  std::set<size_t> held;
  for (const CvFold& f : folds) {
    held.insert(f.held_out);
    EXPECT_EQ(f.tuned_on.size(), 4u);
    for (size_t s : f.tuned_on) EXPECT_NE(s, f.held_out);
  }
  EXPECT_EQ(held.size(), 5u);
}

TEST(ipda_cv, TheSearchNeverScoresOnTheHeldOutScenario) {
  // Each scenario "prefers" a different process noise; a search that looked
  // at the held-out scenario would be visible in the call log.
  std::vector<size_t> log;
  const ScenarioEval eval = [&](const Candidate& c, size_t s) {
    log.push_back(s);
    EvalResult r;
    const double best = 0.01 * std::pow(3.0, static_cast<double>(s));
    r.gospa_mean = std::abs(std::log(c.tracker.process_noise / best));
    r.coverage = 1.0;
    return r;
  };
  Candidate start;
  std::vector<SearchDim> dims;
  std::string err;
  ASSERT_TRUE(select_search_space("process_noise", start.tracker, &dims, &err)) << err;
  SearchOptions opt;
  opt.random_samples = 20;
  opt.local_evaluations = 20;
  const auto folds = leave_one_out(5, start, dims, opt, eval);
  size_t at = 0;
  for (const CvFold& f : folds) {
    const size_t search_calls = static_cast<size_t>(f.search.evaluations) * f.tuned_on.size();
    ASSERT_LE(at + search_calls + 1, log.size());
    for (size_t i = at; i < at + search_calls; ++i) {
      ASSERT_NE(log[i], f.held_out) << "fold " << f.held_out << " call " << i - at;
    }
    EXPECT_EQ(log[at + search_calls], f.held_out);
    at += search_calls + 1;
  }
  EXPECT_EQ(at, log.size());
}

TEST(ipda_cv, SearchFindsTheMinimumOfAKnownObjective) {
  Candidate start;
  std::vector<SearchDim> dims;
  std::string err;
  ASSERT_TRUE(select_search_space("process_noise,initial_existence", start.tracker, &dims, &err));
  SearchOptions opt;
  const SearchResult r = search_parameters(start, dims, opt, [](const Candidate& c) {
    const double a = std::log(c.tracker.process_noise / 0.05);
    const double b = std::log(c.tracker.initial_existence / 0.12);
    return a * a + b * b;
  });
  EXPECT_NEAR(r.best.tracker.process_noise, 0.05, 0.005);
  EXPECT_NEAR(r.best.tracker.initial_existence, 0.12, 0.012);
  EXPECT_LE(r.evaluations, 1 + opt.random_samples + opt.local_evaluations);
}

TEST(ipda_cv, UnknownFreeParameterIsNamed) {
  std::vector<SearchDim> dims;
  std::string err;
  EXPECT_FALSE(select_search_space("process_noise,warp_factor", TrackerParams{}, &dims, &err));
  EXPECT_NE(err.find("warp_factor"), std::string::npos);
}

TEST(ipda_cv, CoverageWeightScalesOnlyTheCoverageTerm) {
  EvalResult a, b;
  a.gospa_mean = 12.0;
  a.coverage = 0.7;
  a.false_tracks = 3;
  a.track_breaks = 1;
  b.gospa_mean = 16.0;
  b.coverage = 0.9;
  const std::vector<EvalResult> rs{a, b};
  // mean GOSPA 14, 1 - mean coverage 0.2, 1.5 false and 0.5 breaks per scenario.
  EXPECT_NEAR(tuning_objective(rs), 14.0 + 50.0 * 0.2 + 0.75 + 1.0, 1e-12);
  EXPECT_NEAR(tuning_objective(rs, 20.0), 14.0 + 20.0 * 0.2 + 0.75 + 1.0, 1e-12);
}

TEST(ipda_cv, ClutterWindowIsSearchedOnlyWhenOn) {
  TrackerParams p;
  p.clutter_model = "nonparametric";
  auto has_window = [](const std::vector<SearchDim>& dims) {
    for (const SearchDim& d : dims)
      if (d.name == "clutter_window_area_m2") return true;
    return false;
  };
  EXPECT_FALSE(has_window(default_search_space(p)));
  p.clutter_window_area_m2 = 1e4;
  EXPECT_TRUE(has_window(default_search_space(p)));
}

// GOSPA, optimal assignment, the pairing metrics and the JSON reader.
#include "pelorus/ipda/evaluation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "pelorus/ipda/json.hpp"

using namespace pelorus::ipda;

namespace {
TruthPoint truth(int id, double n, double e) {
  TruthPoint t;
  t.id = id;
  t.north = n;
  t.east = e;
  return t;
}
EstimatePoint est(uint64_t id, double n, double e) {
  return {id, n, e, 0.0, 0.0};
}

double brute_force(const std::vector<std::vector<double>>& c) {
  const size_t n = c.size(), m = c[0].size();
  std::vector<size_t> cols(m);
  std::iota(cols.begin(), cols.end(), 0);
  double best = 1e300;
  do {
    double s = 0;
    if (n <= m) {
      for (size_t i = 0; i < n; ++i) s += c[i][cols[i]];
    } else {
      continue;
    }
    best = std::min(best, s);
  } while (std::next_permutation(cols.begin(), cols.end()));
  return best;
}
}  // namespace

TEST(ipda_evaluation, HungarianIsOptimal) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 50; ++trial) {
    const size_t n = 1 + trial % 4, m = n + trial % 3;
    std::vector<std::vector<double>> c(n, std::vector<double>(m));
    for (auto& row : c)
      for (auto& v : row) v = u(rng);
    const auto a = hungarian(c);
    double s = 0;
    std::vector<int> used;
    for (size_t i = 0; i < n; ++i) {
      ASSERT_GE(a[i], 0);
      used.push_back(a[i]);
      s += c[i][static_cast<size_t>(a[i])];
    }
    std::sort(used.begin(), used.end());
    EXPECT_EQ(std::unique(used.begin(), used.end()), used.end());
    EXPECT_NEAR(s, brute_force(c), 1e-9);
    // Transposed problem: rows > cols leaves rows unassigned.
    std::vector<std::vector<double>> t(m, std::vector<double>(n));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < m; ++j) t[j][i] = c[i][j];
    const auto b = hungarian(t);
    double st = 0;
    int assigned = 0;
    for (size_t j = 0; j < m; ++j)
      if (b[j] >= 0) {
        st += t[j][static_cast<size_t>(b[j])];
        ++assigned;
      }
    EXPECT_EQ(assigned, static_cast<int>(n));
    EXPECT_NEAR(st, s, 1e-9);
  }
}

TEST(ipda_evaluation, GospaKnownValues) {
  const double c = 20, p = 2, a = 2;
  EXPECT_DOUBLE_EQ(gospa({}, {}, c, p, a), 0.0);
  // One missed target: (c^p / alpha)^(1/p) = 20 / sqrt(2).
  EXPECT_NEAR(gospa({truth(1, 0, 0)}, {}, c, p, a), 20.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(gospa({}, {est(1, 0, 0)}, c, p, a), 20.0 / std::sqrt(2.0), 1e-12);
  // A 3-4-5 localisation error.
  EXPECT_NEAR(gospa({truth(1, 0, 0)}, {est(1, 3, 4)}, c, p, a), 5.0, 1e-12);
  // Two targets, one tracked 5 m off, one false track far away, one target missed:
  // sqrt(25 + 2 * 200).
  EXPECT_NEAR(gospa({truth(1, 0, 0), truth(2, 100, 0)}, {est(1, 3, 4), est(2, 500, 500)}, c, p, a),
              std::sqrt(25.0 + 400.0), 1e-9);
  // Beyond c the pair costs the same as a miss plus a false track.
  EXPECT_NEAR(gospa({truth(1, 0, 0)}, {est(1, 0, 30)}, c, p, a), 20.0, 1e-12);
  // The optimal assignment is used, not the nearest-first one.
  EXPECT_NEAR(gospa({truth(1, 0, 0), truth(2, 0, 10)}, {est(1, 0, 6), est(2, 0, 16)}, c, p, a),
              std::sqrt(36.0 + 36.0), 1e-9);
}

TEST(ipda_evaluation, BreaksFalseTracksCoverage) {
  Evaluator ev;
  // Target 1 moves east; track 10 follows it for 4 scans, then track 11 takes over (a break).
  // Track 99 sits 200 m away all the time (false). Track 50 is near target 2 only
  // 1 of its 3 scans (false by the half-life rule).
  for (int k = 0; k < 8; ++k) {
    std::vector<TruthPoint> tr = {truth(1, 0, 10.0 * k), truth(2, 500, 0)};
    std::vector<EstimatePoint> es = {est(99, 200, 200)};
    if (k >= 1 && k < 4) es.push_back(est(10, 2, 10.0 * k));
    if (k >= 4) es.push_back(est(11, -3, 10.0 * k));
    if (k == 5) es.push_back(est(50, 505, 0));
    if (k == 6 || k == 7) es.push_back(est(50, 600, 0));
    ev.add_scan(k * 2.0, tr, es);
  }
  const EvalResult r = ev.finish();
  EXPECT_EQ(r.scans, 8u);
  EXPECT_EQ(r.true_targets, 2u);
  EXPECT_EQ(r.confirmed_tracks, 4u);
  EXPECT_EQ(r.track_breaks, 1u);
  EXPECT_EQ(r.false_tracks, 2u);  // 99 and 50
  // Target 1 paired in scans 1..7 (7 of 8), target 2 only in scan 5.
  EXPECT_NEAR(r.coverage, 8.0 / 16.0, 1e-12);
  ASSERT_EQ(r.targets.size(), 2u);
  EXPECT_NEAR(r.targets[0].time_to_confirm_s, 2.0, 1e-12);
  EXPECT_NEAR(r.targets[1].time_to_confirm_s, 10.0, 1e-12);
  EXPECT_NEAR(r.time_to_confirm_s, 6.0, 1e-12);
  // RMS over the pairs: three at 2 m, four at 3 m, one at 5 m.
  EXPECT_NEAR(r.rms_position_m, std::sqrt((3 * 4.0 + 4 * 9.0 + 25.0) / 8.0), 1e-9);
  EXPECT_EQ(r.targets[0].track_ids, (std::vector<uint64_t>{10, 11}));
}

TEST(ipda_evaluation, SwitchingBackIsABreakToo) {
  Evaluator ev;
  const uint64_t seq[] = {1, 2, 1, 1};
  for (int k = 0; k < 4; ++k) ev.add_scan(k, {truth(1, 0, 0)}, {est(seq[k], 1, 0)});
  EXPECT_EQ(ev.finish().track_breaks, 2u);
}

TEST(ipda_evaluation, JsonReaderReportsTheByte) {
  json::Value v;
  std::string err;
  ASSERT_TRUE(
      json::parse(R"([{"a": [1, 2.5e3, -4], "b": "x\"y", "c": null, "d": true}])", &v, &err))
      << err;
  ASSERT_TRUE(v.is_array());
  EXPECT_DOUBLE_EQ(v[0]["a"][1].get<double>(), 2500.0);
  EXPECT_EQ(v[0]["b"].get<std::string>(), "x\"y");
  EXPECT_FALSE(json::parse("[1, 2,, 3]", &v, &err));
  EXPECT_NE(err.find("byte 7"), std::string::npos) << err;
  EXPECT_FALSE(json::parse("{\"a\": 1", &v, &err));
  EXPECT_FALSE(json::parse("[1] x", &v, &err));
  EXPECT_NE(err.find("byte 5"), std::string::npos) << err;
  EXPECT_FALSE(json::parse("[1e]", &v, &err));
}

// Results are JSON for every input: a NaN or infinite figure is written as null.
TEST(ipda_evaluation, ResultJsonWritesNonFiniteAsNull) {
  EvalResult r;
  r.gospa_mean = std::nan("");
  r.rms_position_m = std::numeric_limits<double>::infinity();
  json::Value v;
  std::string err;
  ASSERT_TRUE(json::parse(eval_result_json(r, 0.25), &v, &err)) << err;
  EXPECT_TRUE(v.at("gospa_mean").is_null());
  EXPECT_TRUE(v.at("rms_position_m").is_null());
  EXPECT_DOUBLE_EQ(v.at("ms_per_scan").get<double>(), 0.25);
}

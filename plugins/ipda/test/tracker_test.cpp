// Behaviour of the IPDA tracker core: existence against the closed-form
// equations, P_C / P_T track logic, new IDs, bad input, spatial index,
// clutter map, visibility model and merging.
#include "pelorus/ipda/tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <tuple>

#include "test_scenes.hpp"

using namespace pelorus::ipda;

namespace {

using test::kSec;
using test::scan_at;

TrackerParams base_params() {
  return test::base_params(5.0, 0.5);
}

Plot plot_at(double n, double e, double sr = 5.0, double sb_deg = 0.5) {
  return test::plot_at(n, e, sr, sb_deg);
}

const TrackEstimate* find_id(const std::vector<TrackEstimate>& v, uint64_t id) {
  for (const auto& t : v)
    if (t.id == id) return &t;
  return nullptr;
}

const TrackEstimate* find_any(const ScanResult& r, uint64_t id) {
  if (auto* t = find_id(r.confirmed, id)) return t;
  return find_id(r.preliminary, id);
}

// The closed-form IPDA step for a single plot (or none) in the gate,
// computed from the public model functions only.
double expected_existence(const TrackerParams& p, const TrackEstimate& prev, double dt,
                          const Plot* plot) {
  const Mat4 F = ncv_transition(dt);
  const Vec4 x = F * prev.x;
  const Mat4 P = F * prev.P * F.transpose() + ncv_process_noise(dt, p.process_noise);
  const double ps = std::pow(p.survival_probability, dt / p.markov_interval_s);
  const double r = ps * prev.existence;
  const double pd = p.detection_probability, pg = p.gate_probability;
  double L = 1.0 - pd * pg;
  if (plot) {
    const Mat24 H = position_matrix();
    const Mat2 R = polar_to_ned_covariance_at(x(0), x(2), p.sigma_range_m,
                                              p.sigma_bearing_deg * std::numbers::pi / 180.0);
    const Mat2 S = H * P * H.transpose() + R;
    const Vec2 nu(plot->north - x(0), plot->east - x(2));
    const double d2 = nu.dot(S.inverse() * nu);
    EXPECT_LE(d2, gate_threshold_2dof(pg)) << "test plot should be in the gate";
    const double l = std::exp(-0.5 * d2) / (2.0 * std::numbers::pi * std::sqrt(S.determinant()));
    L += pd * l / p.clutter_density;
  }
  return r * L / (1.0 - r + r * L);
}

}  // namespace

TEST(ipda_tracker, ExistenceFollowsTheEquationsUpAndDown) {
  const TrackerParams p = base_params();
  Tracker tr(p);
  const double dt = 1.0;
  // Scan 0: one plot starts a preliminary track with r0.
  ScanResult r = tr.process(scan_at(0.0, {plot_at(1000.0, 0.0)}));
  ASSERT_EQ(r.preliminary.size(), 1u);
  const uint64_t id = r.preliminary[0].id;
  EXPECT_DOUBLE_EQ(r.preliminary[0].existence, p.initial_existence);
  TrackEstimate prev = r.preliminary[0];
  // Detections along a straight line at 5 m/s: existence rises as the
  // equations say and the track is confirmed exactly when r >= P_C.
  bool confirmed = false;
  int k = 1;
  for (; k < 30 && !confirmed; ++k) {
    const Plot z = plot_at(1000.0 + 5.0 * k, 0.0);
    const double want = expected_existence(p, prev, dt, &z);
    r = tr.process(scan_at(k * dt, {z}));
    const TrackEstimate* t = find_any(r, id);
    ASSERT_NE(t, nullptr) << "scan " << k;
    EXPECT_NEAR(t->existence, want, 1e-9) << "scan " << k;
    EXPECT_GT(t->existence, prev.existence) << "scan " << k;
    confirmed = t->status == TrackStatus::kConfirmed;
    EXPECT_EQ(confirmed, want >= p.confirm_threshold) << "scan " << k;
    prev = *t;
  }
  ASSERT_TRUE(confirmed);
  // A few more detections.
  for (int j = 0; j < 5; ++j, ++k) {
    const Plot z = plot_at(1000.0 + 5.0 * k, 0.0);
    r = tr.process(scan_at(k * dt, {z}));
    prev = *find_any(r, id);
  }
  // Misses: r' = r(1 - P_D P_G)/(1 - r P_D P_G) after survival, until < P_T.
  bool terminated = false;
  for (int j = 0; j < 40 && !terminated; ++j, ++k) {
    const double want = expected_existence(p, prev, dt, nullptr);
    r = tr.process(scan_at(k * dt, {}));
    EXPECT_LT(want, prev.existence);
    if (want < p.terminate_threshold) {
      // Reported once as TERMINATED, and no longer confirmed.
      const TrackEstimate* t = find_id(r.terminated, id);
      ASSERT_NE(t, nullptr) << "scan " << k;
      EXPECT_EQ(t->status, TrackStatus::kTerminated);
      EXPECT_NEAR(t->existence, want, 1e-9);
      EXPECT_EQ(find_any(r, id), nullptr);
      terminated = true;
    } else {
      const TrackEstimate* t = find_id(r.confirmed, id);
      ASSERT_NE(t, nullptr) << "scan " << k;
      EXPECT_NEAR(t->existence, want, 1e-9) << "scan " << k;
      prev = *t;
    }
  }
  ASSERT_TRUE(terminated);
  // Nothing more about that ID afterwards.
  r = tr.process(scan_at(k * dt, {}));
  EXPECT_EQ(find_id(r.terminated, id), nullptr);
  EXPECT_EQ(tr.track_count(), 0u);
}

TEST(ipda_tracker, SurvivalDependsOnElapsedTime) {
  // With no plots and P_D tiny, existence decays only through P_S(dt).
  TrackerParams p = base_params();
  p.detection_probability = 0.01;
  p.survival_probability = 0.9;
  p.markov_interval_s = 2.0;
  p.terminate_threshold = 1e-6;
  Tracker tr(p);
  tr.process(scan_at(0.0, {plot_at(500.0, 500.0)}));
  ScanResult r = tr.process(scan_at(4.0, {}));  // two reference intervals
  ASSERT_EQ(r.preliminary.size(), 1u);
  const double pd = 0.01, pg = p.gate_probability;
  const double rp = 0.2 * 0.81;
  EXPECT_NEAR(r.preliminary[0].existence, rp * (1 - pd * pg) / (1 - rp * pd * pg), 1e-12);
}

TEST(ipda_tracker, ReappearingTargetGetsANewId) {
  const TrackerParams p = base_params();
  Tracker tr(p);
  double t = 0;
  uint64_t first = 0;
  for (int k = 0; k < 15; ++k, t += 1.0) {
    auto r = tr.process(scan_at(t, {plot_at(800.0, 100.0 + 3.0 * k)}));
    if (!r.confirmed.empty()) first = r.confirmed[0].id;
  }
  ASSERT_NE(first, 0u);
  bool gone = false;
  for (int k = 0; k < 20 && !gone; ++k, t += 1.0)
    gone = !tr.process(scan_at(t, {})).terminated.empty();
  ASSERT_TRUE(gone);
  uint64_t second = 0;
  for (int k = 0; k < 15; ++k, t += 1.0) {
    auto r = tr.process(scan_at(t, {plot_at(800.0, 100.0 + 3.0 * k)}));
    if (!r.confirmed.empty()) second = r.confirmed[0].id;
  }
  ASSERT_NE(second, 0u);
  EXPECT_GT(second, first);
}

// Re-initiation: a target hidden long enough for its track to be deleted (P_T), then seen again
// on its course (eq. 12). Returns the confirmed IDs in order of appearance, the scans from the
// reappearance to the first confirmation, and whether any message carried one ID as both
// CONFIRMED and TERMINATED.
namespace {
struct Reappearance {
  std::vector<uint64_t> ids;
  int scans_to_reconfirm = -1;
  bool id_both_in_one_message = false;
};
Reappearance reappear(double window_s, double reinit_existence, double hidden_s,
                      double offset_east_m) {
  TrackerParams p = base_params();
  // A small r0 (with the grace scans it needs) so that confirming takes several plots.
  p.initial_existence = 0.01;
  p.termination_grace_scans = 3;
  p.reinit_window_s = window_s;
  p.reinit_existence = reinit_existence;
  Tracker tr(p);
  Reappearance out;
  const double T = 1.5;
  const int hidden = static_cast<int>(std::lround(hidden_s / T));
  bool terminated = false;
  std::set<uint64_t> alive;  // confirmed in the previous scan
  for (int k = 0; k < 20 + hidden + 20; ++k) {
    const bool visible = k < 20 || k >= 20 + hidden;
    std::vector<Plot> plots;
    const double east = 100.0 + 4.0 * T * k + (k >= 20 ? offset_east_m : 0.0);
    if (visible) plots.push_back(plot_at(700.0, east));
    const ScanResult r = tr.process(scan_at(T * k, plots));
    for (const auto& t : r.terminated) {
      terminated = true;
      if (find_id(r.confirmed, t.id)) out.id_both_in_one_message = true;
    }
    std::set<uint64_t> now;
    for (const auto& t : r.confirmed) {
      now.insert(t.id);
      if (!alive.count(t.id)) out.ids.push_back(t.id);  // a (re)confirmation
      if (k >= 20 + hidden && out.scans_to_reconfirm < 0 && terminated)
        out.scans_to_reconfirm = k - (20 + hidden);
    }
    alive = std::move(now);
  }
  EXPECT_TRUE(terminated) << "the occlusion must outlast the track";
  return out;
}
}  // namespace

TEST(ipda_tracker, ReinitiationGivesAReappearingTargetItsLostId) {
  const Reappearance off = reappear(0.0, 0.0, 15.0, 0.0);
  ASSERT_EQ(off.ids.size(), 2u);  // without it: a new ID (a track break)
  const Reappearance on = reappear(30.0, 0.0, 15.0, 0.0);
  ASSERT_EQ(on.ids.size(), 2u);     // TERMINATED, then CONFIRMED again ...
  EXPECT_EQ(on.ids[0], on.ids[1]);  // ... with the same ID
  EXPECT_FALSE(on.id_both_in_one_message);
  // The same initial existence: re-use changes the ID, not when the track confirms.
  EXPECT_EQ(on.scans_to_reconfirm, off.scans_to_reconfirm);
}

TEST(ipda_tracker, ReinitiationExistenceConfirmsAReappearingTargetSooner) {
  const Reappearance plain = reappear(30.0, 0.0, 15.0, 0.0);
  const Reappearance seeded = reappear(30.0, 0.6, 15.0, 0.0);
  ASSERT_GE(plain.scans_to_reconfirm, 0);
  ASSERT_GE(seeded.scans_to_reconfirm, 0);
  EXPECT_LT(seeded.scans_to_reconfirm, plain.scans_to_reconfirm);
  ASSERT_EQ(seeded.ids.size(), 2u);
  EXPECT_EQ(seeded.ids[0], seeded.ids[1]);
}

TEST(ipda_tracker, ReinitiationDoesNotReuseAnIdOutsideItsGateOrWindow) {
  // 400 m off the predicted position: another vessel, not the lost one.
  const Reappearance far = reappear(30.0, 0.6, 15.0, 400.0);
  ASSERT_EQ(far.ids.size(), 2u);
  EXPECT_NE(far.ids[0], far.ids[1]);
  // Hidden for longer than the window: the lost track is forgotten.
  const Reappearance late = reappear(10.0, 0.6, 30.0, 0.0);
  ASSERT_EQ(late.ids.size(), 2u);
  EXPECT_NE(late.ids[0], late.ids[1]);
}

TEST(ipda_tracker, BadPlotsAreRejectedWithAReasonAndTheRestIsUsed) {
  Tracker tr(base_params());
  Plot nan_plot = plot_at(100.0, 100.0);
  nan_plot.north = std::numeric_limits<double>::quiet_NaN();
  Plot inf_plot = plot_at(100.0, 100.0);
  inf_plot.east = std::numeric_limits<double>::infinity();
  Plot neg_cov = plot_at(300.0, 300.0);
  neg_cov.cov_ne = {-1.0, 0.0, 0.0, 4.0};
  Plot zero_cov = plot_at(300.0, 300.0);
  zero_cov.cov_ne = {0.0, 0.0, 0.0, 0.0};
  Plot nan_cov = plot_at(300.0, 300.0);
  nan_cov.cov_ne[1] = std::numeric_limits<double>::quiet_NaN();
  const ScanResult r = tr.process(
      scan_at(0.0, {nan_plot, inf_plot, neg_cov, plot_at(-400.0, 50.0), zero_cov, nan_cov}));
  EXPECT_TRUE(r.accepted);
  ASSERT_EQ(r.rejections.size(), 5u);
  EXPECT_NE(r.rejections[0].find("plot 0"), std::string::npos);
  EXPECT_NE(r.rejections[0].find("NaN"), std::string::npos);
  EXPECT_NE(r.rejections[2].find("positive definite"), std::string::npos);
  EXPECT_EQ(r.plots_used, 1u);
  EXPECT_EQ(r.preliminary.size(), 1u);  // only the good plot started a track
}

TEST(ipda_tracker, PlotSigmasAreCheckedWhenUsed) {
  TrackerParams p = base_params();
  p.use_plot_sigmas = true;
  Tracker tr(p);
  Plot bad = plot_at(100.0, 0.0);
  bad.sigma_range = 0.0;
  const ScanResult r = tr.process(scan_at(0.0, {bad}));
  ASSERT_EQ(r.rejections.size(), 1u);
  EXPECT_NE(r.rejections[0].find("sigma_range"), std::string::npos);
}

TEST(ipda_tracker, TimeGoingBackwardsIsRejectedAndTrackingContinues) {
  Tracker tr(base_params());
  for (int k = 0; k < 12; ++k) tr.process(scan_at(10.0 + k, {plot_at(600.0 + 2.0 * k, 0.0)}));
  const size_t tracks = tr.track_count();
  ASSERT_GT(tracks, 0u);
  ScanResult back = tr.process(scan_at(5.0, {plot_at(0.0, 0.0)}));
  EXPECT_FALSE(back.accepted);
  ASSERT_EQ(back.rejections.size(), 1u);
  EXPECT_NE(back.rejections[0].find("does not advance"), std::string::npos);
  EXPECT_EQ(tr.track_count(), tracks);              // state untouched
  ScanResult same = tr.process(scan_at(21.0, {}));  // same time as the last good scan
  EXPECT_FALSE(same.accepted);
  ScanResult next = tr.process(scan_at(22.0, {plot_at(600.0 + 2.0 * 12, 0.0)}));
  EXPECT_TRUE(next.accepted);
  EXPECT_EQ(next.confirmed.size(), 1u);
}

TEST(ipda_tracker, InvalidParametersThrowNamingTheField) {
  TrackerParams p = base_params();
  p.detection_probability = 1.5;
  try {
    Tracker tr(p);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("detection_probability"), std::string::npos);
  }
  p = base_params();
  p.terminate_threshold = 0.5;
  p.confirm_threshold = 0.5;
  EXPECT_THROW(Tracker{p}, std::invalid_argument);
  p = base_params();
  p.reinit_existence = 0.95;  // a single plot in a lost gate would confirm
  try {
    Tracker tr(p);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reinit_existence"), std::string::npos);
  }
  TrackerParams q;
  EXPECT_NE(set_tracker_param(q, "gate_probability", "nan"), "");
  EXPECT_NE(set_tracker_param(q, "clutter_model", "magic"), "");
  EXPECT_NE(set_tracker_param(q, "no_such_param", "1"), "");
  EXPECT_EQ(set_tracker_param(q, "clutter_model", "nonparametric"), "");
  EXPECT_EQ(q.clutter_model, "nonparametric");
}

TEST(ipda_tracker, DefaultsOfTheTableMatchTheStruct) {
  const TrackerParams defaults;
  for (const ParamInfo& info : tracker_param_table()) {
    TrackerParams p;
    ASSERT_EQ(set_tracker_param(p, info.name, info.default_text), "") << info.name;
    EXPECT_EQ(tracker_param_text(p, info.name), tracker_param_text(defaults, info.name))
        << info.name;
  }
  EXPECT_EQ(validate_tracker_params(defaults), "");
}

TEST(ipda_tracker, SpatialIndexDoesNotChangeResults) {
  // Same scans with a fine grid and with one huge cell (every gate sees every plot).
  TrackerParams fine = base_params();
  fine.clutter_density = 2e-5;
  fine.grid_cell_m = 20.0;
  TrackerParams coarse = fine;
  coarse.grid_cell_m = 1e6;
  Tracker a(fine), b(coarse);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  std::normal_distribution<double> noise(0.0, 3.0);
  for (int k = 0; k < 25; ++k) {
    std::vector<Plot> plots;
    for (int i = 0; i < 20; ++i)
      plots.push_back(plot_at(-1500.0 + 150.0 * i + noise(rng), 300.0 + 4.0 * k + noise(rng)));
    for (int i = 0; i < 150; ++i) plots.push_back(plot_at(u(rng), u(rng)));
    const ScanResult ra = a.process(scan_at(2.0 * k, plots));
    const ScanResult rb = b.process(scan_at(2.0 * k, plots));
    ASSERT_EQ(ra.confirmed.size(), rb.confirmed.size()) << k;
    ASSERT_EQ(ra.preliminary.size(), rb.preliminary.size()) << k;
    for (size_t i = 0; i < ra.confirmed.size(); ++i) {
      EXPECT_EQ(ra.confirmed[i].id, rb.confirmed[i].id);
      EXPECT_EQ(ra.confirmed[i].x, rb.confirmed[i].x);
      EXPECT_EQ(ra.confirmed[i].existence, rb.confirmed[i].existence);
    }
  }
  EXPECT_GE(a.track_count(), 20u);
}

TEST(ipda_tracker, ClutterMapSuppressesPersistentClutterButNotAMover) {
  auto run = [](bool map) {
    TrackerParams p = base_params();
    p.clutter_map = map;
    p.clutter_map_time_constant_s = 60.0;
    Tracker tr(p);
    std::set<uint64_t> fixed_ids, moving_ids;
    // A quay-like reflector: one plot per scan somewhere on a 20 m x 20 m patch.
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> spread(-10.0, 10.0);
    for (int k = 0; k < 60; ++k) {
      std::vector<Plot> plots = {plot_at(500.0 + spread(rng), 500.0 + spread(rng)),
                                 plot_at(-300.0, -200.0 + 4.0 * k)};
      const ScanResult r = tr.process(scan_at(2.0 * k, plots));
      for (const auto& t : r.confirmed) {
        if (std::hypot(t.x(0) - 500.0, t.x(2) - 500.0) < 20.0) fixed_ids.insert(t.id);
        if (std::abs(t.x(0) + 300.0) < 20.0) moving_ids.insert(t.id);
      }
    }
    return std::make_pair(fixed_ids.size(), moving_ids.size());
  };
  const auto without = run(false);
  const auto with = run(true);
  EXPECT_EQ(without.first, 1u);  // the fixed reflector is a confirmed track without the map
  EXPECT_EQ(without.second, 1u);
  EXPECT_EQ(with.first, 0u);  // and is clutter with it
  EXPECT_EQ(with.second, 1u);
}

TEST(ipda_tracker, VisibilityModelCarriesATrackThroughAnOcclusion) {
  auto run = [](bool visibility) {
    TrackerParams p = base_params();
    p.visibility_model = visibility;
    p.visibility_loss_probability = 0.2;
    p.visibility_recovery_probability = 0.1;
    Tracker tr(p);
    std::set<uint64_t> ids;
    for (int k = 0; k < 40; ++k) {
      std::vector<Plot> plots;
      if (k < 12 || k >= 20) plots.push_back(plot_at(700.0, 100.0 + 4.0 * k));  // 8 scans hidden
      const ScanResult r = tr.process(scan_at(1.5 * k, plots));
      for (const auto& t : r.confirmed) ids.insert(t.id);
    }
    return ids.size();
  };
  EXPECT_EQ(run(false), 2u);  // plain IPDA loses it and starts a new ID
  EXPECT_EQ(run(true), 1u);
}

TEST(ipda_tracker, DuplicateTracksOnOneTargetAreMerged) {
  // Two boats side by side 25 m apart; the second closes in and its echo merges
  // with the first one's, so both tracks end up on one target.
  auto run = [](double speed_diff, double threshold) {
    TrackerParams p = base_params();
    p.merge_threshold = threshold;
    p.sigma_range_m = 2.0;
    p.sigma_bearing_deg = 0.1;
    p.merge_speed_diff_mps = speed_diff;
    Tracker tr(p);
    size_t merged = 0, terminated = 0;
    std::set<uint64_t> confirmed_ids;
    for (int k = 0; k < 45; ++k) {
      std::vector<Plot> plots = {plot_at(400.0, 3.0 * k, 2.0, 0.1)};
      if (k < 10)
        plots.push_back(plot_at(425.0, 3.0 * k, 2.0, 0.1));
      else if (k < 20)
        plots.push_back(plot_at(425.0 - 2.5 * (k - 10), 3.0 * k, 2.0, 0.1));
      const ScanResult r = tr.process(scan_at(k, plots));
      merged += r.tracks_merged;
      terminated += r.terminated.size();
      for (const auto& t : r.confirmed) confirmed_ids.insert(t.id);
    }
    EXPECT_EQ(confirmed_ids.size(), 2u);
    return std::make_tuple(merged, terminated, tr.track_count());
  };
  const auto [merged, terminated, left] = run(1.5, 7.78);
  EXPECT_EQ(merged, 1u);
  EXPECT_EQ(terminated, 1u);  // the merged-away confirmed track is reported TERMINATED once
  EXPECT_EQ(left, 1u);
  const auto [merged_off, terminated_off, left_off] = run(0.0, 0.0);  // merging off
  EXPECT_EQ(merged_off, 0u);
  EXPECT_EQ(terminated_off, 0u);
  EXPECT_EQ(left_off, 2u);
}

TEST(ipda_tracker, NonParametricClutterRuns) {
  TrackerParams p = base_params();
  p.clutter_model = "nonparametric";
  Tracker tr(p);
  size_t confirmed = 0;
  for (int k = 0; k < 20; ++k)
    confirmed =
        tr.process(scan_at(k, {plot_at(900.0, 3.0 * k), plot_at(-900.0, 50.0)})).confirmed.size();
  EXPECT_GE(confirmed, 1u);
}

namespace {

// Scans until the single target (one plot per scan, straight line, no clutter) is confirmed.
int scans_to_confirm(const TrackerParams& p) {
  Tracker tr(p);
  for (int k = 0; k < 40; ++k) {
    if (!tr.process(scan_at(k, {plot_at(900.0, 3.0 * k)})).confirmed.empty()) return k + 1;
  }
  return 1000;
}

TrackerParams window_params(double area) {
  TrackerParams p = base_params();
  p.clutter_model = "nonparametric";
  p.initial_existence = 0.02;
  p.clutter_window_area_m2 = area;
  return p;
}

// Existence of the target's track after scan `last`, where that scan also carries `extra`.
double existence_after(const TrackerParams& p, int last, const std::vector<Plot>& extra) {
  Tracker tr(p);
  ScanResult r;
  for (int k = 0; k <= last; ++k) {
    std::vector<Plot> plots{plot_at(900.0, 3.0 * k)};
    if (k == last) plots.insert(plots.end(), extra.begin(), extra.end());
    r = tr.process(scan_at(k, plots));
  }
  const TrackEstimate* t = find_any(r, 1);
  return t ? t->existence : -1.0;
}

}  // namespace

TEST(ipda_tracker, ClutterWindowConfirmsAnIsolatedTargetSooner) {
  // The gate's own m/V caps one plot's likelihood ratio near P_D gamma / 2; with a window much
  // larger than the shrunk gate the same plot is strong evidence.
  const int gate_only = scans_to_confirm(window_params(0.0));
  const int window = scans_to_confirm(window_params(2e4));
  EXPECT_LT(window, gate_only);
  EXPECT_LE(window, 5);
}

TEST(ipda_tracker, ClutterWindowCountsPlotsOutsideTheGate) {
  // Five plots 50-65 m from the target: outside its gate, inside a window of radius 80 m.
  const int last = 3;
  const double e = 3.0 * last;
  const std::vector<Plot> burst{plot_at(950.0, e), plot_at(850.0, e), plot_at(900.0, e + 50.0),
                                plot_at(900.0, e - 50.0), plot_at(940.0, e + 50.0)};
  const TrackerParams off = window_params(0.0), on = window_params(2e4);
  // Without the window the track does not see them ...
  EXPECT_DOUBLE_EQ(existence_after(off, last, burst), existence_after(off, last, {}));
  // ... with it they are clutter evidence: the target's plot counts for less.
  const double quiet = existence_after(on, last, {}), busy = existence_after(on, last, burst);
  ASSERT_GT(busy, 0.0);
  EXPECT_LT(busy, quiet);
}

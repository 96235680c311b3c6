// Simulation tests of the IPDA core with the plot-level Simrad 4G model (issue 5 acceptance):
// targets at 1-5 km are confirmed within a documented number of scans, and a 30-minute
// clutter-only run at the model's default clutter level gives no confirmed track. Parameters:
// the committed set for the simulated radar, configs/tracking/simrad4g-sim.yaml.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <vector>

#include "sim_harness.hpp"

namespace pelorus::ipda {
namespace {

using sim::Mover;

// Documented in plugins/ipda/README.md: at least 90 % of the targets at 1-5 km are confirmed
// by scan 8 (22.4 s at 2.8 s per scan) and every one by scan 15 (42 s). A single-point start
// needs >= 3 scans (r0 0.2 -> P_C 0.95); a miss (P_D 0.9) or a plot far out in the 140 m
// cross-range noise at 3-5 km delays it.
constexpr int kScansFor90Percent = 8;
constexpr int kMaxScansToConfirm = 15;

TrackerParams params() {
  return sim::simrad4g_params(IPDA_SIM_CONFIG);
}

TEST(IpdaSim, TargetsAt1To5kmConfirmedWithinDocumentedScans) {
  int worst = 0, runs = 0, sum = 0, within = 0;
  std::vector<int> hist(31, 0);
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    for (int km = 1; km <= 5; ++km) {
      for (int b = 0; b < 4; ++b) {
        const double brg = (30.0 + 90.0 * b) * std::numbers::pi / 180.0;
        Mover own{0, 0, 5.0, 0.0, 8, 3};  // 10 kn north
        Mover tgt;
        tgt.north = km * 1000.0 * std::cos(brg);
        tgt.east = km * 1000.0 * std::sin(brg);
        tgt.vn = -3.0 * std::sin(brg);  // 3 m/s across the line of sight
        tgt.ve = 3.0 * std::cos(brg);
        radar_simrad::PlotSimConfig rc;  // model defaults: P_D 0.9, 0.01 clutter/km^2
        rc.seed = seed * 1000 + static_cast<uint64_t>(km * 10 + b);
        sim::Runner run(params(), rc, own, {tgt});
        int confirmed_at = -1;
        for (int k = 1; k <= 30; ++k) {
          const ScanResult& r = run.step();
          for (const auto& e : r.confirmed) {
            // Any confirmed track away from the target is a false one.
            ASSERT_LT(std::hypot(e.x(0) - run.target_now(0).north, e.x(2) - run.target_now(0).east),
                      500.0)
                << "false confirmed track, seed " << seed << " range " << km << " km";
          }
          if (confirmed_at < 0 && sim::nearest(r.confirmed, run.target_now(0), 500.0)) {
            confirmed_at = k;
          }
        }
        ASSERT_GT(confirmed_at, 0) << "never confirmed: " << km << " km, bearing index " << b;
        EXPECT_LE(confirmed_at, kMaxScansToConfirm)
            << km << " km, bearing index " << b << ", seed " << seed;
        worst = std::max(worst, confirmed_at);
        within += confirmed_at <= kScansFor90Percent ? 1 : 0;
        ++hist[confirmed_at];
        sum += confirmed_at;
        ++runs;
      }
    }
  }
  EXPECT_GE(within * 10, runs * 9) << within << " of " << runs << " by scan " << kScansFor90Percent;
  std::printf("confirmation scan: mean %.2f, worst %d, %d of %d by scan %d; histogram:",
              static_cast<double>(sum) / runs, worst, within, runs, kScansFor90Percent);
  for (int k = 1; k <= worst; ++k) std::printf(" %d:%d", k, hist[k]);
  std::printf("\n");
}

TEST(IpdaSim, NoFalseConfirmedTrackIn30MinutesOfClutter) {
  // No other vessel (plugins/ipda/test/data/clutter_only.yaml is the same scenario for
  // `pelorus run`): own ship at 10 kn, the plot model's default clutter, 643 scans.
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    radar_simrad::PlotSimConfig rc;
    rc.seed = seed;
    sim::Runner run(params(), rc, Mover{0, 0, 5.0, 0.0, 8, 3}, {});
    size_t plots = 0, max_prelim = 0;
    const int scans = static_cast<int>(30 * 60 / 2.8) + 1;
    for (int k = 0; k < scans; ++k) {
      const ScanResult& r = run.step();
      plots += run.last_plots();
      max_prelim = std::max(max_prelim, r.preliminary.size());
      ASSERT_TRUE(r.confirmed.empty())
          << "seed " << seed << ": false confirmed track at t = " << run.now_s() << " s";
    }
    // The run must actually contain clutter, or the test proves nothing.
    EXPECT_GT(plots, static_cast<size_t>(scans) * 10);
    std::printf("seed %llu: %zu clutter plots in %d scans, max %zu preliminary tracks\n",
                static_cast<unsigned long long>(seed), plots, scans, max_prelim);
  }
}

}  // namespace
}  // namespace pelorus::ipda

// Simulator -> 4G encoder -> decoder -> plot extractor, and the extractor / plot model alone.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"
#include "pelorus/radar_simrad/radar_sim.hpp"
#include "pelorus/radar_simrad/stream.hpp"

using namespace pelorus::radar_simrad;
constexpr double kDeg = std::numbers::pi / 180.0;

namespace {

struct SimRun {
  std::vector<std::vector<Plot>> scans;
  uint64_t datagrams = 0;
  RejectCounters rejects;
};

// Own ship at the origin heading `own_heading` moving at `own_speed` north; everything goes
// through real datagrams.
SimRun simulate(SpokeSimConfig sc, const std::vector<SimTarget>& targets, double seconds,
                ExtractorConfig ec = {}, double own_heading = 0.3, double own_speed = 5.0) {
  SpokeSimulator sim(sc);
  OwnMotion own;
  own.pose = {0, 0, own_heading};
  own.v_north_mps = own_speed * std::cos(own_heading);
  own.v_east_mps = own_speed * std::sin(own_heading);
  own.yaw_rate_radps = 0.01;
  sim.set_own(own);
  sim.set_targets(0, targets);
  sim.start(0);
  PlotExtractor ex(ec);
  RevolutionTracker revs;
  SimRun run;
  std::vector<uint8_t> bytes;
  SpokeFrame frame;
  uint8_t samples[kSamplesPerSpoke];
  bool first = true;
  sim.render_until(
      int64_t(seconds * 1e9), [&](std::span<const SpokeIn> lines, std::span<const int64_t> stamps) {
        bytes.clear();
        encode_spoke_frame(lines, HeaderVariant::kGen3Plus, bytes);
        ++run.datagrams;
        ASSERT_FALSE(decode_spoke_frame(bytes, HeaderVariant::kAuto, frame, run.rejects));
        ASSERT_EQ(frame.count, lines.size());
        for (uint32_t i = 0; i < frame.count; ++i) {
          const Spoke& s = frame.spokes[i];
          if (revs.add(s.spoke_index(), stamps[i]) && !first)
            run.scans.push_back(ex.finish_revolution());
          first = false;
          unpack_samples(s.data, samples, 17);
          SpokeData sd;
          sd.stamp_ns = stamps[i];
          sd.index = s.spoke_index();
          sd.pose = own.at(stamps[i]);
          // Bearing from the radar's own heading field, as the 4G sends it.
          ASSERT_TRUE(s.heading_valid);
          sd.bearing_rad = s.bearing_index() * 2 * std::numbers::pi / kSpokesPerRev;
          sd.range_m = s.range_m;
          sd.samples = samples;
          sd.count = kSamplesPerSpoke;
          ex.add_spoke(sd);
        }
      });
  return run;
}

const Plot* nearest(const std::vector<Plot>& plots, double n, double e) {
  const Plot* best = nullptr;
  double bd = 1e18;
  for (auto& p : plots) {
    const double d = std::hypot(p.north_m - n, p.east_m - e);
    if (d < bd) bd = d, best = &p;
  }
  return best;
}

}  // namespace

TEST(radar_roundtrip, RecoversTargetAcrossFourGRangeSettings) {
  // The 4G range settings seen in 4g-ranges-mixed (m), short to long.
  for (double range : {1346.0, 2693.0, 5655.0, 10752.0, 22208.0, 44416.0, 72704.0}) {
    SpokeSimConfig sc;
    sc.range_m = range;
    sc.sea_state = 1;
    sc.p_d = 1.0;
    sc.seed = 7;
    // Beyond ~15 km a 20 m boat is too weak for 4-bit video; use a ship there (40 x 12 m).
    const double r_true = std::min(0.6 * range, 30000.0);
    const double b_true = 70 * kDeg;
    SimTarget t{1, r_true * std::cos(b_true),   r_true * std::sin(b_true), 1.0, 0,
                0, range > 20000 ? 60.0 : 20.0, range > 20000 ? 14.0 : 6.0};
    SimRun run = simulate(sc, {t}, 2.05 * 2.8);  // two complete scans
    EXPECT_EQ(run.rejects.total(), 0u);
    ASSERT_GE(run.scans.size(), 2u) << range;
    for (size_t k = 0; k < run.scans.size(); ++k) {
      const auto& plots = run.scans[k];
      const Plot* p = nearest(plots, t.north_m, t.east_m);
      ASSERT_NE(p, nullptr) << "range setting " << range << " scan " << k;
      const double r = std::hypot(t.north_m - p->sensor_north_m, t.east_m - p->sensor_east_m);
      const double b = std::atan2(t.east_m - p->sensor_east_m, t.north_m - p->sensor_north_m);
      // Within the stated measurement noise: 2 sigma_r (20 m) plus half a cell, 2 sigma_theta.
      EXPECT_LT(std::abs(p->range_m - r), 2 * 20.0 + 0.5 * range / 1024) << range;
      EXPECT_LT(std::abs(wrap_pi(p->bearing_rad - b)), 2 * 2.3 * kDeg) << range;
      EXPECT_NEAR(p->sigma_range_m, 20.0, 1e-12);
      // Few false plots at sea state 1.
      EXPECT_LE(plots.size(), 6u) << range;
    }
  }
}

TEST(radar_roundtrip, SmallBoatAtEightNauticalMilesOnTwelveMileRange) {
  SpokeSimConfig sc;  // defaults: 12 NM range setting, 2.8 s, sea state 2
  sc.p_d = 1.0;
  const double r = 8 * 1852.0, b = -40 * kDeg;
  SimTarget t{1, r * std::cos(b), r * std::sin(b), 0.4, 0, 0, 10, 4};
  SimRun run = simulate(sc, {t}, 1.05 * 2.8);
  ASSERT_FALSE(run.scans.empty());
  const Plot* p = nearest(run.scans[0], t.north_m, t.east_m);
  ASSERT_NE(p, nullptr);
  EXPECT_LT(
      std::abs(p->range_m - std::hypot(t.north_m - p->sensor_north_m, t.east_m - p->sensor_east_m)),
      2 * 20.0 + 0.5 * 22224 / 1024);
}

TEST(radar_roundtrip, JitterReproducesThePapersPlotNoise) {
  SpokeSimConfig sc;
  sc.range_m = 5655;
  sc.sea_state = 0;
  sc.p_d = 1.0;
  sc.range_jitter_m = 20;
  sc.bearing_jitter_rad = 2.3 * kDeg;
  // Targets 30 deg apart (a strong echo is smeared over ~12 deg by the beam, so closer ones
  // merge into one blob) give many independent draws per revolution.
  std::vector<SimTarget> ts;
  for (int i = 0; i < 12; ++i) {
    const double b = (15 + i * 30) * kDeg;
    ts.push_back({uint32_t(i + 1), 3000 * std::cos(b), 3000 * std::sin(b), 0, 0, 0, 10, 4});
  }
  SimRun run = simulate(sc, ts, 6.05 * 2.8, {}, 0.0, 0.0);
  ASSERT_EQ(run.scans.size(), 6u);
  double sr = 0, sb = 0;
  int n = 0;
  for (auto& scan : run.scans)
    for (auto& t : ts) {
      const Plot* p = nearest(scan, t.north_m, t.east_m);
      ASSERT_NE(p, nullptr);
      sr += std::pow(p->range_m - 3000, 2);
      sb += std::pow(wrap_pi(p->bearing_rad - std::atan2(t.east_m, t.north_m)), 2);
      ++n;
    }
  // 72 draws: the sample sigma is within ~25 % of the configured one.
  EXPECT_NEAR(std::sqrt(sr / n), 20.0, 5.0);
  EXPECT_NEAR(std::sqrt(sb / n), 2.3 * kDeg, 0.6 * kDeg);
}

TEST(radar_roundtrip, DetectionProbabilityAndSeedDeterminism) {
  SpokeSimConfig sc;
  sc.range_m = 5655;
  sc.sea_state = 0;
  sc.p_d = 0.5;
  sc.seed = 12;  // 5 of 8 scans detected (seed 11 happens to detect all 8 with the noise table)
  SimTarget t{1, 3000, 1000, 0, 0, 0, 20, 6};
  SimRun a = simulate(sc, {t}, 8.05 * 2.8);
  SimRun b = simulate(sc, {t}, 8.05 * 2.8);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  int hits = 0;
  for (size_t k = 0; k < a.scans.size(); ++k) {
    ASSERT_EQ(a.scans[k].size(), b.scans[k].size());
    for (size_t i = 0; i < a.scans[k].size(); ++i)
      EXPECT_EQ(a.scans[k][i].range_m, b.scans[k][i].range_m);
    const Plot* p = nearest(a.scans[k], t.north_m, t.east_m);
    if (p && std::hypot(p->north_m - t.north_m, p->east_m - t.east_m) < 100) ++hits;
  }
  // p_d = 0.5 over 8 scans: some detected, some missed (seed fixed, so this is exact).
  EXPECT_GT(hits, 1);
  EXPECT_LT(hits, int(a.scans.size()));
}

TEST(radar_roundtrip, SeaClutterGrowsWithSeaState) {
  ExtractorConfig thr;
  thr.detector = ExtractorConfig::Detector::kThreshold;
  size_t prev = 0;
  for (double ss : {1.0, 3.0, 5.0}) {
    SpokeSimConfig sc;
    sc.range_m = 2693;
    sc.sea_state = ss;
    sc.seed = 5;
    SimRun run = simulate(sc, {}, 1.05 * 2.8, thr);
    ASSERT_FALSE(run.scans.empty());
    size_t n = 0;
    for (auto& s : run.scans) n += s.size();
    EXPECT_GE(n, prev) << ss;
    prev = n;
  }
  EXPECT_GT(prev, 20u);  // sea state 5 with a bare threshold: lots of clutter plots
}

TEST(radar_roundtrip, LandIsPaintedAndMasked) {
  Polygon island;
  island.pts = {{1500, -300}, {1500, 300}, {2000, 300}, {2000, -300}};
  SpokeSimConfig sc;
  sc.range_m = 2693;
  sc.sea_state = 0;
  sc.land = {island};
  ExtractorConfig no_mask;
  no_mask.max_extent_range_m = 1e9;  // keep the island's long echo as a plot
  SimRun painted = simulate(sc, {}, 1.05 * 2.8, no_mask, 0.0, 0.0);
  ASSERT_FALSE(painted.scans.empty());
  const Plot* p = nearest(painted.scans.back(), 1750, 0);
  ASSERT_NE(p, nullptr);
  EXPECT_LT(std::hypot(p->north_m - 1750, p->east_m), 300);
  ExtractorConfig masked;
  masked.land = {island};
  SimRun clean = simulate(sc, {}, 1.05 * 2.8, masked, 0.0, 0.0);
  island.update_bounds();
  for (auto& pl : clean.scans.back()) {
    EXPECT_FALSE(island.contains(pl.north_m, pl.east_m));
    // The margins also remove the beam-smeared fringe around the coast.
    EXPECT_GT(island.distance_to_edge(pl.north_m, pl.east_m), 100.0);
  }
  ExtractorConfig exact = masked;
  exact.land_margin_m = 0;
  exact.land_margin_rad = 0;
  SimRun fringe = simulate(sc, {}, 1.05 * 2.8, exact, 0.0, 0.0);
  size_t near_coast = 0;
  for (auto& pl : fringe.scans.back())
    near_coast += island.distance_to_edge(pl.north_m, pl.east_m) < 200;
  EXPECT_GT(near_coast, 0u);  // without margins the smear outside the chart shows up
}

// A charted coastline has thousands of vertices; the extractor then masks through a raster.
// Its answers match the exact polygon tests except within a cell of the boundaries, the
// coast's echoes are masked, and a vessel next to the coast is still detected, where the
// exact mask puts it.
TEST(radar_roundtrip, LandRasterMatchesTheExactMask) {
  Polygon coast;  // a wavy island of 3000 vertices, radius 250 +- 10 m around (1750, 0)
  for (int k = 0; k < 3000; ++k) {
    const double a = 2 * std::numbers::pi * k / 3000, rr = 250 + 10 * std::sin(40 * a);
    coast.pts.push_back({1750 + rr * std::cos(a), rr * std::sin(a)});
  }
  coast.update_bounds();
  LandRaster raster;
  ASSERT_TRUE(raster.build({coast}, 30.0, 5.0));
  const double slack = raster.cell_m() * 0.75;
  int checked = 0;
  for (double n = 1400; n <= 2100; n += 7.7)
    for (double e = -350; e <= 350; e += 9.1) {
      const double d = coast.distance_to_edge(n, e);
      const bool in = coast.contains(n, e);
      if (d > slack) {
        EXPECT_EQ(raster.inside(n, e), in) << n << ", " << e;
        ++checked;
      }
      if (std::abs(d - 30.0) > slack && !in) {
        EXPECT_EQ(raster.near(n, e), d <= 30.0) << n << ", " << e;
      }
    }
  EXPECT_GT(checked, 5000);
  EXPECT_FALSE(raster.near(0, 0));  // far outside the raster: water
  EXPECT_FALSE(raster.inside(1e9, 0));

  SpokeSimConfig sc;
  sc.range_m = 2693;
  sc.sea_state = 0;
  sc.land = {coast};
  SimTarget boat{1, 1750, 400, 0, 0, 0, 14, 6};  // 140 m east of the shore
  ExtractorConfig via_raster;
  via_raster.land = {coast};
  ExtractorConfig exact = via_raster;
  exact.land_raster_min_vertices = 1u << 30;  // polygon by polygon
  SimRun a = simulate(sc, {boat}, 1.05 * 2.8, via_raster, 0.0, 0.0);
  SimRun b = simulate(sc, {boat}, 1.05 * 2.8, exact, 0.0, 0.0);
  ASSERT_FALSE(a.scans.empty());
  ASSERT_EQ(a.scans.back().size(), b.scans.back().size());
  for (const auto& pl : a.scans.back())
    EXPECT_GT(coast.distance_to_edge(pl.north_m, pl.east_m), 60.0);
  // The vessel is still seen (the bearing margin trims the coast side of its beam smear, which
  // pulls the plot's centroid seaward) and where the exact mask puts it.
  const Plot* p = nearest(a.scans.back(), boat.north_m, boat.east_m);
  const Plot* q = nearest(b.scans.back(), boat.north_m, boat.east_m);
  ASSERT_NE(p, nullptr);
  ASSERT_NE(q, nullptr);
  EXPECT_LT(std::hypot(p->north_m - boat.north_m, p->east_m - boat.east_m), 100.0);
  EXPECT_LT(std::hypot(p->north_m - q->north_m, p->east_m - q->east_m), 5.0);
}

// ---- extractor alone -----------------------------------------------------------------------

namespace {
SpokeData spoke(uint32_t idx, const uint8_t* s, double range = 1024.0) {
  SpokeData d;
  d.index = idx;
  d.bearing_rad = idx * 2 * std::numbers::pi / 2048;
  d.range_m = range;
  d.samples = s;
  d.count = 1024;
  d.stamp_ns = int64_t(idx) * 1'000'000;
  return d;
}
}  // namespace

TEST(radar_extractor, BlobAcrossSeamIsOnePlot) {
  ExtractorConfig c;
  c.detector = ExtractorConfig::Detector::kThreshold;
  PlotExtractor ex(c);
  std::vector<uint8_t> empty(1024, 0), echo(1024, 0);
  for (int k = 500; k < 505; ++k) echo[k] = 200;
  for (uint32_t i = 0; i < 2048; ++i) {
    const bool on = i < 3 || i > 2044;
    ex.add_spoke(spoke(i, on ? echo.data() : empty.data()));
  }
  auto plots = ex.finish_revolution();
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_NEAR(plots[0].range_m, 502.5, 0.01);  // cells 500..504, 1 m each, centres at +0.5
  EXPECT_NEAR(wrap_pi(plots[0].bearing_rad), 0.0, 0.5 * 2 * std::numbers::pi / 2048 + 1e-9);
  EXPECT_EQ(plots[0].cells, 30u);
  // Converted covariance is J diag(sr^2, st^2) J^T.
  const double r = plots[0].range_m, th = plots[0].bearing_rad, st = 2.3 * kDeg;
  EXPECT_NEAR(plots[0].cov_ne[0],
              400 * std::cos(th) * std::cos(th) + r * r * st * st * std::sin(th) * std::sin(th),
              1e-6);
  EXPECT_NEAR(plots[0].cov_ne[3],
              400 * std::sin(th) * std::sin(th) + r * r * st * st * std::cos(th) * std::cos(th),
              1e-6);
}

TEST(radar_extractor, MainBangSeparateTargetsAndCfarPlateau) {
  ExtractorConfig c;  // CA-CFAR, 40 m blanking; 10 m cells here
  PlotExtractor ex(c);
  std::vector<uint8_t> s(1024, 0);
  for (int k = 0; k < 3; ++k) s[k] = 255;       // main bang (0..30 m)
  for (int k = 300; k < 304; ++k) s[k] = 204;   // target A
  for (int k = 600; k < 604; ++k) s[k] = 204;   // target B, same spokes
  for (int k = 750; k < 1000; ++k) s[k] = 170;  // 2.5 km plateau: CFAR suppresses its inside
  std::vector<uint8_t> empty(1024, 0);
  for (uint32_t i = 0; i < 2048; ++i)
    ex.add_spoke(spoke(i, (i >= 100 && i < 104) ? s.data() : empty.data(), 10240.0));
  auto plots = ex.finish_revolution();
  int a = 0, b = 0, bang = 0, inner = 0;
  for (auto& p : plots) {
    if (std::abs(p.range_m - 3025) < 30) ++a;
    if (std::abs(p.range_m - 6025) < 30) ++b;
    if (p.range_m < 40) ++bang;
    if (p.range_m > 7800 && p.range_m < 9700) ++inner;
  }
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 1);
  EXPECT_EQ(bang, 0);
  EXPECT_EQ(inner, 0);
  // The same video through a bare threshold reports the plateau as one echo (too long in range
  // to be a vessel, so it is dropped by the extent limit) and still no main bang.
  ExtractorConfig t;
  t.detector = ExtractorConfig::Detector::kThreshold;
  PlotExtractor ex2(t);
  for (uint32_t i = 0; i < 2048; ++i)
    ex2.add_spoke(spoke(i, (i >= 100 && i < 104) ? s.data() : empty.data(), 10240.0));
  EXPECT_EQ(ex2.finish_revolution().size(), 2u);
}

TEST(radar_extractor, OwnShipMotionCompensatedPerSpoke) {
  // The same fixed point seen from a moving antenna: each spoke carries its own pose, so the
  // plot lands on the point although the antenna moves 0.5 m per spoke.
  ExtractorConfig c;
  c.detector = ExtractorConfig::Detector::kThreshold;
  PlotExtractor ex(c);
  const double pn = 400, pe = 600;
  std::vector<std::vector<uint8_t>> lines;
  for (uint32_t i = 0; i < 2048; ++i) {
    SpokeData d;
    d.index = i;
    d.stamp_ns = int64_t(i) * 1'367'000;
    d.pose = {double(i) * 0.5, 0, 0};
    d.bearing_rad = i * 2 * std::numbers::pi / 2048;
    d.range_m = 1024;
    std::vector<uint8_t> s(1024, 0);
    const double r = std::hypot(pn - d.pose.north_m, pe - d.pose.east_m);
    const double b = std::atan2(pe - d.pose.east_m, pn - d.pose.north_m);
    if (std::abs(wrap_pi(d.bearing_rad - b)) < 0.01)
      s[size_t(r) - 1] = s[size_t(r)] = s[size_t(r) + 1] = 255;
    lines.push_back(s);
    d.samples = lines.back().data();
    d.count = 1024;
    ex.add_spoke(d);
  }
  auto plots = ex.finish_revolution();
  ASSERT_EQ(plots.size(), 1u);
  EXPECT_NEAR(plots[0].north_m, pn, 2.0);
  EXPECT_NEAR(plots[0].east_m, pe, 2.0);
}

TEST(radar_plotsim, StatisticsMatchConfiguration) {
  PlotSimConfig c;
  c.p_d = 0.8;
  c.clutter_per_km2 = 0.01;
  c.max_range_m = 10000;
  c.seed = 3;
  PlotSimulator sim(c);
  SimTarget t{1, 4000, 3000, 0, 0, 0, 20, 6};
  const double r_true = 5000, b_true = std::atan2(3000.0, 4000.0);
  int det = 0, clutter = 0;
  double sr = 0, sb = 0;
  const int scans = 2000;
  for (int k = 0; k < scans; ++k) {
    auto plots = sim.scan(k, Pose{}, std::span(&t, 1));
    for (auto& p : plots) {
      if (p.amplitude == 1.0) {
        ++det;
        sr += (p.range_m - r_true) * (p.range_m - r_true);
        sb += wrap_pi(p.bearing_rad - b_true) * wrap_pi(p.bearing_rad - b_true);
      } else {
        ++clutter;
        EXPECT_LE(p.range_m, c.max_range_m);
        EXPECT_GE(p.range_m, c.min_range_m);
      }
    }
  }
  EXPECT_NEAR(double(det) / scans, 0.8, 0.03);
  EXPECT_NEAR(std::sqrt(sr / det), 20.0, 1.5);
  EXPECT_NEAR(std::sqrt(sb / det), 2.3 * kDeg, 0.15 * kDeg);
  const double expect_clutter = 0.01 * std::numbers::pi * (1e8 - 2500) * 1e-6 * scans;
  EXPECT_NEAR(clutter, expect_clutter, 4 * std::sqrt(expect_clutter));
  // Target out of range: never detected.
  SimTarget far{2, 20000, 0, 0, 0, 0, 20, 6};
  for (int k = 0; k < 50; ++k)
    for (auto& p : sim.scan(k, Pose{}, std::span(&far, 1))) EXPECT_NE(p.amplitude, 1.0);
}

// ---- robustness knobs ---------------------------------------------------------------------

namespace {
int plots_near(const std::vector<Plot>& plots, double n, double e, double gate) {
  int k = 0;
  for (auto& p : plots) k += std::hypot(p.north_m - n, p.east_m - e) < gate;
  return k;
}
}  // namespace

TEST(radar_knobs, ParseTrackLoss) {
  auto l = parse_track_loss("1:300:60, 0:10.5:2");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0].target_id, 1u);
  EXPECT_EQ(l[0].start_ns, 300'000'000'000);
  EXPECT_EQ(l[0].end_ns, 360'000'000'000);
  EXPECT_TRUE(l[1].covers(7, 11'000'000'000));   // id 0 = every target
  EXPECT_FALSE(l[1].covers(7, 12'500'000'000));  // end is exclusive
  EXPECT_TRUE(parse_track_loss("").empty());
  for (const char* bad : {"1:300", "a:1:2", "1:-3:4", "1.5:0:1", "1:2:3:4"})
    EXPECT_THROW(parse_track_loss(bad), std::invalid_argument) << bad;
}

TEST(radar_knobs, SpokeTrackLossDropsReturnsOnlyInTheWindow) {
  SpokeSimConfig sc;
  sc.range_m = 5655;
  sc.sea_state = 0;
  sc.p_d = 1.0;
  sc.seed = 4;
  // Scans are 2.8 s; the window covers the (whole) revolutions 2 and 3 of target 1 only.
  sc.track_loss = parse_track_loss("1:5.6:5.6");
  SimTarget a{1, 3000, 1000, 0, 0, 0, 20, 6}, b{2, -2000, -1500, 0, 0, 0, 20, 6};
  SimRun run = simulate(sc, {a, b}, 7.05 * 2.8, {}, 0.0, 0.0);
  ASSERT_EQ(run.scans.size(), 7u);
  for (size_t k = 0; k < run.scans.size(); ++k) {
    const bool lost = k == 2 || k == 3;
    EXPECT_EQ(plots_near(run.scans[k], a.north_m, a.east_m, 100), lost ? 0 : 1) << "scan " << k;
    EXPECT_EQ(plots_near(run.scans[k], b.north_m, b.east_m, 100), 1) << "scan " << k;
  }
}

TEST(radar_knobs, SpokeFalseEchoesPersistAndLeaveTheRestUnchanged) {
  SpokeSimConfig sc;
  sc.range_m = 5655;
  sc.sea_state = 0;
  sc.p_d = 1.0;
  sc.seed = 9;
  SimTarget a{1, 3000, 1000, 0, 0, 0, 20, 6};
  SimRun base = simulate(sc, {a}, 8.05 * 2.8, {}, 0.0, 0.0);
  sc.false_echoes.per_scan = 2.0;
  sc.false_echoes.scans = 3;
  sc.false_echoes.min_range_m = 500;
  SimRun run = simulate(sc, {a}, 8.05 * 2.8, {}, 0.0, 0.0);
  ASSERT_EQ(run.scans.size(), base.scans.size());
  // Same seed: the target's plot is bit-identical with the knob on (separate random stream).
  size_t extra = 0;
  for (size_t k = 0; k < run.scans.size(); ++k) {
    const Plot* p0 = nearest(base.scans[k], a.north_m, a.east_m);
    const Plot* p1 = nearest(run.scans[k], a.north_m, a.east_m);
    ASSERT_TRUE(p0 && p1);
    EXPECT_EQ(p0->range_m, p1->range_m);
    extra += run.scans[k].size() - base.scans[k].size();
  }
  // ~2 new echoes per scan alive for 3 scans: ~6 spurious plots per scan in steady state
  // (fewer in the first two scans; nearby echoes can merge into one blob).
  EXPECT_GT(extra, 2.0 * run.scans.size());
  EXPECT_LT(extra, 10.0 * run.scans.size());
  // Persistence: some spurious plot repeats at the same place in the next scan.
  int repeats = 0;
  for (size_t k = 1; k < run.scans.size(); ++k)
    for (auto& p : run.scans[k])
      if (std::hypot(p.north_m - a.north_m, p.east_m - a.east_m) > 100 &&
          plots_near(run.scans[k - 1], p.north_m, p.east_m, 30) > 0)
        ++repeats;
  EXPECT_GT(repeats, int(run.scans.size()));
}

TEST(radar_knobs, PlotModelTrackLossFalsePlotsAndNoiseScale) {
  PlotSimConfig c;
  c.p_d = 1.0;
  c.clutter_per_km2 = 0.0;
  c.max_range_m = 10000;
  c.seed = 5;
  c.track_loss = parse_track_loss("1:100:50");
  PlotSimulator sim(c);
  SimTarget t{1, 4000, 3000, 0, 0, 0, 20, 6};
  for (int s = 0; s < 200; ++s) {
    const int64_t ns = int64_t(s) * 1'000'000'000;
    auto plots = sim.scan(ns, Pose{}, std::span(&t, 1));
    EXPECT_EQ(plots.size(), (s >= 100 && s < 150) ? 0u : 1u) << s;
  }
  // False plots at the configured rate: 3 new per scan, each lasting 4 scans -> 12 per scan.
  c.track_loss.clear();
  c.false_echoes.per_scan = 3.0;
  c.false_echoes.scans = 4;
  c.false_echoes.min_range_m = 1000;
  c.false_echoes.max_range_m = 5000;
  PlotSimulator fs(c);
  const int scans = 1000;
  double n_false = 0;
  for (int s = 0; s < scans; ++s)
    for (auto& p : fs.scan(s, Pose{}, std::span(&t, 1)))
      if (p.amplitude != 1.0) {
        ++n_false;
        EXPECT_GT(p.range_m, 1000 - 4 * 20.0);
        EXPECT_LT(p.range_m, 5000 + 4 * 20.0);
      }
  const double expect = 3.0 * 4 * scans - 3.0 * 6;  // the first 3 scans have fewer alive
  EXPECT_NEAR(n_false, expect, 4 * std::sqrt(3.0 * scans) * 4);
  // Noise scale: the measured spread doubles, the reported sigma stays the nominal one.
  auto spread = [&](double scale) {
    PlotSimConfig q;
    q.p_d = 1.0;
    q.clutter_per_km2 = 0.0;
    q.noise_scale = scale;
    q.seed = 8;
    PlotSimulator ps(q);
    double sr = 0;
    int n = 0;
    for (int s = 0; s < 2000; ++s)
      for (auto& p : ps.scan(s, Pose{}, std::span(&t, 1))) {
        sr += (p.range_m - 5000) * (p.range_m - 5000);
        ++n;
        EXPECT_EQ(p.sigma_range_m, q.sigma_range_m);
      }
    return std::sqrt(sr / n);
  };
  EXPECT_NEAR(spread(1.0), 20.0, 1.5);
  EXPECT_NEAR(spread(2.0), 40.0, 3.0);
  EXPECT_NEAR(spread(0.0), 0.0, 1e-9);
}

TEST(radar_sim, NoiseTableKeepsTheNoiseStatistics) {
  // Theoretical level distribution of receiver noise alone (exponential power, 4-bit log video).
  auto cdf = [](int k) { return 1.0 - std::exp(-std::pow(10.0, (3.0 + 2.5 * k) / 10.0)); };
  for (uint32_t table : {0u, 1u << 20}) {
    SpokeSimConfig sc;
    sc.range_m = 5655;
    sc.sea_state = 0;
    sc.seed = 21;
    sc.noise_table_size = table;
    SpokeSimulator sim(sc);
    sim.set_targets(0, {});
    sim.start(0);
    std::array<double, 16> hist{};
    double cells = 0;
    size_t same_as_previous = 0, spokes = 0;
    std::vector<uint8_t> prev;
    sim.render_until(int64_t(2 * 2.8e9), [&](std::span<const SpokeIn> lines,
                                             std::span<const int64_t>) {
      for (const auto& l : lines) {
        std::vector<uint8_t> cur(l.samples + 10, l.samples + kSamplesPerSpoke);  // past the bang
        for (uint8_t v : cur) hist[v] += 1, cells += 1;
        same_as_previous += cur == prev;
        prev = std::move(cur);
        ++spokes;
      }
    });
    ASSERT_GT(spokes, 4000u);
    EXPECT_EQ(same_as_previous, 0u) << table;
    const double p0 = hist[0] / cells, p1 = hist[1] / cells;
    // ~4.1 M cells: binomial sigma of p0 is ~2e-4.
    EXPECT_NEAR(p0, cdf(0), 2e-3) << table;
    EXPECT_NEAR(p1, cdf(1) - cdf(0), 2e-3) << table;
    EXPECT_NEAR(1 - p0 - p1, 1 - cdf(1), 1e-3) << table;
  }
  // The table is part of the seeded state: same seed, same video.
  auto hash = [](uint64_t seed) {
    SpokeSimConfig sc;
    sc.range_m = 5655;
    sc.seed = seed;
    SpokeSimulator sim(sc);
    sim.set_targets(0, {{1, 2000, 1000, 0, 0, 0, 20, 6}});
    sim.start(0);
    uint64_t h = 1469598103934665603ull;
    sim.render_until(int64_t(2.8e9), [&](std::span<const SpokeIn> lines, std::span<const int64_t>) {
      for (const auto& l : lines)
        for (uint32_t i = 0; i < kSamplesPerSpoke; ++i) h = (h ^ l.samples[i]) * 1099511628211ull;
    });
    return h;
  };
  EXPECT_EQ(hash(5), hash(5));
  EXPECT_NE(hash(5), hash(6));
}

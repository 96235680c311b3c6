// The default graph's spoke path in the realistic world (12 NM range, sea state 3, Table II
// plot error, ~14 false echoes per scan, five vessels), per revolution:
//   BM_SpokePath_Baseline  scalar 4-bit pack and unpack and a CA-CFAR over every cell with a
//                          prefix sum (the straightforward code the library replaced)
//   BM_SpokePath           the library: encode, decode, unpack and the whole plot extraction
//                          (detection, blobs, plots), so it does more work than the baseline
//   BM_SimulateRealistic   rendering one revolution (absolute; no baseline)
// scripts/bench.sh reports BM_SpokePath's time as a ratio to the baseline of the same run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"
#include "pelorus/radar_simrad/radar_sim.hpp"

using namespace pelorus::radar_simrad;

namespace {

constexpr double kRealTimeSpokesPerS = 2048.0 / 2.8;
constexpr double kDeg = std::numbers::pi / 180.0;

SpokeSimConfig realistic() {
  SpokeSimConfig c;
  c.range_m = 22224;
  c.sea_state = 3;
  c.range_jitter_m = 20;
  c.bearing_jitter_rad = 2.3 * kDeg;
  c.false_echoes.per_scan = 14.1;
  c.false_echoes.min_range_m = 50;
  c.false_echoes.max_range_m = 1000;
  c.seed = 42;
  return c;
}

std::vector<SimTarget> vessels() {
  std::vector<SimTarget> t;
  for (int i = 0; i < 5; ++i)
    t.push_back(
        {uint32_t(i + 1), 1000.0 + 900 * i, -2000.0 + 1100 * i, 0.3 * i, 3, 1, 15.0 + 5 * i, 5});
  return t;
}

// One revolution's levels (0..15), as the simulator renders them.
const std::vector<std::vector<uint8_t>>& levels() {
  static std::vector<std::vector<uint8_t>> rev = [] {
    std::vector<std::vector<uint8_t>> out;
    SpokeSimulator sim(realistic());
    sim.set_targets(0, vessels());
    sim.start(0);
    sim.render_until(int64_t(2.8e9) - 1,
                     [&](std::span<const SpokeIn> lines, std::span<const int64_t>) {
                       for (const auto& l : lines)
                         out.emplace_back(l.samples, l.samples + kSamplesPerSpoke);
                     });
    return out;
  }();
  return rev;
}

void report(benchmark::State& st, int64_t spokes) {
  st.SetItemsProcessed(spokes);
  st.counters["x_realtime"] =
      benchmark::Counter(double(spokes) / kRealTimeSpokesPerS, benchmark::Counter::kIsRate);
}

void BM_SpokePath_Baseline(benchmark::State& st) {
  const auto& rev = levels();
  const ExtractorConfig c;
  std::vector<uint8_t> packed(kSpokeDataLen), x(kSamplesPerSpoke), mask(kSamplesPerSpoke);
  std::vector<uint32_t> prefix(kSamplesPerSpoke + 1);
  const double cell = 22224.0 / kSamplesPerSpoke;
  const int G = std::max(c.cfar_guard, int(std::lround(c.cfar_guard_m / cell)));
  const int T = std::max(c.cfar_train, int(std::lround(c.cfar_train_m / cell)));
  const uint32_t n = kSamplesPerSpoke;
  int64_t spokes = 0, hits = 0;
  for (auto _ : st) {
    for (const auto& s : rev) {
      for (size_t k = 0; k < kSpokeDataLen; ++k)
        packed[k] =
            uint8_t(std::min<uint8_t>(s[2 * k], 15) | (std::min<uint8_t>(s[2 * k + 1], 15) << 4));
      benchmark::DoNotOptimize(packed.data());
      for (size_t i = 0; i < kSpokeDataLen; ++i) {
        x[2 * i] = uint8_t((packed[i] & 0x0F) * 17);
        x[2 * i + 1] = uint8_t((packed[i] >> 4) * 17);
      }
      std::fill(mask.begin(), mask.end(), 0);
      for (uint32_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
      for (uint32_t i = 2; i < n; ++i) {
        if (x[i] < c.threshold) continue;
        const int64_t lo0 = std::max<int64_t>(0, int64_t(i) - G - T),
                      lo1 = std::max<int64_t>(0, int64_t(i) - G);
        const int64_t hi0 = std::min<int64_t>(n, int64_t(i) + G + 1),
                      hi1 = std::min<int64_t>(n, int64_t(i) + G + 1 + T);
        const double noise = double(prefix[lo1] - prefix[lo0] + prefix[hi1] - prefix[hi0]) /
                             double((lo1 - lo0) + (hi1 - hi0));
        if (x[i] > c.cfar_scale * noise + c.cfar_offset) mask[i] = 1;
      }
      for (uint32_t i = 0; i < n; ++i) hits += mask[i];
      ++spokes;
    }
  }
  benchmark::DoNotOptimize(hits);
  report(st, spokes);
}

void BM_SpokePath(benchmark::State& st) {
  const auto& rev = levels();
  PlotExtractor ex{ExtractorConfig{}};
  std::vector<uint8_t> frame, x(kSamplesPerSpoke);
  SpokeFrame f;
  RejectCounters rc;
  int64_t spokes = 0;
  size_t plots = 0;
  for (auto _ : st) {
    uint32_t idx = 0;
    for (const auto& s : rev) {
      SpokeIn in;
      in.angle_raw = uint16_t(2 * idx);
      in.range_m = 22224;
      in.samples = s.data();
      frame.clear();
      encode_spoke_frame(std::span<const SpokeIn>(&in, 1), HeaderVariant::kGen3Plus, frame);
      if (decode_spoke_frame(frame, HeaderVariant::kGen3Plus, f, rc)) st.SkipWithError("reject");
      unpack_spoke(f.spokes[0], x.data(), 17);
      SpokeData sd;
      sd.index = f.spokes[0].spoke_index();
      sd.bearing_rad = sd.index * 2 * std::numbers::pi / kSpokesPerRev;
      sd.range_m = f.spokes[0].range_m;
      sd.samples = x.data();
      sd.count = kSamplesPerSpoke;
      ex.add_spoke(sd);
      ++spokes, ++idx;
    }
    plots = ex.finish_revolution().size();
  }
  st.counters["plots_per_rev"] = double(plots);
  report(st, spokes);
}

void BM_SimulateRealistic(benchmark::State& st) {
  SpokeSimulator sim(realistic());
  sim.set_targets(0, vessels());
  sim.start(0);
  int64_t t = 0, spokes = 0;
  for (auto _ : st) {
    t += int64_t(2.8e9);
    sim.render_until(t, [&](std::span<const SpokeIn> lines, std::span<const int64_t>) {
      spokes += int64_t(lines.size());
    });
  }
  report(st, spokes);
}

}  // namespace

BENCHMARK(BM_SpokePath_Baseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpokePath)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateRealistic)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

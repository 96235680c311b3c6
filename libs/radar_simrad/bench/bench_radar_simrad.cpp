// Throughput of the receive path: 4G spoke datagrams -> decode -> plot extraction, in spokes/s
// and as a multiple of a 4G radar's real-time rate (2048 spokes x 1024 samples per 2.8 s).
// The input is one simulated revolution (sea state 2, five vessels, an island) encoded into the
// 64 real datagrams a 4G sends. The HALO variant renders the same world with moving vessels into
// HALO frames with Doppler marks and extracts with Doppler classes (doppler_split on).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <numbers>

#include "pelorus/radar_simrad/halo.hpp"
#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"
#include "pelorus/radar_simrad/radar_sim.hpp"

using namespace pelorus::radar_simrad;

namespace {

constexpr double kRealTimeSpokesPerS = 2048.0 / 2.8;

struct Revolution {
  std::vector<std::vector<uint8_t>> datagrams;
  Polygon island;
};

Revolution render(bool halo) {
  Revolution r;
  r.island.pts = {{2500, -1500}, {3000, -1500}, {3200, -800}, {2500, -900}};
  SpokeSimConfig c;
  c.range_m = 5655;
  c.sea_state = 2;
  c.land = {r.island};
  c.seed = 42;
  if (halo) c.doppler = DopplerMode::kBoth;
  SpokeSimulator sim(c);
  std::vector<SimTarget> t;
  for (int i = 0; i < 5; ++i) {
    const double v = halo ? 4.0 * (i - 2) : 0.0;  // HALO: two closing, one still, two opening
    t.push_back(
        {uint32_t(i + 1), 1000.0 + 700 * i, -2000.0 + 900 * i, 0.3 * i, v, 0, 15.0 + 5 * i, 5});
  }
  sim.set_targets(0, t);
  sim.start(0);
  sim.render_until(int64_t(2.8e9) - 1,
                   [&](std::span<const SpokeIn> lines, std::span<const int64_t>) {
                     std::vector<uint8_t> d;
                     if (halo)
                       encode_halo_spoke_frame(lines, 4, 0, d);
                     else
                       encode_spoke_frame(lines, HeaderVariant::kGen3Plus, d);
                     r.datagrams.push_back(std::move(d));
                   });
  return r;
}

const Revolution& revolution() {
  static Revolution rev = render(false);
  return rev;
}
const Revolution& halo_revolution() {
  static Revolution rev = render(true);
  return rev;
}

void report(benchmark::State& st, int64_t spokes) {
  st.SetItemsProcessed(spokes);
  st.counters["spokes_per_s"] = benchmark::Counter(double(spokes), benchmark::Counter::kIsRate);
  st.counters["x_realtime"] =
      benchmark::Counter(double(spokes) / kRealTimeSpokesPerS, benchmark::Counter::kIsRate);
}

// Baseline in the same run: touching the same bytes once (memcpy of every datagram).
void BM_CopyOnly(benchmark::State& st) {
  const auto& rev = revolution();
  std::vector<uint8_t> sink(17160);
  int64_t spokes = 0;
  for (auto _ : st) {
    for (const auto& d : rev.datagrams) {
      std::memcpy(sink.data(), d.data(), std::min(d.size(), sink.size()));
      benchmark::DoNotOptimize(sink.data());
      spokes += 32;
    }
  }
  report(st, spokes);
}

void BM_Decode(benchmark::State& st) {
  const auto& rev = revolution();
  SpokeFrame f;
  RejectCounters c;
  uint8_t samples[kSamplesPerSpoke];
  int64_t spokes = 0;
  for (auto _ : st) {
    for (const auto& d : rev.datagrams) {
      if (decode_spoke_frame(d, HeaderVariant::kAuto, f, c)) st.SkipWithError("reject");
      for (uint32_t i = 0; i < f.count; ++i) {
        unpack_samples(f.spokes[i].data, samples, 17);
        benchmark::DoNotOptimize(samples);
      }
      spokes += f.count;
    }
  }
  report(st, spokes);
}

void decode_extract(benchmark::State& st, ExtractorConfig cfg, bool halo = false) {
  const auto& rev = halo ? halo_revolution() : revolution();
  PlotExtractor ex(cfg);
  SpokeFrame f;
  RejectCounters c;
  uint8_t samples[kSamplesPerSpoke];
  int64_t spokes = 0;
  size_t plots = 0, moving = 0;
  for (auto _ : st) {
    for (const auto& d : rev.datagrams) {
      decode_spoke_frame(d, HeaderVariant::kAuto, f, c);
      for (uint32_t i = 0; i < f.count; ++i) {
        const Spoke& s = f.spokes[i];
        unpack_spoke(s, samples, 17);
        SpokeData sd;
        if (halo) sd.doppler = DopplerMode::kBoth;
        sd.index = s.spoke_index();
        sd.bearing_rad = s.bearing_index() * 2 * std::numbers::pi / kSpokesPerRev;
        sd.range_m = s.range_m;
        sd.samples = samples;
        sd.count = kSamplesPerSpoke;
        ex.add_spoke(sd);
      }
      spokes += f.count;
    }
    auto p = ex.finish_revolution();
    plots = p.size();
    moving = size_t(std::count_if(
        p.begin(), p.end(), [](const Plot& q) { return q.doppler() != DopplerClass::kNone; }));
  }
  st.counters["plots_per_rev"] = double(plots);
  if (halo) st.counters["moving_plots_per_rev"] = double(moving);
  report(st, spokes);
}

void BM_DecodeExtract_CaCfar(benchmark::State& st) {
  decode_extract(st, ExtractorConfig{});
}
void BM_DecodeExtract_CaCfar_LandMask(benchmark::State& st) {
  ExtractorConfig c;
  c.land = {revolution().island};
  decode_extract(st, c);
}
void BM_DecodeExtract_OsCfar(benchmark::State& st) {
  ExtractorConfig c;
  c.detector = ExtractorConfig::Detector::kOsCfar;
  decode_extract(st, c);
}
void BM_DecodeExtract_HaloDoppler(benchmark::State& st) {
  ExtractorConfig c;
  c.doppler_split = true;
  decode_extract(st, c, true);
}
void BM_DecodeExtract_Threshold(benchmark::State& st) {
  ExtractorConfig c;
  c.detector = ExtractorConfig::Detector::kThreshold;
  decode_extract(st, c);
}

// The simulator itself (rendering + encoding), for sizing simulated runs.
// Args: range setting (m), noise table size (0 = one draw per cell, the exact-stream baseline).
void BM_SimulateRevolution(benchmark::State& st) {
  SpokeSimConfig c;
  c.range_m = double(st.range(0));
  c.sea_state = 2;
  c.noise_table_size = uint32_t(st.range(1));
  SpokeSimulator sim(c);
  sim.set_targets(0, {{1, 2000, 1000, 0, 0, 0, 20, 6}});
  sim.start(0);
  int64_t t = 0, spokes = 0;
  std::vector<uint8_t> d;
  for (auto _ : st) {
    t += int64_t(2.8e9);
    sim.render_until(t, [&](std::span<const SpokeIn> lines, std::span<const int64_t>) {
      d.clear();
      encode_spoke_frame(lines, HeaderVariant::kGen3Plus, d);
      spokes += int64_t(lines.size());
    });
  }
  report(st, spokes);
}

}  // namespace

BENCHMARK(BM_CopyOnly);
BENCHMARK(BM_Decode);
BENCHMARK(BM_DecodeExtract_CaCfar);
BENCHMARK(BM_DecodeExtract_CaCfar_LandMask);
BENCHMARK(BM_DecodeExtract_OsCfar);
BENCHMARK(BM_DecodeExtract_Threshold);
BENCHMARK(BM_DecodeExtract_HaloDoppler);
// 5655 m: the roundtrip tests' setting (clutter over ~40 % of the cells); 22224 m = 12 NM, the
// default graph's (clutter over ~10 %).
BENCHMARK(BM_SimulateRevolution)
    ->Args({5655, 0})
    ->Args({5655, 1 << 20})
    ->Args({22224, 0})
    ->Args({22224, 1 << 20})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

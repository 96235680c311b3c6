// Time per scan of the IPDA tracker core against the number of tracks and
// plots (issue 5: 10/100 tracks x 100/1000/10000 plots; target < 5 ms for
// 100 tracks and 1000 plots, cost linear in plots).
//
// Targets sit on a 500 m grid moving at 5 m/s; clutter is uniform at 1e-5
// plots/m^2 over an area that grows with the number of plots. max_tracks is set to the number of
// targets so clutter cannot start tracks: the figure isolates gating + update cost for a fixed
// track count (the spawn cost is measured separately in BM_ScanWithInitiation). The counter
// "ns_per_plot" and the complexity fit (BM_PlotsScaling_BigO) show the growth in plots; the
// 100-plot case is the in-run baseline.
//
// BM_Capacity100x1000 is the issue-16 capacity check (< 5 ms per scan at 100 tracks x 1000
// plots) for each parameter mode: "fixed" (constant P_D and clutter density, the baseline),
// "online" (online P_D + polar clutter map, the committed simulated-radar mode) and
// "nonparametric" (online P_D + per-gate clutter estimate, the Autoferry mode). The binary
// prints each mode's CPU time per scan as a ratio to "fixed" measured in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "pelorus/ipda/tracker.hpp"

using namespace pelorus::ipda;

namespace {

constexpr double kClutterDensity = 1e-5;  // plots per m^2 per scan

struct World {
  int targets;
  double side;
  std::mt19937_64 rng{12345};
  // The area grows with the clutter so its density stays at kClutterDensity:
  // every gate then sees the same expected number of plots, as on a radar
  // whose range setting grows.
  World(int n, int clutter)
      : targets(n),
        side(std::max(500.0 * std::ceil(std::sqrt(n)) + 1000.0,
                      std::sqrt(clutter / kClutterDensity))) {}
  Vec2 target(int i, double t) const {
    const int per_row = static_cast<int>(std::ceil(std::sqrt(targets)));
    return Vec2(500.0 + 500.0 * (i / per_row) + 5.0 * t, 500.0 + 500.0 * (i % per_row));
  }
  Scan scan(double t, int clutter) {
    Scan s;
    s.stamp_ns = static_cast<int64_t>(std::llround(t * 1e9));
    std::normal_distribution<double> noise(0.0, 5.0);
    std::uniform_real_distribution<double> u(0.0, side);
    auto add = [&](double n, double e) {
      Plot p;
      p.north = n;
      p.east = e;
      // Antenna in the middle of the area.
      p.sensor_north = p.sensor_east = 0.5 * side;
      const Mat2 R = polar_to_ned_covariance_at(n - p.sensor_north, e - p.sensor_east, 10.0, 0.01);
      p.cov_ne = {R(0, 0), R(0, 1), R(1, 0), R(1, 1)};
      s.plots.push_back(p);
    };
    for (int i = 0; i < targets; ++i) {
      const Vec2 z = target(i, t);
      add(z(0) + noise(rng), z(1) + noise(rng));
    }
    for (int i = 0; i < clutter; ++i) add(u(rng), u(rng));
    return s;
  }
};

TrackerParams bench_params(double clutter_density, int max_tracks) {
  TrackerParams p;
  p.sigma_range_m = 10.0;
  p.sigma_bearing_deg = 0.6;
  p.detection_probability = 0.9;
  p.clutter_density = std::max(clutter_density, 1e-9);
  p.max_tracks = max_tracks;
  return p;
}

enum class Mode { kFixed, kOnline, kNonparametric };

void run_scans(benchmark::State& state, int targets, int plots, bool initiation,
               Mode mode = Mode::kFixed) {
  const int clutter = std::max(plots - targets, 0);
  World w(targets, clutter);
  const double density = clutter / (w.side * w.side);
  TrackerParams params = bench_params(density, initiation ? 1000000 : targets);
  if (mode != Mode::kFixed) {
    params.detection_probability_online = true;
    if (mode == Mode::kOnline) {
      params.clutter_map = true;
      params.clutter_map_geometry = "polar";
    } else {
      params.clutter_model = "nonparametric";
    }
  }
  Tracker tr(params);
  double t = 0.0;
  for (int k = 0; k < 12; ++k, t += 2.5) tr.process(w.scan(t, 0));  // establish the tracks
  size_t confirmed = 0, live = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Scan s = w.scan(t, clutter);
    t += 2.5;
    state.ResumeTiming();
    ScanResult r = tr.process(s);
    benchmark::DoNotOptimize(r);
    confirmed = r.confirmed.size();
    live = tr.track_count();
  }
  state.counters["tracks"] = static_cast<double>(live);
  state.counters["confirmed"] = static_cast<double>(confirmed);
  state.counters["plots"] = plots;
  state.counters["ns_per_plot"] =
      benchmark::Counter(static_cast<double>(plots) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetComplexityN(plots);
}

void BM_Scan(benchmark::State& state) {
  run_scans(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), false);
}
BENCHMARK(BM_Scan)
    ->ArgNames({"tracks", "plots"})
    ->ArgsProduct({{10, 100}, {100, 1000, 10000}})
    ->Unit(benchmark::kMillisecond);

// Fixed 100 tracks, plots swept: Google Benchmark fits the growth order.
void BM_PlotsScaling(benchmark::State& state) {
  run_scans(state, 100, static_cast<int>(state.range(0)), false);
}
BENCHMARK(BM_PlotsScaling)
    ->RangeMultiplier(4)
    ->Range(256, 16384)
    ->Complexity()
    ->Unit(benchmark::kMillisecond);

// Same, but every unused clutter plot starts a preliminary track (the real
// operating mode): shows the full cost including initiation and termination.
void BM_ScanWithInitiation(benchmark::State& state) {
  run_scans(state, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)), true);
}
BENCHMARK(BM_ScanWithInitiation)
    ->ArgNames({"tracks", "plots"})
    ->ArgsProduct({{100, 200}, {1000, 10000}})
    ->Unit(benchmark::kMillisecond);

void BM_Capacity100x1000(benchmark::State& state) {
  run_scans(state, 100, 1000, false, static_cast<Mode>(state.range(0)));
}
BENCHMARK(BM_Capacity100x1000)
    ->ArgName("mode")
    ->Arg(static_cast<int>(Mode::kFixed))
    ->Arg(static_cast<int>(Mode::kOnline))
    ->Arg(static_cast<int>(Mode::kNonparametric))
    ->Unit(benchmark::kMillisecond);

// Console output plus, at the end, the capacity modes' CPU time as a ratio to the fixed mode.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string name = r.benchmark_name();
      if (name.rfind("BM_Capacity100x1000/", 0) == 0 && r.run_type == Run::RT_Iteration &&
          r.iterations > 0) {
        cpu_ms_[name] = r.GetAdjustedCPUTime();  // in the benchmark's unit (ms)
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    const char* names[] = {"fixed", "online", "nonparametric"};
    auto key = [](int m) { return "BM_Capacity100x1000/mode:" + std::to_string(m); };
    auto base = cpu_ms_.find(key(0));
    if (base == cpu_ms_.end() || base->second <= 0.0) return;
    std::printf("capacity 100 tracks x 1000 plots (CPU ms/scan, ratio to fixed in this run):\n");
    for (int m = 0; m < 3; ++m) {
      auto it = cpu_ms_.find(key(m));
      if (it == cpu_ms_.end()) continue;
      std::printf("  %-14s %8.3f ms  x%.2f  %s\n", names[m], it->second, it->second / base->second,
                  it->second < 5.0 ? "< 5 ms: met" : ">= 5 ms: MISSED");
    }
  }

 private:
  std::map<std::string, double> cpu_ms_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

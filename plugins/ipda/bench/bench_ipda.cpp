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
// With the JIPDA core in the build (plugins/jipda) every mode also runs with it (tracker:1),
// on the same grid and on "pairs" (the 100 targets as 50 pairs 60 m apart, so every pair
// is a joint cluster), each printed as a ratio to IPDA "fixed" on the grid.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <string>

#include "pelorus/ipda/tracker.hpp"
#ifdef PELORUS_HAVE_JIPDA
#include "pelorus/jipda/tracker.hpp"
#endif

using namespace pelorus::ipda;

namespace {

constexpr double kClutterDensity = 1e-5;  // plots per m^2 per scan

struct World {
  int targets;
  double side;
  bool pairs = false;  // targets 2k and 2k+1 60 m apart (beyond merging, inside each other's gate)
  std::mt19937_64 rng{12345};
  // The area grows with the clutter so its density stays at kClutterDensity:
  // every gate then sees the same expected number of plots, as on a radar
  // whose range setting grows.
  World(int n, int clutter)
      : targets(n),
        side(std::max(500.0 * std::ceil(std::sqrt(n)) + 1000.0,
                      std::sqrt(clutter / kClutterDensity))) {}
  Vec2 target(int i, double t) const {
    if (pairs) {
      const int per_row = static_cast<int>(std::ceil(std::sqrt((targets + 1) / 2)));
      const int k = i / 2;
      // Born 400 m apart (two tracks, not one), closing at 2 m/s each until 60 m apart.
      const double half = 30.0 + std::max(0.0, 170.0 - 2.0 * t);
      return Vec2(500.0 + 500.0 * (k / per_row) + 5.0 * t,
                  500.0 + 500.0 * (k % per_row) + (i % 2 ? half : -half));
    }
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

// kImm: the Autoferry mode (online P_D, non-parametric clutter) with motion_model imm.
enum class Mode { kFixed, kOnline, kNonparametric, kImm };

void run_scans(benchmark::State& state, int targets, int plots, bool initiation,
               Mode mode = Mode::kFixed, bool jipda = false, bool pairs = false) {
  const int clutter = std::max(plots - targets, 0);
  World w(targets, clutter);
  w.pairs = pairs;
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
    if (mode == Mode::kImm) params.motion_model = "imm";
  }
  std::unique_ptr<Tracker> core;
#ifdef PELORUS_HAVE_JIPDA
  if (jipda) core = std::make_unique<pelorus::jipda::Tracker>(params);
#endif
  if (!core) {
    if (jipda) {
      state.SkipWithError("built without plugins/jipda");
      return;
    }
    core = std::make_unique<Tracker>(params);
  }
  Tracker& tr = *core;
  double t = 0.0;
  const int warm_up = pairs ? 40 : 12;  // pairs: until they have closed in
  for (int k = 0; k < warm_up; ++k, t += 2.5) tr.process(w.scan(t, 0));  // establish the tracks
  size_t joint = 0;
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
#ifdef PELORUS_HAVE_JIPDA
    if (jipda) joint = static_cast<pelorus::jipda::Tracker&>(tr).last_stats().joint_clusters;
#endif
  }
  if (jipda) state.counters["joint_clusters"] = static_cast<double>(joint);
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

// tracker: 0 IPDA, 1 JIPDA; layout: 0 grid, 1 pairs.
void BM_Capacity100x1000(benchmark::State& state) {
  run_scans(state, 100, 1000, false, static_cast<Mode>(state.range(0)), state.range(1) != 0,
            state.range(2) != 0);
}
#ifdef PELORUS_HAVE_JIPDA
constexpr int kTrackers = 2;
#else
constexpr int kTrackers = 1;
#endif
BENCHMARK(BM_Capacity100x1000)
    ->ArgNames({"mode", "tracker", "pairs"})
    ->Apply([](benchmark::internal::Benchmark* b) {
      for (int layout = 0; layout < 2; ++layout)
        for (int tracker = 0; tracker < kTrackers; ++tracker)
          for (int mode = 0; mode < 4; ++mode) b->Args({mode, tracker, layout});
    })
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
    const char* modes[] = {"fixed", "online", "nonparametric", "nonparam+imm"};
    const char* trackers[] = {"ipda", "jipda"};
    const char* layouts[] = {"grid", "pairs"};
    auto key = [](int m, int t, int l) {
      return "BM_Capacity100x1000/mode:" + std::to_string(m) + "/tracker:" + std::to_string(t) +
             "/pairs:" + std::to_string(l);
    };
    auto base = cpu_ms_.find(key(0, 0, 0));
    if (base == cpu_ms_.end() || base->second <= 0.0) return;
    std::printf(
        "capacity 100 tracks x 1000 plots (CPU ms/scan, ratio to ipda fixed grid in this "
        "run):\n");
    for (int l = 0; l < 2; ++l) {
      for (int t = 0; t < 2; ++t) {
        for (int m = 0; m < 4; ++m) {
          auto it = cpu_ms_.find(key(m, t, l));
          if (it == cpu_ms_.end()) continue;
          std::printf("  %-5s %-5s %-14s %8.3f ms  x%.2f  %s\n", trackers[t], layouts[l], modes[m],
                      it->second, it->second / base->second,
                      it->second < 5.0 ? "< 5 ms: met" : ">= 5 ms: MISSED");
        }
      }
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

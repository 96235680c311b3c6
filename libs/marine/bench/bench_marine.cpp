// bench_marine: speed of the own-ship loop (model + autopilot + LOS, as the
// simulator runs it) and of SB-MPC's 39-behaviour own-ship prediction.
//
//   ninja -C <build> bench_marine && <build>/libs/marine/bench_marine
//
// Counters: `x_realtime` = simulated seconds per wall-clock second;
// `us_per_decision` = wall time of the 39 predictions of one SB-MPC decision.
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <vector>

#include "pelorus/marine/marine.hpp"

using namespace pelorus::marine;

namespace {

LosGuidance mission() {
  // A zig-zag of 1 km legs at 8 m/s: turns keep the autopilot busy.
  std::vector<Waypoint> w;
  for (int i = 0; i < 12; ++i) w.push_back({1000.0 * i, (i % 2) ? 400.0 : -400.0, 8.0});
  return LosGuidance(w, LosParams{});
}

// The own-ship loop at the plugin/simulator rate (10 Hz control, RK4 at 0.1 s).
void BM_OwnShipLoop(benchmark::State& state) {
  const double dt = 0.1;
  const VesselParams p = telemetron_params();
  const VesselModel model(p);
  double simulated = 0.0;
  for (auto _ : state) {
    Autopilot ap(p);
    LosGuidance g = mission();
    VesselState s;
    s.u = 8.0;
    for (int i = 0; i < 6000; ++i) {  // 600 s
      const Reference r = g.update(s.north, s.east);
      const Tau tau = ap.compute(s, r.course, r.speed, dt);
      model.step(s, tau, dt);
    }
    benchmark::DoNotOptimize(s);
    simulated += 600.0;
  }
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OwnShipLoop)->Unit(benchmark::kMillisecond);

// One SB-MPC decision: 13 course offsets x 3 speed factors, 300 s horizon,
// 5 s output. Arg 0: continuous closed loop at dt 0.5 (default config);
// Arg 1: baseline, zero-order hold at dt 0.1 (the plugin's own discretisation);
// Arg 2: SB-MPC's config (guidance step 2.5 s, RK4 sub-steps 0.5 s) with the
// steady-state path; Arg 3: the same without it.
void BM_Predict39(benchmark::State& state) {
  const VesselParams p = telemetron_params();
  const VesselModel model(p);
  const Autopilot ap(p);
  const LosGuidance g = mission();
  PredictionConfig cfg;
  if (state.range(0) == 1) {
    cfg.zero_order_hold = true;
    cfg.dt = 0.1;
  }
  if (state.range(0) >= 2) cfg.dt = 2.5;
  cfg.steady.enabled = state.range(0) == 2;
  std::vector<PredictionSample> buf(prediction_sample_count(cfg));
  VesselState s0;
  s0.u = 8.0;
  s0.east = -400.0;
  const std::array<double, 3> speeds = {1.0, 0.5, 0.0};
  for (auto _ : state) {
    for (int k = -6; k <= 6; ++k)
      for (double um : speeds) {
        const std::size_t n = predict_own_ship(model, ap, s0, g, deg2rad(15.0 * k), um, cfg, buf);
        benchmark::DoNotOptimize(n);
        benchmark::DoNotOptimize(buf.data());
      }
  }
  state.counters["us_per_decision"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["x_realtime"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 39.0 * cfg.horizon, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Predict39)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

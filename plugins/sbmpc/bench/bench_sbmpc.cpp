// bench_sbmpc: SB-MPC decision time vs number of obstacles (9 branches each) and
// the cost per unit of work, with the own-ship prediction alone as the in-run
// baseline. `bench_sbmpc --decisions N OBST BRANCHES [hold|los] [steady|noquasi|full]
// [auto|reference|portable|sse2|avx2]` instead runs N plain decisions for instruction counting
// under callgrind (bench/callgrind.sh).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <span>
#include <vector>

#include "pelorus/marine/predictor.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"

namespace {

using namespace pelorus;

// Obstacles on a ring inside d_init, random courses/speeds, seeded: every run and
// every obstacle count use the same prefix of the same sequence.
std::vector<sbmpc::ObstacleInput> make_obstacles(int n) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> range(400, 1800), ang(-3.14159, 3.14159), sp(1, 8);
  std::vector<sbmpc::ObstacleInput> v;
  for (int i = 0; i < n; ++i) {
    sbmpc::ObstacleInput o;
    o.id = uint64_t(i + 1);
    const double r = range(rng), b = ang(rng);
    o.north_m = r * std::cos(b);
    o.east_m = r * std::sin(b);
    o.course_rad = ang(rng);
    o.speed_mps = sp(rng);
    o.sigma_speed_mps = 0.2;
    o.sigma_course_rad = 0.05;
    o.length_m = 10;
    v.push_back(o);
  }
  return v;
}

// Own ship at 5 m/s heading north: course hold (the SB-MPC plugin without scenario
// waypoints) or LOS along a straight north-going path it starts on (with waypoints,
// as in the scenario runs).
const marine::LosGuidance& north_path() {
  static const marine::LosGuidance g({{0, 0, 5.0}, {20000, 0, 5.0}}, marine::LosParams{});
  return g;
}

sbmpc::DecisionInput make_input(int n, bool los = false) {
  sbmpc::DecisionInput in;
  in.own.north = 0;
  in.own.east = 0;
  in.own.heading = 0;
  in.own.u = 5;
  in.hold = {0.0, 5.0};
  if (los) in.los = &north_path();
  in.obstacles = make_obstacles(n);
  return in;
}

void BM_Decision(benchmark::State& st) {
  const int n = int(st.range(0));
  const int branches = int(st.range(1));
  sbmpc::Params p;
  p.branches = branches;
  p.threads = int(st.range(2));
  p.own_steady_state = st.range(4) != 0;
  p.own_quasi_steady = st.range(4) == 2;
  sbmpc::Sbmpc mpc(p, marine::telemetron_params());
  // kernel 0: the scalar reference loop (the baseline in the same run), 1: the default.
  if (st.range(5) == 0) mpc.set_cost_kernel(sbmpc::CostKernel::kReference);
  const auto in = make_input(n, st.range(3) != 0);
  for (auto _ : st) {
    mpc.reset();
    benchmark::DoNotOptimize(mpc.decide(in).chosen);
  }
  const double units = double(mpc.behaviour_count()) * n * branches * (mpc.sample_count() - 1);
  st.counters["ns_per_unit"] = benchmark::Counter(
      units, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  st.counters["units"] = units;
}
// los 0: course hold, 1: LOS waypoint guidance (what scenario runs use); steady 2: the
// defaults (steady-state path + LOS quasi-steady phase), 1: steady-state path only (the
// LOS baseline in the same run), 0: full own-ship integration; kernel 1: the cost kernel
// (CostKernel::kAuto), 0: the scalar reference loop.
BENCHMARK(BM_Decision)
    ->ArgNames({"obstacles", "branches", "threads", "los", "steady", "kernel"})
    ->Args({1, 9, 1, 0, 2, 1})
    ->Args({5, 9, 1, 0, 2, 1})
    ->Args({10, 9, 1, 0, 2, 1})
    ->Args({20, 9, 1, 0, 2, 1})
    ->Args({50, 9, 1, 0, 2, 1})
    ->Args({5, 1, 1, 0, 2, 1})
    ->Args({10, 9, 2, 0, 2, 1})
    ->Args({10, 9, 1, 0, 0, 1})
    ->Args({10, 9, 1, 1, 2, 1})
    ->Args({10, 9, 1, 1, 2, 0})
    ->Args({10, 9, 2, 1, 2, 1})
    ->Args({10, 9, 1, 1, 1, 1})
    ->Args({10, 9, 1, 1, 0, 1})
    ->Args({10, 1, 1, 1, 2, 1})
    ->Args({10, 1, 1, 1, 1, 1})
    ->Args({5, 1, 1, 1, 2, 1})
    ->Args({5, 1, 1, 1, 2, 0})
    ->Args({5, 1, 1, 1, 1, 1})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The 39 own-ship predictions alone (no obstacles), course hold, with SB-MPC's
// prediction config; arg 0 = full integration (baseline), 1 = steady-state path.
void BM_OwnShipPredictionOnly(benchmark::State& st) {
  const auto vp = marine::telemetron_params();
  marine::VesselModel model(vp);
  marine::Autopilot ap(vp);
  const sbmpc::Params defaults;
  marine::PredictionConfig cfg;
  cfg.dt = defaults.own_dt_s;
  cfg.horizon = defaults.horizon_s;
  cfg.output_interval = defaults.sample_time_s;
  cfg.steady.enabled = st.range(0) != 0;
  std::vector<marine::PredictionSample> buf(marine::prediction_sample_count(cfg));
  marine::VesselState s;
  s.u = 5;
  const sbmpc::Params p;
  for (auto _ : st) {
    for (double u : p.speed_factors)
      for (double c : p.course_offsets_rad)
        benchmark::DoNotOptimize(marine::predict_own_ship_course_hold(model, ap, s, 0.0, 5.0, c, u,
                                                                      cfg, std::span(buf)));
  }
}
BENCHMARK(BM_OwnShipPredictionOnly)
    ->ArgName("steady")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  // --decisions N OBSTACLES BRANCHES [hold|los] [steady|noquasi|full] [auto|reference|...]
  if (argc >= 5 && std::strcmp(argv[1], "--decisions") == 0) {
    const int reps = std::atoi(argv[2]);
    sbmpc::Params p;
    p.branches = std::atoi(argv[4]);
    const bool los = argc > 5 && std::strcmp(argv[5], "los") == 0;
    p.own_steady_state = !(argc > 6 && std::strcmp(argv[6], "full") == 0);
    p.own_quasi_steady = !(argc > 6 && std::strcmp(argv[6], "steady") != 0);
    sbmpc::Sbmpc mpc(p, marine::telemetron_params());
    if (argc > 7) {
      const char* k = argv[7];
      const sbmpc::CostKernel ck = std::strcmp(k, "reference") == 0  ? sbmpc::CostKernel::kReference
                                   : std::strcmp(k, "portable") == 0 ? sbmpc::CostKernel::kPortable
                                   : std::strcmp(k, "sse2") == 0     ? sbmpc::CostKernel::kSse2
                                   : std::strcmp(k, "avx2") == 0     ? sbmpc::CostKernel::kAvx2
                                                                     : sbmpc::CostKernel::kAuto;
      if (!mpc.set_cost_kernel(ck)) {
        std::fprintf(stderr, "cost kernel %s not available here\n", k);
        return 2;
      }
    }
    const auto in = make_input(std::atoi(argv[3]), los);
    int sum = 0;
    for (int i = 0; i < reps; ++i) {
      mpc.reset();
      sum += mpc.decide(in).chosen;
    }
    std::printf("%d decisions, chosen sum %d\n", reps, sum);
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

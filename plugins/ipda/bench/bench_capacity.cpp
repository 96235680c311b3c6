// Capacity (issue 5: 200 simultaneous targets in real time; IMO asks 40): 200 vessels on a
// 10 km x 10 km grid at 3-8 m/s seen by the plot-level Simrad 4G model (P_D 0.9, 0.01 clutter
// plots/km^2 over 12 NM) and tracked with the committed simulated-radar parameter set. The
// timed loop is one radar scan (model + tracker); real time means well under the 2.8 s scan
// period. The counters report how many targets had a confirmed track, so a fast but broken
// run shows up.
#include <benchmark/benchmark.h>

#include <cmath>

#include "sim_harness.hpp"

namespace {

using pelorus::ipda::sim::Mover;

void BM_Capacity200Targets(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<Mover> targets;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    Mover m;
    m.north = -5000.0 + 10000.0 * (i / side + 0.5) / side;
    m.east = -5000.0 + 10000.0 * (i % side + 0.5) / side;
    if (std::hypot(m.north, m.east) < 300.0) m.north += 400.0;  // keep off the own ship
    const double c = 0.7 * i, v = 3.0 + (i % 6);
    m.vn = v * std::cos(c);
    m.ve = v * std::sin(c);
    targets.push_back(m);
  }
  pelorus::radar_simrad::PlotSimConfig rc;
  rc.seed = 7;
  pelorus::ipda::sim::Runner run(pelorus::ipda::sim::simrad4g_params(IPDA_SIM_CONFIG), rc,
                                 Mover{0, 0, 5.0, 0.0, 10, 4}, targets);
  for (int k = 0; k < 20; ++k) run.step();  // tracks confirmed before timing
  size_t confirmed = 0, scans = 0;
  for (auto _ : state) {
    const auto& r = run.step();
    confirmed += r.confirmed.size();
    ++scans;
  }
  state.counters["targets"] = n;
  state.counters["confirmed_per_scan"] = static_cast<double>(confirmed) / scans;
  state.counters["scans"] = static_cast<double>(scans);
}
// A fixed 300 scans (14 min): longer runs would let the targets sail out of radar range.
BENCHMARK(BM_Capacity200Targets)->Arg(40)->Arg(200)->Iterations(300)->Unit(benchmark::kMillisecond);

}  // namespace

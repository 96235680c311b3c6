// Message-passing overhead of the host: a chain of 50 trivial nodes (one
// periodic source, 49 triggered relays) on the simulated clock. Reports ns per
// delivered message and per scheduler tick, next to a baseline that does the
// same work with direct function calls and a copy (what any framework must at
// least do), measured in the same run.
#include <benchmark/benchmark.h>
#include <pelorus/abi/messages.h>
#include <spdlog/spdlog.h>

#include <cstring>
#include <fstream>
#include <functional>

#include "graph.hpp"
#include "loader.hpp"
#include "runtime.hpp"

namespace {

std::string chain_yaml(int nodes, double rate_hz) {
  std::string y =
      "nodes:\n  n0: {plugin: org.pelorus.bench.counter, rate_hz: " + std::to_string(rate_hz) +
      "}\n";
  for (int i = 1; i < nodes; ++i)
    y += "  n" + std::to_string(i) + ": {plugin: org.pelorus.bench.relay, trigger: in}\n";
  y += "connections:\n";
  for (int i = 1; i < nodes; ++i)
    y += "  - {from: n" + std::to_string(i - 1) + ".out, to: n" + std::to_string(i) + ".in}\n";
  return y;
}

void BM_HostChain50(benchmark::State& state) {
  spdlog::set_level(spdlog::level::warn);
  const int nodes = 50;
  const double rate = 1000, seconds = 2;
  std::string path = "/tmp/pelorus_bench_chain.yaml";
  std::ofstream(path) << chain_yaml(nodes, rate);
  pelorus::host::PluginRegistry reg;
  reg.scan({BENCH_PLUGIN_DIR});
  std::vector<std::string> errors;
  auto raw = pelorus::host::load_raw_graph(path, {}, errors);
  auto g = pelorus::host::resolve_graph(raw, reg, errors);
  if (!errors.empty()) {
    state.SkipWithError(errors.front().c_str());
    return;
  }
  pelorus::host::RunOptions opt;
  opt.duration_s = seconds;
  opt.no_record = true;
  for (auto _ : state) pelorus::host::run_graph(g, opt);
  double ticks = rate * seconds + 1;
  double messages = ticks * (nodes - 1);
  state.counters["s_per_message"] =
      benchmark::Counter(messages * double(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["s_per_tick"] =
      benchmark::Counter(ticks * double(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_HostChain50)->Unit(benchmark::kMillisecond);

// Baseline: the same 49 hand-offs per tick as direct calls through
// std::function with a copy of the message at every hop.
void BM_DirectCallChain50_Baseline(benchmark::State& state) {
  const int nodes = 50;
  const double ticks = 1000 * 2 + 1;
  std::vector<std::function<void(const pel_nav_state_t&)>> chain(nodes);
  double sink = 0;
  for (int i = nodes - 1; i >= 0; --i) {
    if (i == nodes - 1)
      chain[i] = [&](const pel_nav_state_t& m) { sink += m.north_m; };
    else
      chain[i] = [&, i](const pel_nav_state_t& m) {
        pel_nav_state_t c;
        std::memcpy(&c, &m, sizeof c);
        c.north_m += 1;
        chain[i + 1](c);
      };
  }
  for (auto _ : state) {
    for (int t = 0; t < int(ticks); ++t) {
      pel_nav_state_t m{};
      m.north_m = t;
      chain[0](m);
    }
    benchmark::DoNotOptimize(sink);
  }
  state.counters["s_per_message"] =
      benchmark::Counter(ticks * (nodes - 1) * double(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_DirectCallChain50_Baseline)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

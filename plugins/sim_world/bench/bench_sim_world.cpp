// Simulated seconds per wall-clock second of the World (counter
// "sim_x_realtime"): the own ship alone (the target is > 10,000x real
// time), the Imazu 21 case (3 kinematic targets on routes) and the paper's
// Fig. 4 (2 dynamic targets), each closed with LOS + the marine autopilot at
// 10 Hz and dt = 0.05 s. Rates are per wall-clock second (UseRealTime); after
// the table each case's rate is printed as a ratio to the own-ship-only rate
// measured in the same run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/scenario/loader.hpp"
#include "world.hpp"

using namespace pelorus;

namespace {

const std::string kSrc = PELORUS_SOURCE_DIR;
void run(benchmark::State& state, const std::string& file) {
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing " + file).c_str());
    return;
  }
  const scenario::Scenario s = scenario::load_scenario(file);
  const marine::VesselParams vp = marine::load_vessel_params(s.own_ship.params_file);
  std::vector<marine::Waypoint> wps;
  for (const auto& w : s.own_mission) wps.push_back({w.north_m, w.east_m, w.speed_mps});
  double simulated = 0.0;
  for (auto _ : state) {
    sim_world::WorldConfig cfg;
    cfg.dt = 0.05;
    sim_world::World w(s, cfg);
    marine::LosGuidance los(wps);
    marine::Autopilot ap(vp);
    for (int k = 0; k < 3000; ++k) {  // 300 s at 10 Hz
      const sim_world::NavSolution n = w.nav();
      const marine::Reference r = los.update(n.north, n.east);
      w.set_actuator(ap.compute({n.north, n.east, n.heading, n.surge, n.sway, n.yaw_rate}, r.course,
                                r.speed, 0.1));
      w.advance_to(w.time() + 0.1);
    }
    benchmark::DoNotOptimize(w.truth());
    simulated += w.time();
  }
  state.counters["sim_x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

void BM_OwnShipOnly(benchmark::State& state) {
  // A scenario without other vessels: the own-ship loop alone.
  const std::string f =
      (std::filesystem::temp_directory_path() / "pelorus_bench_own_only.yaml").string();
  {
    std::ofstream o(f);
    o << "schema: pelorus.scenario/1\nduration_s: 1000\nown_ship:\n  vessel: " << kSrc
      << "/configs/vessels/telemetron.yaml\n  length_m: 8\n  width_m: 3\n  waypoints:\n"
         "    - {north_m: 0, east_m: 0, speed_mps: 5}\n    - {north_m: 5000, east_m: 0}\n";
  }
  run(state, f);
}

void BM_Imazu21(benchmark::State& state) {
  run(state, kSrc + "/scenarios/imazu/imazu21.yaml");
}
void BM_PaperFig4(benchmark::State& state) {
  run(state, kSrc + "/scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml");
}

}  // namespace

BENCHMARK(BM_OwnShipOnly)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Imazu21)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PaperFig4)->Unit(benchmark::kMillisecond)->UseRealTime();

// Console output plus the ratio of each case's rate to the own-ship-only rate.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      auto it = r.counters.find("sim_x_realtime");
      if (it != r.counters.end()) rates[r.benchmark_name()] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> rates;
};

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  double b = 0.0;
  for (const auto& [name, rate] : rep.rates)
    if (name.rfind("BM_OwnShipOnly", 0) == 0) b = rate;
  if (b > 0.0)
    for (const auto& [name, rate] : rep.rates)
      std::printf("%-28s %12.0fx real time   ratio vs own ship only: %.3f\n", name.c_str(), rate,
                  rate / b);
  benchmark::Shutdown();
  return 0;
}

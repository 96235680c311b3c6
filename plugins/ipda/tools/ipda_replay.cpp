// ipda_replay: runs the IPDA core directly (no host) over Autoferry scenario
// folders and prints the scores. A tuning aid: the same numbers must come out
// of `pelorus track-eval`, which goes through the host and the plugin.
//
//   ipda_replay DIR [--params FILE] [--set name=value ...] [--tracks-out FILE]
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/eval_config.hpp"

using namespace pelorus::ipda;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR [--params FILE] [--set name=value ...] [--tracks-out F]\n",
                 argv[0]);
    return 2;
  }
  std::string dir = argv[1], params_path, tracks_out;
  std::vector<std::string> sets;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--params" || a == "--set" || a == "--tracks-out") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--params")
        params_path = v;
      else if (a == "--set")
        sets.push_back(v);
      else
        tracks_out = v;
    } else {
      std::fprintf(stderr, "unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  EvalConfig cfg;
  std::string err;
  if (!load_eval_config(params_path, true, &cfg, &err)) {
    std::fprintf(stderr, "%s\n", err.c_str());
    return 2;
  }
  for (const auto& s : sets) {
    if (!apply_tracker_override(s, true, &cfg, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 2;
    }
  }
  const auto dirs = autoferry_scenario_dirs(dir);
  if (dirs.empty()) {
    std::fprintf(stderr, "%s: no scenario folders\n", dir.c_str());
    return 2;
  }
  std::ofstream tout;
  if (!tracks_out.empty()) tout.open(tracks_out);
  double g = 0, cov = 0;
  size_t breaks = 0, fals = 0;
  for (const auto& d : dirs) {
    AutoferryScenario sc;
    if (!load_autoferry_scenario(d, &sc, &err, cfg.sensor_id)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 1;
    }
    const ReplayResult r =
        replay_autoferry(sc, cfg.tracker, cfg.noise, cfg.scoring, tout.is_open());
    for (const auto& l : r.tracks_lines) tout << l << "\n";
    std::printf("{\"scenario\": \"%s\", \"result\": %s}\n", sc.name.c_str(),
                eval_result_json(r.eval, r.ms_per_scan).c_str());
    g += r.eval.gospa_mean;
    cov += r.eval.coverage;
    breaks += r.eval.track_breaks;
    fals += r.eval.false_tracks;
  }
  const double n = static_cast<double>(dirs.size());
  std::printf(
      "{\"summary\": {\"gospa_mean\": %.4f, \"coverage\": %.4f, \"false_tracks\": %zu, "
      "\"track_breaks\": %zu}}\n",
      g / n, cov / n, fals, breaks);
  return 0;
}

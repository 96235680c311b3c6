// ipda_replay: runs the IPDA core directly (no host) over Autoferry scenario
// folders and prints the scores. A tuning aid: the same numbers must come out
// of `pelorus track-eval`, which goes through the host and the plugin.
//
//   ipda_replay DIR [--params FILE] [--set name=value ...] [--tracks-out FILE]
//   ipda_replay DIR [--params FILE] [--set ...] --cv [--cv-free a,b] [--cv-coverage-weight W]
//               [--jipda]
//   (leave-one-scenario-out, the same search and JSON as `pelorus track-eval DIR --cv [--tracker
//   jipda]`)
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/cross_validation.hpp"
#include "pelorus/ipda/eval_config.hpp"
#ifdef PELORUS_HAVE_JIPDA
#include "pelorus/jipda/tracker.hpp"
#endif

using namespace pelorus::ipda;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR [--params FILE] [--set name=value ...] [--tracks-out F]\n",
                 argv[0]);
    return 2;
  }
  std::string dir = argv[1], params_path, tracks_out;
  std::vector<std::string> sets;
  bool cv = false, use_jipda = false;
  std::string cv_free;
  SearchOptions cv_opt;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cv") {
      cv = true;
    } else if (a == "--jipda") {
      use_jipda = true;
    } else if (a == "--cv-coverage-weight" && i + 1 < argc) {
      char* end = nullptr;
      cv_opt.coverage_weight = std::strtod(argv[++i], &end);
      if (*end != '\0' || !(cv_opt.coverage_weight >= 0.0 && cv_opt.coverage_weight <= 1e6)) {
        std::fprintf(stderr, "--cv-coverage-weight: '%s' is not a number in [0, 1e6]\n", argv[i]);
        return 2;
      }
    } else if ((a == "--params" || a == "--set" || a == "--tracks-out" || a == "--cv-free") &&
               i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--cv-free")
        cv_free = v;
      else if (a == "--params")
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
  if (cv) {
    TrackerFactory make;
    if (use_jipda) {
#ifdef PELORUS_HAVE_JIPDA
      make = [](const TrackerParams& p) -> std::unique_ptr<Tracker> {
        return std::make_unique<pelorus::jipda::Tracker>(p);
      };
#else
      std::fprintf(stderr, "--jipda: built without plugins/jipda\n");
      return 2;
#endif
    }
    std::vector<AutoferryScenario> scenarios(dirs.size());
    for (size_t i = 0; i < dirs.size(); ++i) {
      if (!load_autoferry_scenario(dirs[i], &scenarios[i], &err, cfg.sensor_id)) {
        std::fprintf(stderr, "%s\n", err.c_str());
        return 1;
      }
    }
    std::vector<SearchDim> dims = default_search_space(cfg.tracker);
    if (!cv_free.empty() && !select_search_space(cv_free, cfg.tracker, &dims, &err)) {
      std::fprintf(stderr, "%s\n", err.c_str());
      return 2;
    }
    const Candidate start{cfg.tracker, cfg.noise};
    std::printf("%s\n",
                autoferry_cv_json(scenarios, start, dims, cv_opt, cfg.scoring, make).c_str());
    return 0;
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
    const nlohmann::ordered_json line = {{"scenario", sc.name},
                                         {"result", eval_result_value(r.eval, r.ms_per_scan)}};
    std::printf("%s\n", line.dump().c_str());
    g += r.eval.gospa_mean;
    cov += r.eval.coverage;
    breaks += r.eval.track_breaks;
    fals += r.eval.false_tracks;
  }
  const double n = static_cast<double>(dirs.size());
  const nlohmann::ordered_json summary = {{"summary",
                                           {{"gospa_mean", g / n},
                                            {"coverage", cov / n},
                                            {"false_tracks", fals},
                                            {"track_breaks", breaks}}}};
  std::printf("%s\n", summary.dump().c_str());
  return 0;
}

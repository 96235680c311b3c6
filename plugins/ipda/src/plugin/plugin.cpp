// The ipda plugin library: the IPDA tracker node, an Autoferry dataset replay
// source, a track scorer sink, and the `pelorus track-eval` command that wires
// the three into a graph and runs it through the host (so `--tracker ID` can
// put any other tracker plugin in the middle).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <pelorus/sdk/plugin.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "pelorus/ipda/autoferry.hpp"
#include "pelorus/ipda/cross_validation.hpp"
#include "pelorus/ipda/eval_config.hpp"
#include "pelorus/ipda/evaluation.hpp"
#include "pelorus/ipda/json.hpp"
#include "pelorus/ipda/tracker.hpp"
#include "pelorus/ipda/tracker_node.hpp"
#ifdef PELORUS_HAVE_JIPDA
#include "pelorus/jipda/tracker.hpp"
#endif

namespace pelorus::ipda {
namespace {

constexpr const char* kTrackerId = "org.pelorus.ipda";
// The JIPDA plugin (plugins/jipda) shares this tracker's core and parameters;
// track-eval runs it like this one, also with --cv.
constexpr const char* kJipdaId = "org.pelorus.jipda";
constexpr const char* kSourceId = "org.pelorus.ipda.autoferry_source";
constexpr const char* kScorerId = "org.pelorus.ipda.track_scorer";

// Wall time of the source's last publish, read by the scorer when the
// tracker's answer arrives: the difference is the tracker's time per scan
// (plus the host's copies), whichever tracker plugin sits between them. Both
// nodes live in this library and the scheduler is single-threaded, so a
// library-level value is enough. Only used for the ms_per_scan report, never
// for anything that affects results.
std::chrono::steady_clock::time_point g_source_publish_time{};
bool g_source_published = false;

std::string num_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// ---------------------------------------------------------------------------
// org.pelorus.ipda: the tracker (the node is shared with plugins/jipda).
struct IpdaTraits {
  static constexpr const char* kId = kTrackerId;
  static constexpr const char* kName = "IPDA tracker";
  static constexpr const char* kDescription =
      "Parallel single-target IPDAs with NCV motion, converted polar noise, single-point "
      "initiation, P_C/P_T track logic (Kufoalor et al. Sec. II)";
  static void extra_params(PluginSpec&) {}
  static std::unique_ptr<Tracker> make(const TrackerParams& p, Node&) {
    return std::make_unique<Tracker>(p);
  }
};
using IpdaNode = TrackerNode<IpdaTraits>;

// ---------------------------------------------------------------------------
// org.pelorus.ipda.autoferry_source: one RadarPlots message per radar scan.
struct SourceConfig {
  std::string dataset_dir;
  double sigma_range_m = 5.0;
  double sigma_bearing_deg = 1.5;
  int64_t sensor_id = 2;
};

class AutoferrySource : public Node {
 public:
  static constexpr Output<pel_radar_plots_t> plots{"plots", "stamp = scan time as unix ns"};
  static constexpr Output<pel_nav_state_t> nav{"nav", "own-ship position at each scan"};

  static PluginSpec spec() {
    return PluginSpec(kSourceId, PEL_KIND_OTHER)
        .name("Autoferry radar replay")
        .vendor("Pelorus")
        .version("1.0.0")
        .description(
            "Replays the radar detections (sensorID 2) of an Autoferry sensor-fusion scenario "
            "folder as RadarPlots, one scan per step, in the dataset's Piren NED frame; stops "
            "the run after the last scan")
        .output(plots)
        .output(nav)
        .path("dataset_dir", &SourceConfig::dataset_dir, true,
              "scenario folder with *_detections.json")
        .param("sigma_range_m", &SourceConfig::sigma_range_m, 0.01, 1000.0, "m",
               "declared range noise of plots")
        .param("sigma_bearing_deg", &SourceConfig::sigma_bearing_deg, 0.001, 45.0, "deg",
               "declared bearing noise of plots")
        .param("sensor_id", &SourceConfig::sensor_id, 0, 100, "", "sensorID to replay (2 = radar)");
  }
  using Node::Node;

  void configure() override {
    const SourceConfig c = params<SourceConfig>();
    std::string err;
    if (!load_autoferry_scenario(c.dataset_dir, &scenario_, &err, static_cast<int>(c.sensor_id)))
      throw ConfigError(err);
    noise_.sigma_range_m = c.sigma_range_m;
    noise_.sigma_bearing_rad = c.sigma_bearing_deg * std::numbers::pi / 180.0;
    log_info("loaded " + std::to_string(scenario_.scans.size()) + " radar scans from " +
             c.dataset_dir);
  }

  void step(int64_t) override {
    if (next_ >= scenario_.scans.size()) {
      if (!stopped_) request_stop("end of dataset");
      stopped_ = true;
      return;
    }
    const AutoferryScan& s = scenario_.scans[next_];
    const int64_t stamp = unix_to_ns(s.time_s);
    auto own = make_message<pel_nav_state_t>(stamp);
    own.valid = PEL_NAV_VALID_POSITION;
    own.north_m = s.own_north;
    own.east_m = s.own_east;
    publish(nav, own);

    plots_.clear();
    for (const Vec2& z : s.plots) {
      pel_radar_plot_t p{};
      p.stamp_ns = stamp;
      const double dn = z(0) - s.own_north, de = z(1) - s.own_east;
      p.range_m = std::hypot(dn, de);
      p.bearing_rad = std::atan2(de, dn);
      p.sigma_range_m = noise_.sigma_range_m;
      p.sigma_bearing_rad = noise_.sigma_bearing_rad;
      p.north_m = z(0);
      p.east_m = z(1);
      const Mat2 R =
          polar_to_ned_covariance_at(dn, de, noise_.sigma_range_m, noise_.sigma_bearing_rad);
      p.cov_ne[0] = R(0, 0);
      p.cov_ne[1] = R(0, 1);
      p.cov_ne[2] = R(1, 0);
      p.cov_ne[3] = R(1, 1);
      p.sensor_north_m = s.own_north;
      p.sensor_east_m = s.own_east;
      p.cells = 1;
      plots_.push_back(p);
    }
    auto msg = make_message<pel_radar_plots_t>(stamp);
    msg.scan = static_cast<uint32_t>(next_);
    msg.scan_period_s = next_ + 1 < scenario_.scans.size()
                            ? scenario_.scans[next_ + 1].time_s - s.time_s
                            : (next_ > 0 ? s.time_s - scenario_.scans[next_ - 1].time_s : 0.0);
    msg.max_range_m = 0.0;
    msg.plots = make_span(plots_);
    ++next_;
    g_source_publish_time = std::chrono::steady_clock::now();
    g_source_published = true;
    publish(plots, msg);
  }

 private:
  AutoferryScenario scenario_;
  PlotNoise noise_;
  size_t next_ = 0;
  bool stopped_ = false;
  std::vector<pel_radar_plot_t> plots_;
};

// ---------------------------------------------------------------------------
// org.pelorus.ipda.track_scorer: scores Tracks against the dataset's truth.
struct ScorerConfig {
  std::string dataset_dir, result_file, tracks_out;
  double gospa_c = 20.0;
  double gospa_p = 2.0;
  double gospa_alpha = 2.0;
  double pair_distance_m = 20.0;
  int64_t sensor_id = 2;
};

class TrackScorer : public Node {
 public:
  static constexpr Input<pel_tracks_t> tracks{"tracks", PEL_PORT_REQUIRED, "tracker output"};

  static PluginSpec spec() {
    return PluginSpec(kScorerId, PEL_KIND_EVALUATION)
        .name("Autoferry track scorer")
        .vendor("Pelorus")
        .version("1.0.0")
        .description(
            "Scores the CONFIRMED entries of Tracks against the GNSS ground truth of an "
            "Autoferry scenario, per radar scan (GOSPA, coverage, breaks, false tracks, ...); "
            "writes the result JSON at deactivate")
        .input(tracks, &TrackScorer::on_tracks)
        .path("dataset_dir", &ScorerConfig::dataset_dir, true,
              "scenario folder with *_groundTruth.json")
        .path("result_file", &ScorerConfig::result_file, false,
              "JSON result written at deactivate (optional)")
        .path("tracks_out", &ScorerConfig::tracks_out, false,
              "JSON lines, one per scan, of confirmed tracks (optional)")
        .param("gospa_c", &ScorerConfig::gospa_c, 1e-3, 1e6, "m", "GOSPA cut-off c")
        .param("gospa_p", &ScorerConfig::gospa_p, 1.0, 10.0, "", "GOSPA order p")
        .param("gospa_alpha", &ScorerConfig::gospa_alpha, 1e-3, 2.0, "", "GOSPA alpha")
        .param("pair_distance_m", &ScorerConfig::pair_distance_m, 1e-3, 1e6, "m",
               "track-target pairing distance (coverage, breaks, false tracks)")
        .param("sensor_id", &ScorerConfig::sensor_id, 0, 100, "",
               "sensorID whose scans are scored");
  }
  using Node::Node;

  void configure() override {
    const ScorerConfig c = params<ScorerConfig>();
    std::string err;
    if (!load_autoferry_scenario(c.dataset_dir, &scenario_, &err, static_cast<int>(c.sensor_id)))
      throw ConfigError(err);
    for (size_t i = 0; i < scenario_.scans.size(); ++i)
      index_[unix_to_ns(scenario_.scans[i].time_s)] = i;
    per_scan_.assign(scenario_.scans.size(), {});
    eval_.gospa_c = c.gospa_c;
    eval_.gospa_p = c.gospa_p;
    eval_.gospa_alpha = c.gospa_alpha;
    eval_.pair_distance_m = c.pair_distance_m;
    result_file_ = c.result_file;
    tracks_out_ = c.tracks_out;
  }

  void on_tracks(const pel_tracks_t& m) {
    const auto now = std::chrono::steady_clock::now();
    if (g_source_published) {
      busy_s_ += std::chrono::duration<double>(now - g_source_publish_time).count();
      ++timed_;
    }
    // Match to the scan by stamp (within 1 ms, in case a tracker re-stamps).
    auto it = index_.lower_bound(m.header.stamp_ns - 1000000);
    if (it == index_.end() || std::llabs(it->first - m.header.stamp_ns) > 1000000) {
      log_warn("Tracks with stamp " + std::to_string(m.header.stamp_ns) +
               " ns match no radar scan of the dataset; ignored");
      return;
    }
    auto& out = per_scan_[it->second];
    out.clear();
    const Span<pel_track_t> list(m.tracks);
    for (uint32_t i = 0; i < list.size(); ++i) {
      const pel_track_t t = list[i];
      if (t.status != PEL_TRACK_CONFIRMED) continue;
      if (!std::isfinite(t.state[0]) || !std::isfinite(t.state[1])) {
        log_warn("track " + std::to_string(t.id) + " has a non-finite position; not scored");
        continue;
      }
      out.push_back({t.id, t.state[0], t.state[1], t.state[2], t.state[3], t.existence});
    }
    ++received_;
  }

  void deactivate() override {
    Evaluator ev(eval_);
    std::ofstream tout;
    if (!tracks_out_.empty()) {
      tout.open(tracks_out_);
      if (!tout) throw Error("cannot write tracks_out file " + tracks_out_);
    }
    for (size_t i = 0; i < scenario_.scans.size(); ++i) {
      std::vector<EstimatePoint> pts;
      for (const OutputTrack& t : per_scan_[i])
        pts.push_back({t.id, t.north, t.east, t.v_north, t.v_east});
      ev.add_scan(scenario_.scans[i].time_s, scenario_.scans[i].truth, pts);
      if (tout.is_open()) tout << tracks_out_line(scenario_.scans[i].time_s, per_scan_[i]) << "\n";
    }
    const EvalResult r = ev.finish();
    const double ms = timed_ ? 1e3 * busy_s_ / static_cast<double>(timed_) : 0.0;
    nlohmann::ordered_json result = eval_result_value(r, ms);
    // Annotate how many scans got an answer at all (a tracker that stays
    // silent for a scan scores as if it had no tracks then).
    result["scans_answered"] = received_;
    const std::string json = result.dump();
    log_info("scored " + std::to_string(r.scans) + " scans: GOSPA mean " + num_text(r.gospa_mean));
    if (!result_file_.empty()) {
      std::ofstream f(result_file_);
      f << json << "\n";
      if (!f) throw Error("cannot write result file " + result_file_);
    }
  }

 private:
  AutoferryScenario scenario_;
  std::map<int64_t, size_t> index_;
  std::vector<std::vector<OutputTrack>> per_scan_;
  EvalParams eval_;
  std::string result_file_, tracks_out_;
  double busy_s_ = 0.0;
  size_t timed_ = 0, received_ = 0;
};

// ---------------------------------------------------------------------------
// pelorus track-eval DIR [--set name=value]... [--tracker ID] [--tracks-out FILE] [--params FILE]

constexpr const char* kUsage =
    "usage: pelorus track-eval DIR [--set name=value]... [--tracker ID] [--tracks-out FILE]\n"
    "                              [--params FILE] [--keep-graph] [--cv [--cv-free a,b] ...]\n"
    "  DIR: an Autoferry scenario folder (*_detections.json, *_groundTruth.json) or a folder\n"
    "       of such folders. Prints one JSON object on stdout.\n"
    "  --params FILE: tracking config (tracker/source/scoring sections); default\n"
    "       configs/tracking/autoferry.yaml\n"
    "  --set name=value: override a tracker parameter\n"
    "  --tracker ID: tracker plugin to evaluate (default org.pelorus.ipda; ipda and jipda\n"
    "               are short for org.pelorus.ipda and org.pelorus.jipda)\n"
    "  --tracks-out FILE: confirmed tracks per scan as JSON lines (with several scenarios,\n"
    "       FILE gets the scenario name inserted before its extension)\n"
    "  --cv: leave-one-scenario-out: the parameter search on all scenarios but one, scored\n"
    "       on the one left out, every scenario once (ipda or jipda, direct replay)\n"
    "  --cv-free a,b,...: the search's free parameters (default: the documented space)\n"
    "  --cv-samples N, --cv-local N, --cv-seed N: random samples, coordinate-search\n"
    "       evaluations (default 300 each) and seed (default 1) of the search\n"
    "  --cv-coverage-weight W: weight of (1 - coverage) in the search objective (default 50)\n";

// A JSON string is a YAML double-quoted scalar, escapes included.
std::string yaml_quote(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string default_config_path() {
  if (const char* env = std::getenv("PELORUS_TRACKING_CONFIG")) return env;
  if (std::filesystem::exists("configs/tracking/autoferry.yaml"))
    return "configs/tracking/autoferry.yaml";
#ifdef PELORUS_IPDA_DEFAULT_CONFIG
  if (std::filesystem::exists(PELORUS_IPDA_DEFAULT_CONFIG)) return PELORUS_IPDA_DEFAULT_CONFIG;
#endif
  return {};
}

std::string per_scenario_path(const std::string& file, const std::string& scenario) {
  std::filesystem::path p(file);
  return (p.parent_path() / (p.stem().string() + "_" + scenario + p.extension().string())).string();
}

int track_eval(const ToolHost& host, const std::vector<std::string>& args) {
  std::string dir, tracker = kTrackerId, tracks_out, params_path;
  bool params_given = false, keep_graph = false, cv = false;
  std::vector<std::string> sets;
  std::string cv_free;
  SearchOptions cv_opt;
  int cv_seed = 1;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string* out) {
      if (i + 1 >= args.size()) return false;
      *out = args[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--set" && value(&v)) {
      sets.push_back(v);
    } else if (a == "--tracker" && value(&v)) {
      tracker = v;
    } else if (a == "--tracks-out" && value(&v)) {
      tracks_out = v;
    } else if (a == "--params" && value(&v)) {
      params_path = v;
      params_given = true;
    } else if (a == "--keep-graph") {
      keep_graph = true;
    } else if (a == "--cv") {
      cv = true;
    } else if (a == "--cv-free" && value(&v)) {
      cv_free = v;
    } else if (a == "--cv-coverage-weight" && value(&v)) {
      char* end = nullptr;
      cv_opt.coverage_weight = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' ||
          !(cv_opt.coverage_weight >= 0.0 && cv_opt.coverage_weight <= 1e6)) {
        std::fprintf(stderr, "track-eval: --cv-coverage-weight: '%s' is not a number in [0, 1e6]\n",
                     v.c_str());
        return 2;
      }
    } else if ((a == "--cv-samples" || a == "--cv-local" || a == "--cv-seed") && value(&v)) {
      char* end = nullptr;
      const long long n = std::strtoll(v.c_str(), &end, 10);
      if (v.empty() || *end != '\0' || n < 0 || n > 1000000) {
        std::fprintf(stderr, "track-eval: %s: '%s' is not an integer in [0, 1000000]\n", a.c_str(),
                     v.c_str());
        return 2;
      }
      (a == "--cv-samples" ? cv_opt.random_samples
       : a == "--cv-local" ? cv_opt.local_evaluations
                           : cv_seed) = static_cast<int>(n);
    } else if (!a.empty() && a[0] != '-' && dir.empty()) {
      dir = a;
    } else {
      std::fprintf(stderr, "track-eval: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }
  if (dir.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (!params_given) params_path = default_config_path();
  // Short names as in the graphs' vars.tracker.
  if (tracker == "ipda") tracker = kTrackerId;
  if (tracker == "jipda") tracker = kJipdaId;
  const bool jipda = tracker == kJipdaId;
  // ours: a tracker of the IPDA family (same parameters, same nav input).
  const bool ours = tracker == kTrackerId || jipda;
  EvalConfig cfg;
  std::string err;
  if (!load_eval_config(params_path, tracker == kTrackerId, &cfg, &err)) {
    std::fprintf(stderr, "track-eval: %s\n", err.c_str());
    return 2;
  }
  for (const std::string& s : sets) {
    if (!apply_tracker_override(s, tracker == kTrackerId, &cfg, &err)) {
      std::fprintf(stderr, "track-eval: %s\n", err.c_str());
      return 2;
    }
  }
#ifdef PELORUS_HAVE_JIPDA
  // JIPDA: the IPDA parameters by the IPDA rules, plus its own.
  jipda::JipdaParams jipda_params;
  if (jipda) {
    for (const auto& [k, v] : cfg.tracker_raw) {
      bool own = false;
      for (const ParamInfo& info : jipda::jipda_param_table()) own = own || k == info.name;
      const std::string e =
          own ? jipda::set_jipda_param(jipda_params, k, v) : set_tracker_param(cfg.tracker, k, v);
      if (!e.empty()) {
        std::fprintf(stderr, "track-eval: %s: %s\n", params_path.c_str(), e.c_str());
        return 2;
      }
    }
    const std::string e = validate_tracker_params(cfg.tracker);
    if (!e.empty()) {
      std::fprintf(stderr, "track-eval: %s\n", e.c_str());
      return 2;
    }
  }
#endif
  const std::vector<std::string> dirs = autoferry_scenario_dirs(dir);
  if (dirs.empty()) {
    std::fprintf(stderr, "track-eval: %s holds no *_detections.json (nor do its sub-folders)\n",
                 dir.c_str());
    return 2;
  }
  if (cv) {
    TrackerFactory make;
#ifdef PELORUS_HAVE_JIPDA
    if (jipda) {
      make = [jipda_params](const TrackerParams& p) -> std::unique_ptr<Tracker> {
        return std::make_unique<jipda::Tracker>(p, jipda_params);
      };
    }
#endif
    if (!ours || (jipda && !make)) {
      std::fprintf(stderr, "track-eval: --cv searches the parameters of %s and %s only\n",
                   kTrackerId, kJipdaId);
      return 2;
    }
    if (dirs.size() < 2) {
      std::fprintf(stderr, "track-eval: --cv needs a folder of at least two scenarios\n");
      return 2;
    }
    std::vector<SearchDim> dims;
    if (cv_free.empty()) {
      dims = default_search_space(cfg.tracker);
    } else if (!select_search_space(cv_free, cfg.tracker, &dims, &err)) {
      std::fprintf(stderr, "track-eval: %s\n", err.c_str());
      return 2;
    }
    std::vector<AutoferryScenario> scenarios(dirs.size());
    for (size_t i = 0; i < dirs.size(); ++i) {
      if (!load_autoferry_scenario(dirs[i], &scenarios[i], &err, cfg.sensor_id)) {
        std::fprintf(stderr, "track-eval: %s\n", err.c_str());
        return 1;
      }
    }
    cv_opt.seed = static_cast<uint64_t>(cv_seed);
    const Candidate start{cfg.tracker, cfg.noise};
    std::printf("%s\n",
                autoferry_cv_json(scenarios, start, dims, cv_opt, cfg.scoring, make).c_str());
    return 0;
  }
  std::error_code ec;
  const auto tmp_root = std::filesystem::temp_directory_path(ec);
  char tmpl[4096];
  std::snprintf(tmpl, sizeof tmpl, "%s/pelorus-track-eval-XXXXXX", tmp_root.string().c_str());
  if (!mkdtemp(tmpl)) {
    std::fprintf(stderr, "track-eval: cannot create a temporary folder in %s\n",
                 tmp_root.string().c_str());
    return 1;
  }
  const std::filesystem::path work(tmpl);

  std::vector<std::pair<std::string, std::string>> results;  // scenario name, JSON
  for (const std::string& d : dirs) {
    const std::string abs_dir = std::filesystem::absolute(d).lexically_normal().string();
    std::string name = std::filesystem::path(abs_dir).filename().string();
    const std::string result_file = (work / (name + "_result.json")).string();
    std::string tout;
    if (!tracks_out.empty()) {
      tout = dirs.size() == 1 ? tracks_out : per_scenario_path(tracks_out, name);
      tout = std::filesystem::absolute(tout).string();
    }
    std::ostringstream g;
    g << "# written by pelorus track-eval\n"
      << "schema: pelorus.graph/1\n"
      << "clock: {mode: sim, realtime_factor: 0, duration_s: 0, seed: 1}\n"
      << "nodes:\n"
      << "  source:\n"
      << "    plugin: " << kSourceId << "\n"
      << "    rate_hz: 10\n"
      << "    params:\n"
      << "      dataset_dir: " << yaml_quote(abs_dir) << "\n"
      << "      sigma_range_m: " << num_text(cfg.noise.sigma_range_m) << "\n"
      << "      sigma_bearing_deg: "
      << num_text(cfg.noise.sigma_bearing_rad * 180.0 / std::numbers::pi) << "\n"
      << "      sensor_id: " << cfg.sensor_id << "\n"
      << "  tracker:\n"
      << "    plugin: " << tracker << "\n"
      << "    trigger: plots\n";
    if (!cfg.tracker_raw.empty()) {
      g << "    params:\n";
      for (const auto& [k, v] : cfg.tracker_raw) g << "      " << k << ": " << v << "\n";
    }
    g << "  scorer:\n"
      << "    plugin: " << kScorerId << "\n"
      << "    trigger: tracks\n"
      << "    params:\n"
      << "      dataset_dir: " << yaml_quote(abs_dir) << "\n"
      << "      result_file: " << yaml_quote(result_file) << "\n";
    if (!tout.empty()) g << "      tracks_out: " << yaml_quote(tout) << "\n";
    g << "      gospa_c: " << num_text(cfg.scoring.gospa_c) << "\n"
      << "      gospa_p: " << num_text(cfg.scoring.gospa_p) << "\n"
      << "      gospa_alpha: " << num_text(cfg.scoring.gospa_alpha) << "\n"
      << "      pair_distance_m: " << num_text(cfg.scoring.pair_distance_m) << "\n"
      << "      sensor_id: " << cfg.sensor_id << "\n"
      << "connections:\n"
      << "  - {from: source.plots, to: tracker.plots}\n";
    if (ours) g << "  - {from: source.nav, to: tracker.nav}\n";
    g << "  - {from: tracker.tracks, to: scorer.tracks}\n";
    const std::string graph_path = (work / (name + "_graph.yaml")).string();
    {
      std::ofstream f(graph_path);
      f << g.str();
    }
    const int rc = host.run_graph(graph_path, {"--no-record"});
    if (rc != 0) {
      std::fprintf(stderr, "track-eval: %s: the graph run failed (exit %d); graph kept at %s\n",
                   name.c_str(), rc, graph_path.c_str());
      return rc;
    }
    json::Value v;
    if (!json::parse_file(result_file, &v, &err)) {
      std::fprintf(stderr, "track-eval: %s: no result: %s\n", name.c_str(), err.c_str());
      return 1;
    }
    std::ifstream f(result_file);
    std::string line;
    std::getline(f, line);
    results.emplace_back(name, line);
  }
  if (!keep_graph) std::filesystem::remove_all(work, ec);

  // Each scenario's result object, as the scorer wrote it (keys in its order).
  std::vector<std::pair<std::string, nlohmann::ordered_json>> parsed;
  for (const auto& [name, text] : results) {
    try {
      parsed.emplace_back(name, nlohmann::ordered_json::parse(text));
    } catch (const nlohmann::json::parse_error& e) {
      std::fprintf(stderr, "track-eval: %s: result is not JSON (byte %zu): %s\n", name.c_str(),
                   e.byte, e.what());
      return 1;
    }
  }
  if (parsed.size() == 1) {
    nlohmann::ordered_json o = parsed[0].second;
    o["scenario"] = parsed[0].first;
    o["tracker"] = tracker;
    std::printf("%s\n", o.dump().c_str());
    return 0;
  }
  // Several scenarios: summary over them plus each scenario's object.
  double gospa = 0, gospa_rms = 0, coverage = 0, ttc = 0, rms = 0, ms = 0;
  double breaks = 0, falses = 0, confirmed = 0, targets = 0, scans = 0;
  for (const auto& [name, v] : parsed) {
    auto get = [&v](const char* k) {
      auto it = v.find(k);
      return it != v.end() && it->is_number() ? it->get<double>() : 0.0;
    };
    gospa += get("gospa_mean");
    gospa_rms += get("gospa_rms");
    coverage += get("coverage");
    ttc += get("time_to_confirm_s");
    rms += get("rms_position_m");
    ms += get("ms_per_scan") * get("scans");
    breaks += get("track_breaks");
    falses += get("false_tracks");
    confirmed += get("confirmed_tracks");
    targets += get("true_targets");
    scans += get("scans");
  }
  const double n = static_cast<double>(parsed.size());
  nlohmann::ordered_json o;
  o["gospa_mean"] = gospa / n;
  o["gospa_rms"] = gospa_rms / n;
  o["track_breaks"] = breaks;
  o["false_tracks"] = falses;
  o["confirmed_tracks"] = confirmed;
  o["true_targets"] = targets;
  o["time_to_confirm_s"] = ttc / n;
  o["rms_position_m"] = rms / n;
  o["coverage"] = coverage / n;
  o["scans"] = scans;
  o["ms_per_scan"] = scans > 0 ? ms / scans : 0.0;
  o["tracker"] = tracker;
  o["aggregation"] =
      "means over scenarios of gospa_mean, gospa_rms, coverage, time_to_confirm_s, "
      "rms_position_m; sums of counts";
  o["scenarios"] = nlohmann::ordered_json::object();
  for (const auto& [name, v] : parsed) o["scenarios"][name] = v;
  std::printf("%s\n", o.dump().c_str());
  return 0;
}

}  // namespace
}  // namespace pelorus::ipda

PEL_REGISTER_NODE(pelorus::ipda::IpdaNode);
PEL_REGISTER_NODE(pelorus::ipda::AutoferrySource);
PEL_REGISTER_NODE(pelorus::ipda::TrackScorer);
PEL_REGISTER_COMMAND("track-eval",
                     "score a tracker plugin on Autoferry radar data against ground truth",
                     pelorus::ipda::track_eval);
PEL_PLUGIN_LIBRARY();

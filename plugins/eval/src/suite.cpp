#include "pelorus/eval/suite.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "pelorus/eval/campaign.hpp"
#include "pelorus/eval/png.hpp"
#include "pelorus/eval/process.hpp"
#include "pelorus/eval/report.hpp"
#include "pelorus/scenario/loader.hpp"
#include "pelorus/sdk/args.hpp"

namespace pelorus::eval {

namespace fs = std::filesystem;

const char* kEvalUsage =
    "usage: pelorus eval SCENARIO... --out DIR [--graph CONFIG] [--seeds N] [--jobs J]\n"
    "                    [--duration S] [--set node.param=value]... [--force] [--no-report]\n"
    "                    [--discard-recordings] [--reanalyse] [--no-png]\n"
    "                    [--track-loss ID:START_S:DURATION_S]... [--false-plots "
    "RATE[:SCANS[:MAX_R]]]\n"
    "                    [--radar-noise SCALE] [--non-cooperating] [--radar-node NAME]...\n"
    "                    [--world realistic|ideal] [--perturb seed|none] [--sim-node NAME]\n"
    "                    [--d-safe M] [--r-detect M] [--r-stand-on M] [--truth-topic T]\n"
    "                    [--colav-topic T] [--guidance-topic T] [--diagnostics-topic T] "
    "[--tracks-topic T]\n"
    "  SCENARIO   scenario files or folders (every *.yaml below, Pelorus or colav-simulator "
    "format)\n"
    "  --graph    graph config run for every scenario (default configs/default.yaml); it must\n"
    "             take the scenario from ${scenario} (set with --set vars.scenario=...)\n"
    "  --seeds    seeds 1..N per scenario (default 1)      --jobs  parallel runs (default 2)\n"
    "  --duration limit every run to S simulated seconds  --force re-run runs already done\n"
    "  --run-timeout S  end a run after S wall-clock seconds (SIGTERM; default 0: no limit)\n"
    "  --kill-after S   SIGKILL a run still there S s after a SIGTERM (default 10)\n"
    "  --d-safe   safety distance d_safe in m (default 185.2)\n"
    "  --r-detect range at which an encounter starts for COLREGs scoring (default 2500 m)\n"
    "  --r-stand-on range inside which a stand-on vessel may act (rule 17, default 1100 m)\n"
    "  --world    realistic (default: radar error budget, sea clutter, own-hull model mismatch,\n"
    "             current; sets vars.world) or ideal (exact radar, nominal hull, no current)\n"
    "  --perturb  seed (default: seed k varies the other vessels, own heading, hull and current\n"
    "             within the bounds of scenarios/README.md) or none (every seed sails the nominal\n"
    "             scenario: --set SIM.perturb_seed=0, SIM = --sim-node, default sim)\n"
    "  --discard-recordings  delete each run's MCAP once it is analysed (radar runs ~1 GB)\n"
    "  --reanalyse  analyse existing recordings again (new metric options) without running\n"
    "robustness knobs (radar nodes radar_sim and plot_sim unless --radar-node NAME is given):\n"
    "  --track-loss ID:START_S:DURATION_S  no radar returns of obstacle ID (0 = all) in the "
    "window\n"
    "  --false-plots RATE[:SCANS[:MAX_R]]  RATE new spurious echoes per scan, each lasting SCANS\n"
    "             scans (default 1) within MAX_R m (default: radar range)\n"
    "  --radar-noise SCALE  true measurement noise = SCALE x the paper's 20 m / 2.3 deg\n"
    "  --non-cooperating   run a copy of each scenario whose colregs vessels never give way\n"
    "  --no-png   skip the PNG copies of the plots (written when built with librsvg)\n"
    "campaigns on several machines (plugins/eval/README.md, \"Campaigns on a cluster\"):\n"
    "  --shard K/N  run only slice K of N of the runs (the same slices on every machine); no\n"
    "             summary: `pelorus eval merge DIR... --out DIR` makes it from the shards\n"
    "  --slurm [--partition P] [--array-size N] [--time HH:MM:SS] [--wait] [--resume]\n"
    "             submit N shards as a Slurm job array (sbatch) and a merge job after them;\n"
    "             --wait follows them, --resume submits only the shards that did not complete\n"
    "writes DIR/runs/<scenario>_s<seed>.{mcap,json,log}, DIR/plots/*.{svg,png}, "
    "DIR/summary.json,\n"
    "DIR/campaign.json (rates with 95% intervals per situation type from labels.json), "
    "DIR/report.html; exit 0 if every run ran and was analysed, 4 otherwise, 1 on usage errors\n";

const char* kReplayUsage =
    "usage: pelorus replay RECORDING [--graph CONFIG] [--set node.param=value]... [--out DIR]\n"
    "                      [--duration S] [--name NAME]\n"
    "Re-runs the run that produced RECORDING (a `pelorus eval` recording: its scenario, seed and\n"
    "graph come from the run JSON next to it) with the overrides given, e.g. other SB-MPC\n"
    "parameters, and compares the metrics of both. Writes NAME.{mcap,json} (default\n"
    "<run>_replay) into DIR/runs (DIR default: the suite folder of RECORDING) and\n"
    "DIR/replay_<run>.html.\n";

namespace {

std::string sanitise(const std::string& s) {
  std::string o;
  for (char c : s)
    o +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  return o;
}

std::string fmt_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char b[32];
  int t = int(std::lround(s));
  if (t >= 3600)
    std::snprintf(b, sizeof b, "%dh%02dm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(b, sizeof b, "%dm%02ds", t / 60, t % 60);
  else
    std::snprintf(b, sizeof b, "%ds", t);
  return b;
}

std::string yes_no(const Json* v) {
  if (!v || !v->is_bool()) return "-";
  return v->boolean() ? "YES" : "no";
}

std::string num(const Json* v, int digits) {
  if (!v || !v->is_number()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v->number());
  return b;
}

// Why a run failed, in its own words: the first line of its log that reports an
// error (the host's "[error]" lines and "error:" refusals name the node or the
// file:line:column), else the last non-empty line. A failed run's recording is
// usually empty, so anything read from it would only describe a consequence.
std::string first_error_line(const fs::path& log) {
  std::ifstream f(log);
  if (!f) return "no log at " + log.string();
  std::string line, last;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::string lower = line;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (lower.find("[error]") != std::string::npos || lower.find("error:") != std::string::npos ||
        lower.find("[critical]") != std::string::npos)
      return line;
    last = line;
  }
  return last.empty() ? "the log " + log.string() + " is empty" : last;
}

}  // namespace

Json read_json_file(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    return Json::parse(ss.str());
  } catch (const JsonError& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void write_json_file(const std::string& path, const Json& j) {
  // Write then rename, so an interrupted suite never leaves a truncated JSON
  // that would mark a run as done. The temporary name is per host and process:
  // shards on several machines write the same plan.json into one shared folder.
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  std::string tmp = path + ".tmp." + sanitise(host) + "." + std::to_string(getpid());
  {
    std::ofstream f(tmp);
    f << j.dump(2) << "\n";
    if (!f) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  // A failed rename (the target is a folder, or the folder went away) must not
  // leave the temporary behind: a resumed or merged suite would count it.
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw std::runtime_error("cannot write " + path + ": " + ec.message());
  }
}

void parse_shard_option(const std::string& v, int& k, int& n) {
  auto slash = v.find('/');
  auto bad = [&] {
    return std::invalid_argument("--shard expects K/N with 1 <= K <= N (e.g. 3/8), got '" + v +
                                 "'");
  };
  if (slash == std::string::npos) throw bad();
  try {
    k = int(parse_number_arg("--shard", v.substr(0, slash), 1, 1e6));
    n = int(parse_number_arg("--shard", v.substr(slash + 1), 1, 1e6));
  } catch (const std::invalid_argument&) {
    throw bad();
  }
  if (k > n || v.substr(0, slash) != std::to_string(k) || v.substr(slash + 1) != std::to_string(n))
    throw bad();
}

std::vector<size_t> shard_indices(const std::vector<std::string>& names, int k, int n) {
  if (n < 1 || k < 1 || k > n) throw std::invalid_argument("shard_indices: need 1 <= k <= n");
  auto fnv1a = [](const std::string& s) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
      h ^= c;
      h *= 1099511628211ull;
    }
    return h;
  };
  std::vector<std::pair<uint64_t, size_t>> key;
  for (size_t i = 0; i < names.size(); ++i) key.push_back({fnv1a(names[i]), i});
  std::sort(key.begin(), key.end(), [&](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : names[a.second] < names[b.second];
  });
  std::vector<size_t> out;
  for (size_t p = size_t(k - 1); p < key.size(); p += size_t(n)) out.push_back(key[p].second);
  std::sort(out.begin(), out.end());
  return out;
}

EvalOptions parse_eval_args(const std::vector<std::string>& args, bool& help) {
  EvalOptions o;
  help = false;
  for (ArgReader r(args); r.next();) {
    const std::string& a = r.arg();
    if (a == "--help" || a == "-h")
      help = true;
    else if (a == "--graph")
      o.graph = r.value();
    else if (a == "--seeds")
      o.seeds = int(parse_number_arg(a, r.value(), 1, 100000));
    else if (a == "--jobs" || a == "-j")
      o.jobs = int(parse_number_arg(a, r.value(), 1, 256));
    else if (a == "--duration")
      o.duration_s = parse_number_arg(a, r.value(), 0, 1e9);
    else if (a == "--out")
      o.out_dir = r.value();
    else if (a == "--run-timeout")
      o.watchdog.timeout_s = parse_number_arg(a, r.value(), 0, 1e9);
    else if (a == "--kill-after")
      o.watchdog.kill_after_s = parse_number_arg(a, r.value(), 0, 1e6);
    else if (a == "--set")
      o.sets.push_back(r.value());
    else if (a == "--force")
      o.force = true;
    else if (a == "--no-report")
      o.report = false;
    else if (a == "--no-png")
      o.png = false;
    else if (a == "--discard-recordings")
      o.discard_recordings = true;
    else if (a == "--reanalyse")
      o.reanalyse = true;
    else if (a == "--d-safe")
      o.params.d_safe_m = parse_number_arg(a, r.value(), 1e-3, 1e6);
    else if (a == "--r-detect")
      o.params.r_detect_m = parse_number_arg(a, r.value(), 1, 1e7);
    else if (a == "--r-stand-on")
      o.params.r_stand_on_m = parse_number_arg(a, r.value(), 0, 1e7);
    else if (a == "--truth-topic")
      o.topics.truth = r.value();
    else if (a == "--colav-topic")
      o.topics.colav = r.value();
    else if (a == "--guidance-topic")
      o.topics.guidance = r.value();
    else if (a == "--diagnostics-topic")
      o.topics.diagnostics = r.value();
    else if (a == "--tracks-topic")
      o.topics.tracks = r.value();
    else if (a == "--track-loss")
      o.robust.track_loss.push_back(parse_track_loss_option(r.value()));
    else if (a == "--false-plots")
      parse_false_plots_option(r.value(), o.robust);
    else if (a == "--radar-noise")
      o.robust.radar_noise_scale = parse_number_arg(a, r.value(), 0, 100);
    else if (a == "--non-cooperating")
      o.robust.non_cooperating = true;
    else if (a == "--world") {
      o.world = r.value();
      if (o.world != "realistic" && o.world != "ideal")
        throw std::invalid_argument("--world expects realistic or ideal, got '" + o.world + "'");
    } else if (a == "--perturb") {
      const std::string v = r.value();
      if (v != "seed" && v != "none")
        throw std::invalid_argument("--perturb expects seed or none, got '" + v + "'");
      o.perturb = v == "seed";
    } else if (a == "--sim-node") {
      o.sim_node = r.value();
      if (o.sim_node.empty() || o.sim_node.find_first_of(".= ") != std::string::npos)
        throw std::invalid_argument("--sim-node expects a node name, got '" + o.sim_node + "'");
    } else if (a == "--radar-node") {
      if (!o.robust.radar_nodes_given) o.robust.radar_nodes.clear();
      o.robust.radar_nodes_given = true;
      std::string n = r.value();
      if (n.empty() || n.find_first_of(".= ") != std::string::npos)
        throw std::invalid_argument("--radar-node expects a node name, got '" + n + "'");
      o.robust.radar_nodes.push_back(n);
    } else if (a == "--shard")
      parse_shard_option(r.value(), o.shard_k, o.shard_n);
    else if (a == "--slurm")
      o.slurm = true;
    else if (a == "--partition")
      o.partition = r.value();
    else if (a == "--array-size")
      o.array_size = int(parse_number_arg(a, r.value(), 1, 1e6));
    else if (a == "--time") {
      o.time_limit = r.value();
      if (o.time_limit.empty() ||
          o.time_limit.find_first_not_of("0123456789:-") != std::string::npos)
        throw std::invalid_argument(
            "--time expects a Slurm time limit like HH:MM:SS or D-HH:MM, got '" + o.time_limit +
            "'");
    } else if (a == "--wait")
      o.wait = true;
    else if (a == "--resume")
      o.resume = true;
    else if (!a.empty() && a[0] == '-')
      throw std::invalid_argument("unknown option '" + a + "'");
    else
      o.inputs.push_back(a);
  }
  if (help) return o;
  if (o.slurm && o.shard_n)
    throw std::invalid_argument("--shard and --slurm exclude each other (--slurm sets the shards)");
  if (!o.slurm &&
      (!o.partition.empty() || o.array_size || !o.time_limit.empty() || o.wait || o.resume))
    throw std::invalid_argument(
        "--partition, --array-size, --time, --wait and --resume need --slurm");
  if (o.inputs.empty()) throw std::invalid_argument("no SCENARIO given");
  if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  return o;
}

std::vector<std::string> world_sets(const EvalOptions& o) {
  std::vector<std::string> r = {"vars.world=" + o.world};
  if (!o.perturb) r.push_back(o.sim_node + ".perturb_seed=0");
  return r;
}

std::vector<std::string> discover_scenarios(const std::vector<std::string>& inputs) {
  std::set<std::string> found;
  for (const auto& in : inputs) {
    std::error_code ec;
    fs::path p = fs::absolute(in, ec).lexically_normal();
    if (!fs::exists(p, ec)) throw std::runtime_error("scenario input '" + in + "' does not exist");
    if (fs::is_directory(p, ec)) {
      for (auto it = fs::recursive_directory_iterator(p, ec); !ec && it != fs::end(it);
           it.increment(ec)) {
        if (it->is_regular_file() && it->path().extension() == ".yaml")
          found.insert(it->path().lexically_normal().string());
      }
      if (ec) throw std::runtime_error("cannot list " + p.string() + ": " + ec.message());
    } else {
      found.insert(p.string());
    }
  }
  if (found.empty()) throw std::runtime_error("no *.yaml scenario found in the inputs");
  return {found.begin(), found.end()};
}

std::vector<std::string> scenario_names(const std::vector<std::string>& scenarios) {
  std::map<std::string, int> count;
  for (const auto& s : scenarios) count[fs::path(s).stem().string()]++;
  std::vector<std::string> out;
  std::set<std::string> used;
  for (const auto& s : scenarios) {
    fs::path p(s);
    std::string n = p.stem().string();
    if (count[n] > 1) n = p.parent_path().filename().string() + "_" + n;
    n = sanitise(n);
    std::string base = n;
    for (int k = 2; used.count(n); ++k) n = base + "_" + std::to_string(k);
    used.insert(n);
    out.push_back(n);
  }
  return out;
}

PathInfo path_of_scenario(const std::string& scenario) {
  PathInfo p;
  try {
    auto s = pelorus::scenario::load_scenario(scenario);
    for (size_t i = 0; i + 1 < s.own_mission.size(); ++i) {
      const auto& a = s.own_mission[i];
      const auto& b = s.own_mission[i + 1];
      p.leg_course_rad.push_back(std::atan2(b.east_m - a.east_m, b.north_m - a.north_m));
    }
  } catch (const std::exception&) {
    // Time lost then falls back to the LOS course (documented); the run's
    // own log says why the scenario did not load.
  }
  return p;
}

namespace {

// Situation type, label and the label-dependent judgements of a run (README,
// "Campaign statistics"). Without metrics only the type is known.
void set_label_fields(Json& j, const std::optional<ScenarioLabel>& label) {
  j.set("situation_type", label ? label->type : std::string("unlabelled"));
  if (!label) {
    j.set("label", Json());
    return;
  }
  Json l = Json::object();
  l.set("type", label->type);
  Json roles = Json::array();
  for (const auto& r : label->roles) roles.push(r);
  l.set("roles", roles);
  l.set("expected_first_side",
        label->expected_first_side ? Json(*label->expected_first_side) : Json());
  j.set("label", l);
}

}  // namespace

// Land polygons of the scenario (type land; no-go areas are not groundings). Empty if the
// scenario has none or cannot be read (the run's log says why).
std::vector<LandPolygon> land_of_scenario(const std::string& scenario) {
  std::vector<LandPolygon> out;
  try {
    auto s = pelorus::scenario::load_scenario(scenario);
    for (const auto& a : s.areas) {
      if (a.type != pelorus::scenario::AreaType::kLand) continue;
      LandPolygon p{a.name, {}};
      for (const auto& v : a.vertices) p.vertices.push_back({v.north_m, v.east_m});
      out.push_back(std::move(p));
    }
  } catch (const std::exception&) {
  }
  return out;
}

Json analyse_run(const std::string& exe, const std::string& out_dir, const RunIdentity& id_in,
                 const Topics& topics, const MetricParams& params, const Json* robustness, bool png,
                 const std::string& scenario_source) {
  RunIdentity id = id_in;
  std::optional<ScenarioLabel> label;
  try {
    label = label_for_scenario(scenario_source.empty() ? id.scenario : scenario_source);
  } catch (const std::exception& e) {
    id.error = e.what();
    Json j = run_json(id, nullptr);
    set_label_fields(j, std::nullopt);
    return j;
  }
  fs::path dir(out_dir);
  std::string log = (dir / "runs" / (id.name + ".log")).string();
  if (id.exit_code != 0 && id.exit_code != 130) {
    id.error = "run failed (exit " + std::to_string(id.exit_code) + "): " + first_error_line(log);
    Json j = run_json(id, nullptr);
    set_label_fields(j, label);
    if (robustness) j.set("robustness", *robustness);
    return j;
  }
  try {
    RunRecording rec = load_recording((dir / id.recording).string(), topics);
    auto trs = trajectories(rec.frames, rec.vessels);
    RunMetrics m =
        compute_metrics(trs, rec.colav, rec.guidance, path_of_scenario(id.scenario), params);
    m.tracking = tracking_metrics(trs, rec.tracks, params, rec.track_messages);
    const Trajectory* own = nullptr;
    for (const auto& t : trs)
      if (t.info.own_ship || (!own && t.info.id == 0)) own = &t;
    rec.land = land_of_scenario(id.scenario);
    if (own) m.land = land_metrics(*own, rec.land);
    auto files = write_run_plots(out_dir, id.name, rec, m, /*png=*/false);
    if (png && png_available()) {
      // In a child process (see eval_png_main); a failed PNG is logged, not a failed run.
      std::vector<std::string> argv = {exe, "eval-png"};
      for (const auto& f : files) {
        argv.push_back((dir / f).string());
        argv.push_back((dir / fs::path(f).replace_extension(".png")).string());
      }
      if (argv.size() > 2 && run_process(argv, log) != 0)
        std::cerr << "eval: " << id.name << ": some PNGs were not written (see " << log << ")\n";
    }
    Json j = run_json(id, &m);
    set_label_fields(j, label);
    const auto ws =
        wrong_first_side(label ? label->expected_first_side : std::nullopt, m.manoeuvre.side);
    j.set("wrong_side", ws ? Json(*ws) : Json());
    const StandOnResult so = stand_on_broken(trs, rec.colav, m, own_roles(m, label), params);
    j.set("stand_on_broken", so.applicable ? Json(so.broken) : Json());
    if (so.broken) {
      Json d = Json::object();
      d.set("obstacle", *so.obstacle);
      d.set("t_s", so.t_s);
      d.set("range_m", so.range_m);
      j.set("stand_on_broken_at", d);
    } else {
      j.set("stand_on_broken_at", Json());
    }
    Json missing = Json::array();
    for (const auto& t : rec.missing_topics) missing.push(t);
    j.set("missing_topics", missing);
    if (robustness) j.set("robustness", track_loss_effects(*robustness, trs, rec.colav));
    return j;
  } catch (const std::exception& e) {
    id.error = e.what();
    Json j = run_json(id, nullptr);
    set_label_fields(j, label);
    if (robustness) j.set("robustness", *robustness);
    return j;
  }
}

std::string summary_table(const Json& summary) {
  std::ostringstream o;
  char b[1024];
  int w = 4;
  for (const auto& r : summary.items())
    if (const Json* n = r.find("name"); n && n->is_string())
      w = std::max(w, int(std::min<size_t>(n->str().size(), 200)));
  std::snprintf(b, sizeof b, "%-*s %4s %5s %5s %7s %8s %6s %8s %-9s %7s %5s %7s %7s %7s %5s %4s\n",
                w, "run", "rc", "coll", "grnd", "land_d", "min_d", "d/ds", "man_t", "side", "range",
                "clear", "colregs", "dev_m", "lost_s", "sw", "rev");
  o << b;
  int coll = 0, failed = 0, grounded = 0;
  for (const auto& r : summary.items()) {
    const Json* e = r.find("error");
    if (e && e->is_string()) ++failed;
    if (const Json* c = r.find("collision"); c && c->is_bool() && c->boolean()) ++coll;
    if (const Json* g = r.find("grounding"); g && g->is_bool() && g->boolean()) ++grounded;
    std::string name = r.find("name") ? r.find("name")->str() : "?";
    std::snprintf(
        b, sizeof b, "%-*s %4s %5s %5s %7s %8s %6s %8s %-9s %7s %5s %7s %7s %7s %5s %4s\n", w,
        name.c_str(), num(r.find("exit_code"), 0).c_str(), yes_no(r.find("collision")).c_str(),
        yes_no(r.find("grounding")).c_str(), num(r.find("min_distance_to_land_m"), 1).c_str(),
        num(r.find("min_distance_m"), 1).c_str(), num(r.find("min_distance_ratio"), 2).c_str(),
        num(r.find("first_manoeuvre_time_s"), 1).c_str(),
        r.find("first_manoeuvre_side") && r.find("first_manoeuvre_side")->is_string()
            ? r.find("first_manoeuvre_side")->str().c_str()
            : "-",
        num(r.find("range_at_first_manoeuvre_m"), 0).c_str(),
        yes_no(r.find("manoeuvre_clear")).c_str(), num(r.find("colregs_score"), 2).c_str(),
        num(r.find("path_deviation_m"), 1).c_str(), num(r.find("time_lost_s"), 1).c_str(),
        num(r.find("decisions_switched"), 0).c_str(), num(r.find("side_reversals"), 0).c_str());
    o << b;
    if (e && e->is_string()) o << "    error: " << e->str() << "\n";
  }
  o << summary.items().size() << " runs, " << coll << " with hull contact, " << grounded
    << " grounded, " << failed << " not analysed\n";
  return o.str();
}

namespace {

struct Job {
  RunIdentity id;
  std::string scenario_source;  // the input file when the run uses a derived copy
  bool done_before = false;
  bool reanalyse = false;  // analyse the existing recording again, do not run
};

std::vector<std::string> worker_argv(const std::string& exe, const std::string& graph,
                                     const std::string& scenario, int64_t seed,
                                     const std::string& record,
                                     const std::optional<double>& duration,
                                     const std::vector<std::string>& sets) {
  std::vector<std::string> a = {exe,
                                "run",
                                graph,
                                "--set",
                                "vars.scenario=" + scenario,
                                "--seed",
                                std::to_string(seed),
                                "--record",
                                record,
                                "--log-level",
                                "warn"};
  if (duration) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", *duration);
    a.push_back("--duration");
    a.push_back(b);
  }
  for (const auto& s : sets) a.push_back("--set"), a.push_back(s);
  return a;
}

Json with_run_args(Json j, const std::optional<double>& duration,
                   const std::vector<std::string>& sets) {
  j.set("duration_limit_s", duration ? Json(*duration) : Json());
  Json s = Json::array();
  for (const auto& x : sets) s.push(x);
  j.set("sets", s);
  return j;
}

}  // namespace

Json plan_json(const std::vector<RunIdentity>& runs) {
  Json p = Json::object();
  p.set("format", "pelorus.eval-plan/1");
  Json a = Json::array();
  for (const auto& r : runs) {
    Json x = Json::object();
    x.set("name", r.name);
    x.set("scenario", r.scenario);
    x.set("graph", r.graph);
    x.set("seed", double(r.seed));
    x.set("recording", r.recording);
    a.push(std::move(x));
  }
  p.set("runs", a);
  return p;
}

int write_suite_outputs(const std::string& out_dir, const Json& summary, bool report, bool print) {
  fs::path out(out_dir);
  const Json campaign = campaign_json(summary);
  try {
    write_json_file(out / "summary.json", summary);
    write_json_file(out / "campaign.json", campaign);
    if (report)
      write_report(out.string(), summary, "Pelorus evaluation: " + out.filename().string(),
                   "report.html", &campaign);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  }
  if (!print) return 0;
  std::cout << summary_table(summary);
  std::cout << campaign_table(campaign);
  std::cout << "summary: " << (out / "summary.json").string() << "\n";
  std::cout << "campaign: " << (out / "campaign.json").string() << "\n";
  if (report) std::cout << "report:  " << (out / "report.html").string() << "\n";
  return 0;
}

namespace {
struct Interrupted {};

// A run counts as done on resume only if it finished and was analysed: a
// killed or failed run (or a damaged result file) is run again.
bool finished_ok(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return false;
  try {
    Json j = read_json_file(p);
    const Json* err = j.find("error");
    return j.num_or("exit_code", 1) == 0 && !(err && err->is_string());
  } catch (const std::exception&) {
    return false;
  }
}
}  // namespace

int eval_main(const std::string& exe, const std::vector<std::string>& args) {
  install_stop_signals();
  if (!args.empty() && args[0] == "merge")
    return merge_main(exe, std::vector<std::string>(args.begin() + 1, args.end()));
  EvalOptions o;
  bool help = false;
  try {
    o = parse_eval_args(args, help);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n" << kEvalUsage;
    return 1;
  }
  if (help) {
    std::cout << kEvalUsage;
    return 0;
  }
  if (exe.empty()) {
    std::cerr << "error: the host did not give its executable path\n";
    return 1;
  }
  std::vector<std::string> scenarios;
  try {
    scenarios = discover_scenarios(o.inputs);
    // A malformed labels.json is refused before anything runs, not found per run.
    for (const auto& s : scenarios) label_for_scenario(s);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  std::error_code ec;
  if (!fs::exists(o.graph, ec)) {
    std::cerr << "error: graph config '" << o.graph << "' does not exist (see --graph)\n";
    return 1;
  }
  std::string graph = fs::absolute(o.graph).lexically_normal().string();
  fs::path out = fs::absolute(o.out_dir).lexically_normal();
  fs::create_directories(out / "runs", ec);
  if (ec) {
    std::cerr << "error: cannot create " << (out / "runs").string() << ": " << ec.message() << "\n";
    return 1;
  }
  auto names = scenario_names(scenarios);
  // Knobs first, so that an explicit --set of the same parameter wins.
  std::vector<std::string> run_sets = world_sets(o);
  const std::vector<std::string> knobs = robustness_sets(o.robust);
  run_sets.insert(run_sets.end(), knobs.begin(), knobs.end());
  run_sets.insert(run_sets.end(), o.sets.begin(), o.sets.end());
  const Json robust = robustness_json(o.robust);
  std::vector<std::string> run_scenarios = scenarios;
  if (o.robust.non_cooperating) {
    for (size_t s = 0; s < scenarios.size(); ++s) {
      try {
        int changed = 0;
        run_scenarios[s] =
            write_non_cooperating(scenarios[s], (out / "scenarios").string(), names[s], &changed);
        std::cerr << "eval: " << names[s] << ": " << changed
                  << " colregs vessel(s) made non_cooperating -> " << run_scenarios[s] << "\n";
      } catch (const std::exception& e) {
        std::cerr << "error: --non-cooperating: " << scenarios[s] << ": " << e.what() << "\n";
        return 1;
      }
    }
  }
  std::vector<Job> jobs;
  for (size_t s = 0; s < scenarios.size(); ++s)
    for (int seed = 1; seed <= o.seeds; ++seed) {
      Job j;
      j.id.name = names[s] + "_s" + std::to_string(seed);
      j.id.scenario = run_scenarios[s];
      if (run_scenarios[s] != scenarios[s]) j.scenario_source = scenarios[s];
      j.id.graph = graph;
      j.id.seed = seed;
      j.id.recording = "runs/" + j.id.name + ".mcap";
      j.done_before = !o.force && finished_ok(out / "runs" / (j.id.name + ".json"));
      if (o.reanalyse && fs::exists(out / j.id.recording)) {
        j.reanalyse = true;
        j.done_before = false;
      }
      jobs.push_back(std::move(j));
    }
  std::vector<RunIdentity> ids;
  std::vector<std::string> run_names;
  for (const auto& j : jobs) ids.push_back(j.id), run_names.push_back(j.id.name);
  try {
    write_json_file(out / "plan.json", plan_json(ids));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  if (o.slurm) return slurm_main(exe, o, args, run_names);
  std::vector<char> in_shard(jobs.size(), 1);
  if (o.shard_n) {
    std::fill(in_shard.begin(), in_shard.end(), 0);
    for (size_t i : shard_indices(run_names, o.shard_k, o.shard_n)) in_shard[i] = 1;
  }
  size_t todo = 0, selected = 0;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!in_shard[i]) continue;
    ++selected;
    todo += !jobs[i].done_before;
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (o.png && !png_available())
    std::cerr << "eval: PNG export unavailable: this build has no librsvg-2.0/cairo (install "
                 "librsvg2-dev libcairo2-dev and reconfigure); plots are written as SVG only\n";
  std::cerr << "eval: " << jobs.size() << " runs (" << scenarios.size() << " scenarios x "
            << o.seeds << " seeds)";
  if (o.shard_n) std::cerr << ", shard " << o.shard_k << "/" << o.shard_n << " has " << selected;
  std::cerr << ", " << (selected - todo) << " already done, " << o.jobs << " parallel; output "
            << out.string() << "\n";

  std::mutex mu;
  std::condition_variable cv;
  size_t finished = 0;
  std::vector<std::string> lines;  // plain progress lines waiting to be printed
  std::atomic<size_t> next{0};
  // A worker killed by Ctrl-C (exit 130) is not a result: its JSON is not
  // written, so the run is redone on resume, and no further runs start.
  std::atomic<bool> interrupted{false};
  std::vector<size_t> order;
  for (size_t i = 0; i < jobs.size(); ++i)
    if (in_shard[i] && !jobs[i].done_before) order.push_back(i);
  auto t_start = std::chrono::steady_clock::now();

  auto worker = [&] {
    for (;;) {
      size_t k = next.fetch_add(1);
      if (k >= order.size()) return;
      Job& job = jobs[order[k]];
      if (interrupted || stop_requested()) {
        interrupted = true;
        std::lock_guard<std::mutex> g(mu);
        ++finished;
        cv.notify_all();
        continue;
      }
      auto t0 = std::chrono::steady_clock::now();
      fs::path log = out / "runs" / (job.id.name + ".log");
      std::error_code wec;  // per thread
      Json j;
      std::optional<double> duration = o.duration_s;
      std::vector<std::string> sets = run_sets;
      Json rob = robust;
      std::string killed;  // why the watchdog ended the run (empty: it exited by itself)
      try {
        if (job.reanalyse) {
          // Keep what the run itself was: its exit code and arguments.
          fs::path old_json = out / "runs" / (job.id.name + ".json");
          if (fs::exists(old_json)) {
            Json old = read_json_file(old_json);
            job.id.exit_code = int(old.num_or("exit_code", 0));
            const Json* d = old.find("duration_limit_s");
            duration = (d && d->is_number()) ? std::optional<double>(d->number()) : std::nullopt;
            sets.clear();
            if (const Json* ss = old.find("sets"); ss && ss->is_array())
              for (const auto& x : ss->items())
                if (x.is_string()) sets.push_back(x.str());
            if (const Json* r = old.find("robustness"); r && r->is_object()) rob = *r;
          }
        } else {
          fs::remove(log, wec);
          job.id.exit_code =
              run_process(worker_argv(exe, graph, job.id.scenario, job.id.seed,
                                      (out / job.id.recording).string(), o.duration_s, sets),
                          log.string(), o.watchdog, &killed);
        }
        // Stopped by a signal to the suite: not a result, re-run on resume. A
        // run the watchdog had to end is a failed result (retried on resume).
        if (killed.empty()) {
          if (stop_requested()) job.id.exit_code = 130;
          if (job.id.exit_code == 130) throw Interrupted{};
        }
        if (!killed.empty()) {
          RunIdentity id = job.id;
          id.error = "run failed (exit " + std::to_string(id.exit_code) + "): " + killed;
          j = run_json(id, nullptr);
          j.set("robustness", rob);
        } else {
          j = analyse_run(exe, out.string(), job.id, o.topics, o.params, &rob, o.png,
                          job.scenario_source);
        }
        // Radar-chain recordings hold every spoke (~1 GB per run); the JSON
        // and plots are all the report and replay need.
        if (o.discard_recordings && j.find("error") && j.find("error")->is_null()) {
          fs::remove(out / job.id.recording, wec);
          j.set("recording", Json());
        }
      } catch (const Interrupted&) {
        job.id.exit_code = 130;
      } catch (const std::exception& e) {
        RunIdentity id = job.id;
        id.exit_code = 127;
        id.error = e.what();
        j = run_json(id, nullptr);
        j.set("robustness", rob);
      }
      // The analysis itself was cut short (a killed run's result is already complete).
      if (stop_requested() && killed.empty()) job.id.exit_code = 130;
      if (!job.scenario_source.empty()) j.set("scenario_source", job.scenario_source);
      double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      j.set("wall_time_s", wall);
      j = with_run_args(std::move(j), duration, sets);
      std::string line;
      if (job.id.exit_code == 130) {
        interrupted = true;
        std::lock_guard<std::mutex> g(mu);
        ++finished;
        lines.push_back(job.id.name + ": interrupted, will be re-run on resume\n");
        cv.notify_all();
        continue;
      }
      try {
        write_json_file(out / "runs" / (job.id.name + ".json"), j);
      } catch (const std::exception& e) {
        line = "    error: " + std::string(e.what()) + "\n";
      }
      std::ostringstream l;
      const Json* err = j.find("error");
      l << job.id.name << ": exit " << job.id.exit_code;
      if (err && err->is_string()) {
        l << ", not analysed: " << err->str();
      } else {
        l << ", collision " << yes_no(j.find("collision")) << ", grounding "
          << yes_no(j.find("grounding")) << ", min distance " << num(j.find("min_distance_m"), 1)
          << " m, first manoeuvre " << j.find("first_manoeuvre_side")->str() << ", COLREGs "
          << num(j.find("colregs_score"), 2);
      }
      l << " (" << fmt_duration(wall) << ")";
      std::lock_guard<std::mutex> g(mu);
      ++finished;
      lines.push_back(l.str() + "\n" + line);
      cv.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::min<int>(o.jobs, int(std::max<size_t>(1, order.size()))); ++i)
    pool.emplace_back(worker);
  {
    std::unique_lock<std::mutex> lk(mu);
    size_t shown = 0;
    for (;;) {
      cv.wait_for(lk, std::chrono::seconds(1));
      double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
      double eta = finished ? el / double(finished) * double(order.size() - finished) : NAN;
      if (tty) {
        // Finished runs scroll above the bar; the bar itself is redrawn in place.
        std::string bar;
        const int width = 30;
        int fill = order.empty() ? width : int(width * finished / order.size());
        for (int i = 0; i < width; ++i) bar += i < fill ? '#' : '.';
        for (; shown < lines.size(); ++shown) std::cerr << "\r\033[K" << lines[shown];
        std::cerr << "\r\033[K[" << bar << "] " << finished << "/" << order.size() << "  elapsed "
                  << fmt_duration(el) << "  ETA " << (finished ? fmt_duration(eta) : "?")
                  << std::flush;
      } else {
        for (; shown < lines.size(); ++shown) {
          std::cerr << "eval: [" << (shown + 1) << "/" << order.size() << "] " << lines[shown];
          if (shown + 1 < order.size())
            std::cerr << "eval: elapsed " << fmt_duration(el) << ", ETA " << fmt_duration(eta)
                      << "\n";
        }
      }
      if (finished == order.size()) break;
    }
    if (tty) std::cerr << "\n";
  }
  for (auto& t : pool) t.join();
  if (stop_requested()) interrupted = true;  // also when the last run was killed, not skipped

  // The summary comes from the per-run files, so resumed and new runs are treated alike.
  Json summary = Json::array();
  bool all_ok = true;
  Json done = Json::array(), failed = Json::array(), shard_runs = Json::array();
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!in_shard[i]) continue;
    const Job& job = jobs[i];
    fs::path p = out / "runs" / (job.id.name + ".json");
    Json j;
    shard_runs.push(job.id.name);
    try {
      if (!fs::exists(p))
        throw std::runtime_error(
            "not run: the suite was interrupted (run the command again to resume)");
      j = read_json_file(p);
      done.push(job.id.name);
    } catch (const std::exception& e) {
      RunIdentity id = job.id;
      id.error = e.what();
      j = run_json(id, nullptr);
    }
    const Json* err = j.find("error");
    if ((err && err->is_string()) || j.num_or("exit_code", 1) != 0) {
      all_ok = false;
      failed.push(job.id.name);
    }
    summary.push(std::move(j));
  }
  if (o.shard_n) {
    // A shard writes no suite-level outputs (`pelorus eval merge` does), only
    // its status, which --slurm --wait/--resume and merge read.
    Json st = Json::object();
    st.set("shard", double(o.shard_k));
    st.set("shards", double(o.shard_n));
    st.set("runs", shard_runs);
    st.set("done", done);
    st.set("failed", failed);
    st.set("complete", done.items().size() == shard_runs.items().size());
    try {
      fs::create_directories(out / "shards");
      write_json_file(
          out / "shards" /
              (std::to_string(o.shard_k) + "-of-" + std::to_string(o.shard_n) + ".json"),
          st);
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 4;
    }
    if (interrupted) {
      std::cerr << "eval: interrupted; finished runs are kept, run the same command to resume\n";
      return 130;
    }
    std::cout << summary_table(summary);
    std::cout << "shard " << o.shard_k << "/" << o.shard_n << " done; merge the shards with `"
              << "pelorus eval merge " << out.string() << " --out DIR`\n";
    return all_ok ? 0 : 4;
  }
  if (int rc = write_suite_outputs(out.string(), summary, o.report, !interrupted)) return rc;
  if (interrupted) {
    std::cerr << "eval: interrupted; finished runs are kept, run the same command to resume\n";
    return 130;
  }
  return all_ok ? 0 : 4;
}

const char* kMergeUsage =
    "usage: pelorus eval merge DIR... --out DIR [--no-report]\n"
    "Makes summary.json, the report and every other suite-level output of a campaign from the\n"
    "per-run JSON of its shards (`pelorus eval ... --shard K/N --out DIR`; the shards may share\n"
    "one DIR or have one each). The runs and their order come from DIR/plan.json; a run found in\n"
    "no DIR is reported as not run (exit 4) with the shard that holds it. The files of runs found\n"
    "in a DIR other than --out (JSON, log, recording, plots) are hard-linked or copied into it.\n";

namespace {

// Hard link (recordings are large; shards on one file system share them) or copy.
void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  if (!fs::exists(from, ec)) return;
  if (fs::exists(to, ec) && fs::equivalent(from, to, ec)) return;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

bool same_dir(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return a == b;
}

}  // namespace

int merge_main(const std::string& exe, const std::vector<std::string>& args) {
  (void)exe;
  std::vector<fs::path> dirs;
  std::string out_arg;
  bool report = true;
  try {
    for (ArgReader r(args); r.next();) {
      const std::string& a = r.arg();
      if (a == "--help" || a == "-h") {
        std::cout << kMergeUsage;
        return 0;
      } else if (a == "--out") {
        out_arg = r.value();
      } else if (a == "--no-report")
        report = false;
      else if (!a.empty() && a[0] == '-')
        throw std::invalid_argument("unknown option '" + a + "'");
      else
        dirs.push_back(fs::absolute(a).lexically_normal());
    }
    if (dirs.empty()) throw std::invalid_argument("no shard DIR given");
    if (out_arg.empty()) throw std::invalid_argument("--out DIR is required");
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n" << kMergeUsage;
    return 1;
  }
  fs::path out = fs::absolute(out_arg).lexically_normal();
  // Every shard writes the plan of the whole campaign; they must agree on the runs.
  std::vector<Json> plans;
  std::vector<std::string> names;
  fs::path first_plan;
  for (const auto& d : dirs) {
    Json p;
    const fs::path pf = d / "plan.json";
    if (!fs::exists(pf)) {
      // A shard that never started (its own folder, empty or absent): its runs
      // are reported as not run below.
      std::cerr << "merge: " << d.string()
                << " has no plan.json (a shard that has not started?); its runs are missing\n";
      continue;
    }
    try {
      p = read_json_file(pf.string());
      const Json* runs = p.find("runs");
      if (!runs || !runs->is_array()) throw std::runtime_error(pf.string() + ": no 'runs' array");
      std::vector<std::string> n;
      for (const auto& r : runs->items()) {
        const Json* nm = r.find("name");
        if (!nm || !nm->is_string())
          throw std::runtime_error(pf.string() + ": a run without 'name'");
        n.push_back(nm->str());
      }
      if (plans.empty()) {
        names = n;
        first_plan = pf;
      } else if (n != names) {
        throw std::runtime_error(pf.string() + " lists other runs than " + first_plan.string() +
                                 ": the shards were not started with the same scenarios and "
                                 "--seeds, so they are not one campaign");
      }
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
    plans.push_back(std::move(p));
  }
  if (plans.empty()) {
    std::cerr << "error: no plan.json in any of the folders given (are they `pelorus eval` "
                 "output folders?)\n";
    return 1;
  }
  // Which shard holds a run, for the message about missing runs: the slices
  // follow from the names and the shard count of any shard's status file.
  std::set<int> shard_counts;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (!fs::is_directory(d / "shards", ec)) continue;
    for (const auto& e : fs::directory_iterator(d / "shards", ec)) {
      if (e.path().extension() != ".json") continue;
      try {
        shard_counts.insert(int(read_json_file(e.path().string()).num_or("shards", 0)));
      } catch (const std::exception&) {
        // A status file is only a hint for the message; the run JSON decide.
      }
    }
  }
  std::map<std::string, std::string> shard_of;
  if (shard_counts.size() == 1 && *shard_counts.begin() >= 1) {
    const int n = *shard_counts.begin();
    for (int k = 1; k <= n; ++k)
      for (size_t i : shard_indices(names, k, n))
        shard_of[names[i]] = std::to_string(k) + "/" + std::to_string(n);
  }
  std::error_code ec;
  fs::create_directories(out / "runs", ec);
  fs::create_directories(out / "plots", ec);
  if (ec) {
    std::cerr << "error: cannot create " << (out / "runs").string() << ": " << ec.message() << "\n";
    return 1;
  }
  Json summary = Json::array();
  bool all_ok = true;
  size_t missing = 0;
  const Json& plan_runs = *plans[0].find("runs");
  for (const auto& r : plan_runs.items()) {
    const std::string name = r.find("name")->str();
    const fs::path* src = nullptr;
    for (const auto& d : dirs)
      if (fs::exists(d / "runs" / (name + ".json"))) {
        src = &d;
        break;
      }
    Json j;
    try {
      if (!src) {
        auto k = shard_of.find(name);
        throw std::runtime_error("not run: no runs/" + name + ".json in the merged folders" +
                                 (k != shard_of.end() ? " (it belongs to shard " + k->second +
                                                            "; run that shard again, it resumes)"
                                                      : std::string()));
      }
      if (!same_dir(*src, out)) {
        for (const char* ext : {".json", ".log", ".mcap"})
          link_or_copy(*src / "runs" / (name + ext), out / "runs" / (name + ext));
        for (const auto& f : plot_files(name)) {
          link_or_copy(*src / f, out / f);
          link_or_copy(*src / fs::path(f).replace_extension(".png"),
                       out / fs::path(f).replace_extension(".png"));
        }
      }
      j = read_json_file((out / "runs" / (name + ".json")).string());
    } catch (const std::exception& e) {
      if (!src) ++missing;
      RunIdentity id;
      id.name = name;
      if (const Json* x = r.find("scenario"); x && x->is_string()) id.scenario = x->str();
      if (const Json* x = r.find("graph"); x && x->is_string()) id.graph = x->str();
      id.seed = int64_t(r.num_or("seed", 0));
      if (const Json* x = r.find("recording"); x && x->is_string()) id.recording = x->str();
      id.error = e.what();
      j = run_json(id, nullptr);
    }
    const Json* err = j.find("error");
    if ((err && err->is_string()) || j.num_or("exit_code", 1) != 0) all_ok = false;
    summary.push(std::move(j));
  }
  try {
    write_json_file((out / "plan.json").string(), plans[0]);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 4;
  }
  std::cerr << "merge: " << names.size() << " runs from " << dirs.size() << " folder(s), "
            << missing << " not run\n";
  if (int rc = write_suite_outputs(out.string(), summary, report)) return rc;
  return all_ok ? 0 : 4;
}

int replay_main(const std::string& exe, const std::vector<std::string>& args) {
  std::string recording, graph, out_arg, name;
  std::vector<std::string> sets;
  std::optional<double> duration;
  try {
    for (ArgReader r(args); r.next();) {
      const std::string& a = r.arg();
      if (a == "--help" || a == "-h") {
        std::cout << kReplayUsage;
        return 0;
      } else if (a == "--graph")
        graph = r.value();
      else if (a == "--set")
        sets.push_back(r.value());
      else if (a == "--out")
        out_arg = r.value();
      else if (a == "--name")
        name = sanitise(r.value());
      else if (a == "--duration")
        duration = parse_number_arg(a, r.value(), 0, 1e9);
      else if (!a.empty() && a[0] == '-')
        throw std::invalid_argument("unknown option '" + a + "'");
      else if (recording.empty())
        recording = a;
      else
        throw std::invalid_argument("unexpected argument '" + a + "'");
    }
    if (recording.empty()) throw std::invalid_argument("no RECORDING given");
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n" << kReplayUsage;
    return 1;
  }
  fs::path rec = fs::absolute(recording).lexically_normal();
  fs::path sidecar = rec;
  sidecar.replace_extension(".json");
  Json orig;
  try {
    orig = read_json_file(sidecar);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what()
              << "\nreplay needs the run JSON that `pelorus eval` writes next to its recording "
                 "(scenario, seed, graph); to re-run the decision layer open-loop on any "
                 "recording (a field run too), play its topics into the nodes with a graph's "
                 "'play:' section, e.g. pelorus run configs/replay-decision.yaml --set "
                 "vars.recording="
              << recording << "\n";
    return 1;
  }
  const Json* sc = orig.find("scenario");
  if (!sc || !sc->is_string()) {
    std::cerr << "error: " << sidecar.string() << " has no 'scenario'\n";
    return 1;
  }
  std::string orig_name = orig.find("name") && orig.find("name")->is_string()
                              ? orig.find("name")->str()
                              : rec.stem().string();
  if (graph.empty()) {
    const Json* g = orig.find("graph");
    graph = (g && g->is_string()) ? g->str() : "configs/default.yaml";
  }
  if (!duration) {
    const Json* d = orig.find("duration_limit_s");
    if (d && d->is_number()) duration = d->number();
  }
  std::vector<std::string> all_sets;
  if (const Json* s = orig.find("sets"); s && s->is_array())
    for (const auto& x : s->items())
      if (x.is_string()) all_sets.push_back(x.str());
  all_sets.insert(all_sets.end(), sets.begin(), sets.end());  // later --set wins
  // Default output: the suite folder, so that both runs' plots sit side by side.
  fs::path out = out_arg.empty()
                     ? (rec.parent_path().filename() == "runs" ? rec.parent_path().parent_path()
                                                               : rec.parent_path())
                     : fs::absolute(out_arg).lexically_normal();
  fs::create_directories(out / "runs");
  if (name.empty()) name = orig_name + "_replay";
  RunIdentity id;
  id.name = name;
  id.scenario = sc->str();
  id.graph = fs::absolute(graph).lexically_normal().string();
  id.seed = int64_t(orig.num_or("seed", 1));
  id.recording = "runs/" + name + ".mcap";
  fs::path log = out / "runs" / (name + ".log");
  fs::remove(log);
  std::cerr << "replay: re-running " << orig_name << " (scenario " << id.scenario << ", seed "
            << id.seed << ") with " << sets.size() << " override(s)\n";
  id.exit_code = run_process(worker_argv(exe, id.graph, id.scenario, id.seed,
                                         (out / id.recording).string(), duration, all_sets),
                             log.string());
  Topics topics;
  MetricParams params;
  if (const Json* d = orig.find("d_safe_m"); d && d->is_number()) params.d_safe_m = d->number();
  Json j = with_run_args(analyse_run(exe, out.string(), id, topics, params), duration, all_sets);
  j.set("replay_of", orig_name);
  write_json_file(out / "runs" / (name + ".json"), j);
  // The original's plots are only where its suite put them.
  if (!fs::exists(out / plot_files(orig_name)[0]) && fs::exists(rec)) {
    RunIdentity oid;
    oid.name = orig_name;
    oid.scenario = id.scenario;
    oid.recording = fs::relative(rec, out).string();
    analyse_run(exe, out.string(), oid, topics, params);
  }
  Json summary = Json::array();
  summary.push(orig);
  summary.push(j);
  write_report(out.string(), summary, "Pelorus replay: " + orig_name + " vs " + name,
               "replay_" + orig_name + ".html");
  std::cout << summary_table(summary);
  std::cout << "report: " << (out / ("replay_" + orig_name + ".html")).string() << "\n";
  const Json* err = j.find("error");
  return (id.exit_code == 0 && !(err && err->is_string())) ? 0 : 4;
}

}  // namespace pelorus::eval

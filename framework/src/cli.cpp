#include "cli.hpp"

#include <pelorus/abi/version.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <pelorus/sdk/args.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "foxglove.hpp"
#include "graph.hpp"
#include "loader.hpp"
#include "mcap.hpp"
#include "plugin_info.hpp"
#include "runtime.hpp"
#include "schema.hpp"

namespace pelorus::host {
namespace fs = std::filesystem;

namespace {

std::string g_exe_path;

const char* kUsage = R"(pelorus — plugin-based autonomy framework for surface vessels

usage: pelorus <command> [options]

commands:
  run CONFIG        run a graph (default configs/default.yaml)
      [--duration S] [--clock sim|wall] [--realtime-factor X] [--seed N]
      [--record FILE | --no-record] [--record-exclude TOPIC_GLOB]... [--foxglove-ws [HOST:]PORT]
      [--set node.param=value]... [--plugin-path DIR]... [--log-level trace|debug|info|warn|error]
  validate CONFIG   check a graph strictly without running it [--set ...] [--plugin-path DIR]
  plugins           list plugins and commands on the plugin path [--path DIR]... [--json]
  export RECORDING  export a recorded topic: --topic NAME [--format csv|jsonl] [--out FILE]
                    (--list shows the topics and what is missing; --recover reads an
                    unfinished or damaged recording up to the damage)
                    or Foxglove views: --to foxglove OUT.mcap [--origin LAT,LON]
  --version         host and ABI versions
%s
exit codes: 0 ok, 1 usage, 2 config error, 3 plugin load/ABI error, 4 runtime failure,
            130 interrupted (recording flushed)
plugin path: --plugin-path, then $PELORUS_PLUGIN_PATH (':'-separated), then the graph's
             plugin_path, then <exe>/../plugins and <exe>/../lib/pelorus/plugins
)";

struct Common {
  std::vector<std::string> plugin_paths;
  std::vector<std::string> sets;
  std::string log_level = "info";
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, sep))
    if (!x.empty()) out.push_back(x);
  return out;
}

std::vector<std::string> search_path(const std::vector<std::string>& cli,
                                     const std::vector<std::string>& graph) {
  std::vector<std::string> dirs = cli;
  if (const char* env = std::getenv("PELORUS_PLUGIN_PATH"))
    for (auto& d : split(env, ':')) dirs.push_back(d);
  dirs.insert(dirs.end(), graph.begin(), graph.end());
  fs::path exe_dir = fs::path(g_exe_path).parent_path();
  dirs.push_back((exe_dir / ".." / "plugins").lexically_normal().string());
  dirs.push_back((exe_dir / ".." / "lib" / "pelorus" / "plugins").lexically_normal().string());
  return dirs;
}

std::string join_path(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ":" : "") + v[i];
  return s;
}

bool valid_log_level(const std::string& level) {
  // spdlog maps every unknown name to "off", which would silence errors too.
  for (const char* l :
       {"trace", "debug", "info", "warn", "warning", "error", "err", "critical", "off"})
    if (level == l) return true;
  return false;
}

void setup_logging(const std::string& level) {
  static bool done = false;
  if (!done) {
    auto logger = spdlog::stderr_color_mt("pelorus");
    spdlog::set_default_logger(logger);
    spdlog::set_pattern("[%^%l%$] [%n] %v");
    done = true;
  }
  spdlog::set_level(spdlog::level::from_str(level));
}

void say(const char* s) {
  ssize_t r = ::write(STDERR_FILENO, s, std::strlen(s));
  (void)r;
}

// Async-signal-safe. Before a run there is nothing to flush: exit at once
// (this also interrupts a long validation). During a run the first signal
// stops it after the current tick; a second one means a node does not return:
// exit now, naming it (the recording then lacks its footer; `export --recover`).
void on_signal(int) {
  static std::atomic<int> count{0};
  const int k = ++count;
  if (!g_running.load()) {
    say("pelorus: interrupted\n");
    _exit(kExitInterrupted);
  }
  if (k == 1) {
    g_stop_requested.store(true);
    return;
  }
  const char* node = g_current_node.load();
  const char* call = g_current_call.load();
  say("pelorus: interrupted again");
  if (node) {
    say(" while node '");
    say(node);
    say("' was in ");
    say(call ? call : "a call");
    say("()");
  }
  say("; exiting now without closing the recording\n");
  _exit(kExitInterrupted);
}

void install_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

void print_load_problems(const PluginRegistry& reg) {
  for (const auto& e : reg.errors()) spdlog::warn("plugin library {}: {}", e.path, e.reason);
  for (const auto& w : reg.warnings()) spdlog::warn("{}", w);
}

// Loads and validates; returns an exit code (0 = graph ready).
int prepare_unguarded(const std::string& config, const Common& c, PluginRegistry& reg,
                      Graph& graph) {
  std::vector<std::string> errors;
  RawGraph raw = load_raw_graph(config, c.sets, errors);
  if (!errors.empty()) {
    for (const auto& e : errors) std::cerr << "error: " << e << "\n";
    return kExitConfig;
  }
  // Only the libraries this graph needs: stop scanning once every plugin id it
  // names is provided (all are scanned when an id is computed from a variable).
  std::set<std::string> ids;
  bool computed = false;
  auto want = [&](const RawNode& n) {
    auto it = n.fields.find("plugin");
    if (it == n.fields.end() || !it->second.value.IsScalar()) return;
    const std::string& id = it->second.value.Scalar();
    computed |= id.find("${") != std::string::npos;
    ids.insert(id);
  };
  for (const auto& n : raw.nodes) want(n);
  if (raw.transport) want(*raw.transport);
  reg.scan(search_path(c.plugin_paths, raw.plugin_paths), [&](const PluginRegistry& r) {
    if (computed || g_stop_requested.load()) return g_stop_requested.load();
    for (const auto& id : ids)
      if (!r.find(id)) return false;
    return true;
  });
  graph = resolve_graph(raw, reg, errors);
  if (!errors.empty()) {
    for (const auto& e : errors) std::cerr << "error: " << e << "\n";
    // An unknown id caused by a library that failed to load (e.g. ABI mismatch) is a load error.
    return graph.unknown_plugin && !reg.errors().empty() ? kExitPluginLoad : kExitConfig;
  }
  print_load_problems(reg);
  return kExitOk;
}

int prepare(const std::string& config, const Common& c, PluginRegistry& reg, Graph& graph) {
  try {
    return prepare_unguarded(config, c, reg, graph);
  } catch (const std::exception& e) {
    // A refusal without a location is still better than an abort.
    std::cerr << "error: " << config << ": " << e.what() << "\n";
    return kExitConfig;
  }
}

bool take(int& i, int argc, char** argv, std::string& out) {
  if (i + 1 >= argc) {
    std::cerr << "error: " << argv[i] << " needs a value\n";
    return false;
  }
  out = argv[++i];
  return true;
}

void print_run_usage(bool validate_only) {
  std::cout << (validate_only ? "usage: pelorus validate CONFIG [--set node.param=value]... "
                                "[--plugin-path DIR]...\n"
                              : "usage: pelorus run CONFIG [--duration S] [--clock sim|wall] "
                                "[--realtime-factor X]\n"
                                "                   [--seed N] [--record FILE | --no-record] "
                                "[--record-exclude TOPIC_GLOB]...\n"
                                "                   [--set node.param=value]...\n"
                                "                   [--process NAME [--peer-timeout S]]\n"
                                "                   [--foxglove-ws [HOST:]PORT]\n"
                                "                   [--plugin-path DIR]... [--log-level LEVEL]\n"
                                "  --process NAME  run only the nodes placed in process NAME of a "
                                "graph with\n"
                                "                  'processes:'; the other processes run the other "
                                "parts\n"
                                "  --foxglove-ws [HOST:]PORT  serve the Foxglove views live "
                                "(foxglove.websocket.v1;\n"
                                "                  HOST 127.0.0.1 unless given)\n");
}

// The options of `pelorus run` / `validate`. Returns an exit code when the command must end
// here (--help, a usage error), nothing when it goes on.
std::optional<int> parse_run_args(int argc, char** argv, bool validate_only, Common& c,
                                  RunOptions& opt, std::string& config) {
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i], v;
    if (a == "--help" || a == "-h") {
      print_run_usage(validate_only);
      return 0;
    }
    auto num = [&](double& d, double max = 1e300) {
      if (!take(i, argc, argv, v)) return false;
      try {
        d = parse_number_arg(a, v, 0, max);
      } catch (const std::invalid_argument& e) {
        std::cerr << "error: " << e.what() << "\n";
        return false;
      }
      return true;
    };
    if (a == "--set") {
      if (!take(i, argc, argv, v)) return kExitUsage;
      c.sets.push_back(v);
    } else if (a == "--plugin-path") {
      if (!take(i, argc, argv, v)) return kExitUsage;
      c.plugin_paths.push_back(v);
    } else if (a == "--log-level") {
      if (!take(i, argc, argv, c.log_level)) return kExitUsage;
      if (!valid_log_level(c.log_level)) {
        std::cerr << "error: --log-level must be trace, debug, info, warn, error or off, not '"
                  << c.log_level << "'\n";
        return kExitUsage;
      }
    } else if (!validate_only && a == "--duration") {
      if (!num(opt.duration_s, kMaxDurationS)) return kExitUsage;
    } else if (!validate_only && a == "--realtime-factor") {
      if (!num(opt.realtime_factor, kMaxRealtimeFactor)) return kExitUsage;
      if (opt.realtime_factor > 0 && opt.realtime_factor < kMinRealtimeFactor) {
        std::cerr << "error: --realtime-factor must be 0 (as fast as possible) or in ["
                  << kMinRealtimeFactor << ", " << kMaxRealtimeFactor << "]\n";
        return kExitUsage;
      }
    } else if (!validate_only && a == "--seed") {
      double s;
      if (!num(s, kMaxSeed)) return kExitUsage;
      if (std::floor(s) != s) {
        std::cerr << "error: --seed expects an integer, got '" << v << "'\n";
        return kExitUsage;
      }
      opt.seed = int64_t(s);
      // Also the graph's clock.seed, so that ${seed} in the graph is this seed.
      c.sets.push_back("clock.seed=" + std::to_string(opt.seed));
    } else if (!validate_only && a == "--record") {
      if (!take(i, argc, argv, opt.record_path)) return kExitUsage;
    } else if (!validate_only && a == "--no-record")
      opt.no_record = true;
    else if (!validate_only && a == "--record-exclude") {
      if (!take(i, argc, argv, v)) return kExitUsage;
      opt.record_exclude.push_back(v);
    } else if (!validate_only && a == "--foxglove-ws") {
      if (!take(i, argc, argv, opt.foxglove_ws)) return kExitUsage;
    } else if (!validate_only && a == "--process") {
      if (!take(i, argc, argv, opt.process)) return kExitUsage;
    } else if (!validate_only && a == "--peer-timeout") {
      if (!num(opt.peer_timeout_s, kMaxDurationS)) return kExitUsage;
    } else if (!validate_only && a == "--clock") {
      std::string mode;
      if (!take(i, argc, argv, mode)) return kExitUsage;
      opt.clock_mode = parse_clock_mode(mode);
      if (!opt.clock_mode) {
        std::cerr << "error: --clock must be sim or wall\n";
        return kExitUsage;
      }
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "error: unknown option '" << a << "' (see --help)\n";
      return kExitUsage;
    } else if (config.empty())
      config = a;
    else {
      std::cerr << "error: unexpected argument '" << a << "'\n";
      return kExitUsage;
    }
  }
  return std::nullopt;
}

void print_valid(const std::string& config, const Graph& graph) {
  std::cout << config << ": valid (" << graph.nodes.size() << " nodes, " << graph.connections.size()
            << " connections";
  if (!graph.processes.empty()) {
    std::cout << "; processes:";
    for (size_t p = 0; p < graph.processes.size(); ++p) {
      size_t k = 0;
      for (const auto& n : graph.nodes) k += n.process == p;
      std::cout << (p ? ", " : " ") << graph.processes[p] << " (" << k << " nodes)";
    }
  }
  std::cout << ")\n";
}

int cmd_run(int argc, char** argv, bool validate_only) {
  Common c;
  RunOptions opt;
  std::string config;
  if (auto rc = parse_run_args(argc, argv, validate_only, c, opt, config)) return *rc;
  if (config.empty()) config = "configs/default.yaml";
  setup_logging(c.log_level);
  PluginRegistry reg;
  Graph graph;
  int rc = prepare(config, c, reg, graph);
  if (rc != kExitOk) return rc;
  if (validate_only) {
    print_valid(config, graph);
    return kExitOk;
  }
  return run_graph(graph, opt);
}

// A JSON string literal; bytes that are not UTF-8 become U+FFFD so that a line stays JSON.
std::string json_str(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

int cmd_plugins(int argc, char** argv) {
  std::vector<std::string> dirs;
  std::string manifest;
  bool json = false;
  const char* usage = "usage: pelorus plugins [--path DIR]... [--json] | --manifest LIBRARY.so\n";
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i], v;
    if (a == "--path") {
      if (!take(i, argc, argv, v)) return kExitUsage;
      dirs.push_back(v);
    } else if (a == "--manifest") {
      if (!take(i, argc, argv, manifest)) return kExitUsage;
    } else if (a == "--json")
      json = true;
    else if (a == "--help" || a == "-h") {
      std::cout << usage;
      return 0;
    } else {
      std::cerr << "error: unknown option '" << a << "'\n" << usage;
      return kExitUsage;
    }
  }
  setup_logging("warn");
  PluginRegistry reg;
  if (!manifest.empty()) {
    // One library, loaded on its own: its manifest must not depend on the plugin path.
    if (!reg.load_file(manifest)) {
      for (const auto& e : reg.errors())
        std::cerr << "error: " << e.path << ": " << e.reason << "\n";
      return kExitPluginLoad;
    }
    std::string text = library_manifest_yaml(reg, manifest);
    if (text.empty()) {
      std::cerr << "error: " << manifest << ": the library provides no plugin and no command\n";
      return kExitPluginLoad;
    }
    std::cout << text;
    return kExitOk;
  }
  reg.scan(search_path(dirs, {}));
  if (json) {
    std::cout << registry_json(reg).dump(1) << "\n";
    return reg.errors().empty() ? kExitOk : kExitPluginLoad;
  }
  for (const auto& [id, p] : reg.plugins()) {
    const auto* d = p.desc;
    std::cout << id << "  (" << kind_name(d->kind) << ", " << d->version << ")  " << d->name
              << "\n";
    if (d->description && *d->description) std::cout << "    " << d->description << "\n";
    std::cout << "    library: " << p.library->path << "\n";
    for (uint32_t i = 0; i < d->input_count; ++i)
      std::cout << "    in  " << d->inputs[i].name << " : " << d->inputs[i].schema << "/"
                << d->inputs[i].schema_version
                << ((d->inputs[i].flags & PEL_PORT_REQUIRED) ? " (required)" : "") << "\n";
    for (uint32_t i = 0; i < d->output_count; ++i)
      std::cout << "    out " << d->outputs[i].name << " : " << d->outputs[i].schema << "/"
                << d->outputs[i].schema_version << "\n";
    for (uint32_t i = 0; i < d->param_count; ++i) {
      const auto& pd = d->params[i];
      std::cout << "    param " << pd.name << " : " << param_type_name(pd.type);
      if (pd.default_yaml)
        std::cout << " = " << pd.default_yaml;
      else if (pd.flags & PEL_PARAM_REQUIRED)
        std::cout << " (required)";
      if (pd.flags & (PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX))
        std::cout << " in [" << pd.min << ", " << pd.max << "]";
      for (uint32_t c = 0; c < pd.choice_count; ++c)
        std::cout << (c ? " | " : " one of ") << pd.choices[c];
      if (pd.unit && *pd.unit) std::cout << " " << pd.unit;
      if (pd.description && *pd.description) std::cout << "  — " << pd.description;
      std::cout << "\n";
    }
  }
  for (const auto& sc : all_schemas()) {
    if (sc.origin == "built-in") continue;
    std::cout << "message " << sc.name << "/" << sc.version << "  (" << sc.size << " bytes)  "
              << sc.doc << "\n    library: " << sc.origin << "\n";
    auto field = [](const char* indent, const Field& f) {
      std::cout << indent << f.name;
      if (f.array || f.type == FieldType::Chars) std::cout << "[" << f.count << "]";
      if (!f.unit.empty()) std::cout << " " << f.unit;
      if (!f.doc.empty()) std::cout << "  — " << f.doc;
      std::cout << "\n";
    };
    for (const auto& f : sc.fields) field("    ", f);
    for (const auto& sp : sc.spans) {
      std::cout << "    " << sp.name << "[]" << (sp.doc.empty() ? "" : "  — " + sp.doc) << "\n";
      for (const auto& f : sp.item_fields) field("      ", f);
    }
  }
  for (const auto& [name, c] : reg.commands())
    std::cout << "command " << name << "  — " << (c.desc->summary ? c.desc->summary : "") << "  ("
              << c.library->path << ")\n";
  for (const auto& e : reg.errors()) std::cout << "error: " << e.path << ": " << e.reason << "\n";
  return reg.errors().empty() ? kExitOk : kExitPluginLoad;
}

// ---- export ------------------------------------------------------------------
// One value of a numeric field at `p`; returns its size in bytes.
size_t print_value(std::ostream& o, FieldType t, const uint8_t* p, bool json) {
  auto rd = [&](auto v) {
    std::memcpy(&v, p, sizeof v);
    return v;
  };
  auto real = [&](double v) {
    if (json && !std::isfinite(v))
      o << "null";
    else
      o << v;
  };
  switch (t) {
    case FieldType::F64:
      real(rd(0.0));
      return 8;
    case FieldType::F32:
      real(rd(0.0f));
      return 4;
    case FieldType::I64:
      o << rd(int64_t(0));
      return 8;
    case FieldType::U64:
      o << rd(uint64_t(0));
      return 8;
    case FieldType::I32:
      o << rd(int32_t(0));
      return 4;
    case FieldType::U32:
      o << rd(uint32_t(0));
      return 4;
    case FieldType::I16:
      o << rd(int16_t(0));
      return 2;
    case FieldType::U16:
      o << rd(uint16_t(0));
      return 2;
    case FieldType::I8:
      o << int(rd(int8_t(0)));
      return 1;
    case FieldType::U8:
    case FieldType::Chars:
      o << unsigned(rd(uint8_t(0)));
      return 1;
  }
  return 1;
}

std::string field_value(const Field& f, const uint8_t* base, bool json) {
  std::ostringstream o;
  o.precision(17);
  const uint8_t* p = base + f.offset;
  if (f.type == FieldType::Chars) {
    std::string s(reinterpret_cast<const char*>(p),
                  strnlen(reinterpret_cast<const char*>(p), f.count));
    o << (json ? json_str(s) : s);
  } else if (!f.array) {
    print_value(o, f.type, p, json);
  } else {
    o << (json ? "[" : "");
    for (uint32_t i = 0; i < f.count; ++i) {
      if (i) o << (json ? "," : ";");
      p += print_value(o, f.type, p, json);
    }
    o << (json ? "]" : "");
  }
  return o.str();
}

// `export --to foxglove OUT.mcap`: the options checked here, the work in foxglove.cpp.
int export_views(const std::string& file, const std::string& to, const std::string& out,
                 const std::string& origin, const std::string& compression, bool recover) {
  if (file.empty() || to != "foxglove" || out.empty()) {
    std::cerr << "error: usage: pelorus export RECORDING --to foxglove OUT.mcap\n";
    return kExitUsage;
  }
  McapCompression c;
  if (!parse_mcap_compression(compression, &c)) {
    std::cerr << "error: --compression must be none, lz4 or zstd, not '" << compression << "'\n";
    return kExitUsage;
  }
  std::optional<std::pair<double, double>> o;
  if (!origin.empty()) {
    double lat = NAN, lon = NAN;
    char tail = 0;
    if (std::sscanf(origin.c_str(), "%lf,%lf%c", &lat, &lon, &tail) != 2 || !std::isfinite(lat) ||
        !std::isfinite(lon) || std::fabs(lat) > 90 || std::fabs(lon) > 180) {
      std::cerr << "error: --origin must be LAT,LON in degrees (|LAT| <= 90, |LON| <= 180), not '"
                << origin << "'\n";
      return kExitUsage;
    }
    o = std::make_pair(lat, lon);
  }
  if (std::filesystem::exists(out) && std::filesystem::exists(file) &&
      std::filesystem::equivalent(out, file)) {
    std::cerr << "error: the output " << out << " is the recording itself\n";
    return kExitUsage;
  }
  setup_logging("warn");
  return export_foxglove(file, out, recover, o, c);
}

struct ExportArgs {
  std::string file, topic, format = "csv", out_path, to, to_path, origin, compression = "zstd";
  bool list = false, recover = false;
};

void print_export_usage() {
  std::cout << "usage: pelorus export RECORDING (--list | --topic /node/port [--format "
               "csv|jsonl] [--out FILE]) [--recover]\n"
               "  --list     topics and message counts; on an unfinished or damaged "
               "recording\n"
               "             also what is missing\n"
               "  --recover  export what is readable from an unfinished or damaged "
               "recording\n"
               "       pelorus export RECORDING --to foxglove OUT.mcap [--origin LAT,LON] "
               "[--compression none|lz4|zstd] [--recover]\n"
               "  --to foxglove  Foxglove views (3D scene, map fixes, radar, log, decisions) "
               "as JSON\n"
               "             channels with Foxglove schemas; --origin: WGS-84 degrees of the "
               "graph\n"
               "             origin where the navigation has no latitude/longitude\n";
}

// Fills `a`; returns -1 to go on, else the exit code (0 after --help).
int parse_export_args(int argc, char** argv, ExportArgs& a) {
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--to") {  // --to foxglove OUT.mcap
      if (!take(i, argc, argv, a.to) || !take(i, argc, argv, a.to_path)) return kExitUsage;
    } else if (arg == "--origin") {
      if (!take(i, argc, argv, a.origin)) return kExitUsage;
    } else if (arg == "--compression") {
      if (!take(i, argc, argv, a.compression)) return kExitUsage;
    } else if (arg == "--topic") {
      if (!take(i, argc, argv, a.topic)) return kExitUsage;
    } else if (arg == "--format") {
      if (!take(i, argc, argv, a.format)) return kExitUsage;
    } else if (arg == "--out") {
      if (!take(i, argc, argv, a.out_path)) return kExitUsage;
    } else if (arg == "--list")
      a.list = true;
    else if (arg == "--recover")
      a.recover = true;
    else if (arg == "--help" || arg == "-h") {
      print_export_usage();
      return 0;
    } else if (a.file.empty())
      a.file = arg;
    else {
      std::cerr << "error: unexpected argument '" << arg << "'\n";
      return kExitUsage;
    }
  }
  return -1;
}

// Writes the messages of one topic as CSV or JSON lines; what it cannot decode is
// counted by reason (reported once, on stderr).
class TopicExporter {
 public:
  TopicExporter(const McapReader& r, const ExportArgs& a, std::ostream& out)
      : r_(r), a_(a), out_(out) {}

  void message(const McapMessage& m) {
    auto chit = r_.channels().find(m.channel);
    if (chit == r_.channels().end()) {
      skipped_["message names channel " + std::to_string(m.channel) +
               ", which no Channel record defines"]++;
      return;
    }
    const auto& ch = chit->second;
    if (ch.topic != a_.topic) return;
    found_ = true;
    if (ch.encoding == "json") {  // host events such as /_pelorus/links: already JSON
      out_ << std::string(reinterpret_cast<const char*>(m.data), m.size) << "\n";
      return;
    }
    const Schema* s = schema_of(ch);
    if (!s) return;
    MessageBuffer buf;
    std::string e;
    if (!deserialise(*s, m.data, m.size, buf, &e)) {
      if (skipped_["malformed messages"]++ < 5)
        spdlog::warn("message {} at {} ns skipped: {}", m.sequence, m.log_time, e);
      return;
    }
    const auto* base = static_cast<const uint8_t*>(buf.view());
    if (a_.format == "jsonl")
      jsonl(*s, m, base);
    else
      csv(*s, m, base);
  }

  bool found() const { return found_; }
  void report_skipped() const {
    for (const auto& [why, k] : skipped_)
      std::cerr << "warning: " << k << " skipped: " << why << "\n";
  }

 private:
  // The layout of a channel's messages: the host's, or for a type no plugin told
  // this host about, the one the recording stores. nullptr (counted) if neither.
  const Schema* schema_of(const McapChannel& ch) {
    auto scit = r_.schemas().find(ch.schema_id);
    if (scit == r_.schemas().end()) {
      skipped_["channel " + ch.topic + " names schema " + std::to_string(ch.schema_id) +
               ", which no Schema record defines"]++;
      return nullptr;
    }
    std::string sname = scit->second.name;
    sname = sname.substr(0, sname.rfind('/'));
    if (const Schema* s = find_schema(sname)) return s;
    auto [it, fresh] = recorded_.try_emplace(ch.schema_id);
    std::string why;
    if (fresh && (!parse_schema_description(scit->second.data, it->second, &why) ||
                  it->second.name != sname)) {
      std::cerr << "warning: schema '" << scit->second.name << "' of " << ch.topic
                << ": its stored layout is unreadable: "
                << (why.empty() ? "it names another schema" : why) << "\n";
      it->second.name.clear();
    }
    if (it->second.name.empty()) {
      skipped_["schema '" + scit->second.name + "' is unknown to this host"]++;
      return nullptr;
    }
    return &it->second;
  }

  void jsonl(const Schema& s, const McapMessage& m, const uint8_t* base) {
    out_ << "{\"log_time_ns\": " << m.log_time;
    for (const auto& f : s.fields) out_ << ", \"" << f.name << "\": " << field_value(f, base, true);
    for (const auto& sp : s.spans) {
      pel_span_t span;
      std::memcpy(&span, base + sp.offset, sizeof span);
      if (sp.item_fields.empty()) {
        out_ << ", \"" << sp.name << "_count\": " << span.count;
        continue;
      }
      out_ << ", \"" << sp.name << "\": [";
      for (uint32_t i = 0; i < span.count; ++i) {
        const auto* item = static_cast<const uint8_t*>(span.data) + size_t(i) * span.stride;
        out_ << (i ? ", " : "") << "{";
        for (size_t k = 0; k < sp.item_fields.size(); ++k)
          out_ << (k ? ", " : "") << "\"" << sp.item_fields[k].name
               << "\": " << field_value(sp.item_fields[k], item, true);
        out_ << "}";
      }
      out_ << "]";
    }
    out_ << "}\n";
  }

  // One row per message, or per item of the first span that has fields.
  void csv(const Schema& s, const McapMessage& m, const uint8_t* base) {
    const SpanInfo* sp = nullptr;
    for (const auto& x : s.spans)
      if (!x.item_fields.empty()) {
        sp = &x;
        break;
      }
    if (!header_done_) {
      out_ << "log_time_ns";
      for (const auto& f : s.fields) out_ << "," << f.name;
      if (sp)
        for (const auto& f : sp->item_fields) out_ << "," << sp->name << "." << f.name;
      out_ << "\n";
      header_done_ = true;
    }
    std::string prefix = std::to_string(m.log_time);
    for (const auto& f : s.fields) prefix += "," + field_value(f, base, false);
    if (!sp) {
      out_ << prefix << "\n";
      return;
    }
    pel_span_t span;
    std::memcpy(&span, base + sp->offset, sizeof span);
    for (uint32_t i = 0; i < span.count; ++i) {
      const auto* item = static_cast<const uint8_t*>(span.data) + size_t(i) * span.stride;
      out_ << prefix;
      for (const auto& f : sp->item_fields) out_ << "," << field_value(f, item, false);
      out_ << "\n";
    }
  }

  const McapReader& r_;
  const ExportArgs& a_;
  std::ostream& out_;
  std::map<std::string, size_t> skipped_;  // reason -> count
  std::map<uint16_t, Schema> recorded_;    // schema id -> layout read from the recording
  bool header_done_ = false;
  bool found_ = false;
};

// `export --list`: topics, counts and what the pass found about the file's integrity.
int print_export_list(const McapReader& r, const std::map<uint16_t, size_t>& counts) {
  const McapIntegrity& integrity = r.integrity();
  for (const auto& [id, ch] : r.channels()) {
    std::string sname = r.schemas().count(ch.schema_id) ? r.schemas().at(ch.schema_id).name : "?";
    auto n = counts.find(id);
    std::cout << ch.topic << "  " << sname << "  " << (n == counts.end() ? 0 : n->second)
              << " messages\n";
  }
  if (integrity.orphan_messages)
    std::cout << "(" << integrity.orphan_messages
              << " messages name a channel that no Channel record defines)\n";
  if (!integrity.missing.empty())
    std::cout << "incomplete: " << integrity.missing << "; the counts above are the messages "
              << "before byte " << integrity.end_of_data << "\n";
  else if (!integrity.crc_checked)
    std::cout << "complete (no data CRC recorded: written by an older host)\n";
  else
    std::cout << "complete, data CRC verified"
              << (integrity.summary_checked ? ", summary CRC verified" : "") << "\n";
  if (integrity.chunks)
    std::cout << integrity.chunks << " chunks (" << integrity.compression << ")\n";
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "error: writing the list failed: " << std::strerror(errno ? errno : EIO) << "\n";
    return kExitRuntime;
  }
  return kExitOk;
}

// Opens the recording and checks it before anything is written: a CRC mismatch
// shows only at the end of the data. Returns -1 to go on, else the exit code.
int open_for_export(const ExportArgs& a, McapReader& r) {
  std::string err;
  if (!r.open(a.file, &err)) {
    std::cerr << "error: " << err << "\n";
    return kExitRuntime;
  }
  r.set_recover(a.recover || a.list);
  if (!r.verify(&err)) {
    std::cerr << "error: " << a.file << ": " << err << "\n";
    return kExitRuntime;
  }
  if (!r.integrity().missing.empty() && !a.list)
    std::cerr << "warning: " << a.file << ": " << r.integrity().missing << "; exporting the "
              << "messages before byte " << r.integrity().end_of_data << "\n";
  return -1;
}

int cmd_export(int argc, char** argv) {
  ExportArgs a;
  if (int rc = parse_export_args(argc, argv, a); rc >= 0) return rc;
  if (!a.to.empty())
    return export_views(a.file, a.to, a.to_path, a.origin, a.compression, a.recover);
  if (a.file.empty() || (!a.list && a.topic.empty()) ||
      (a.format != "csv" && a.format != "jsonl")) {
    std::cerr << "error: usage: pelorus export RECORDING --topic NAME [--format csv|jsonl]\n";
    return kExitUsage;
  }
  // Warnings go to stderr: stdout carries the CSV/JSONL.
  setup_logging("warn");
  McapReader r;
  if (int rc = open_for_export(a, r); rc >= 0) return rc;
  std::ofstream fout;
  if (!a.out_path.empty()) {
    errno = 0;
    fout.open(a.out_path, std::ios::binary | std::ios::trunc);
    if (!fout) {
      std::cerr << "error: cannot open '" << a.out_path
                << "' for writing: " << std::strerror(errno ? errno : ENOENT) << "\n";
      return kExitRuntime;
    }
  }
  std::ostream& out = a.out_path.empty() ? std::cout : fout;
  std::map<uint16_t, size_t> counts;
  TopicExporter exporter(r, a, out);
  std::string err;
  const bool ok = r.for_each(
      [&](const McapMessage& m) {
        counts[m.channel]++;
        if (!a.list) exporter.message(m);
      },
      &err);
  if (!ok) {
    std::cerr << "error: " << a.file << ": " << err << "\n";
    return kExitRuntime;
  }
  exporter.report_skipped();
  if (a.list) return print_export_list(r, counts);
  // Nothing is lost silently: a full disk or a closed pipe fails the export.
  errno = 0;
  out.flush();
  if (fout.is_open()) fout.close();
  if (!out) {  // a failed close sets the file stream's failbit too
    std::cerr << "error: writing " << (a.out_path.empty() ? std::string("stdout") : a.out_path)
              << " failed: " << std::strerror(errno ? errno : EIO) << "\n";
    return kExitRuntime;
  }
  if (!exporter.found()) {
    std::cerr << "error: no topic '" << a.topic << "' in " << a.file << " (see --list)\n";
    return kExitUsage;
  }
  return kExitOk;
}

// ---- tool host for plugin commands ----------------------------------------------
std::string g_plugin_path_str;

void t_log(const pel_tool_host_t*, pel_log_level_t level, const char* msg) {
  switch (level) {
    case PEL_LOG_ERROR:
      spdlog::error("{}", msg);
      break;
    case PEL_LOG_WARN:
      spdlog::warn("{}", msg);
      break;
    case PEL_LOG_DEBUG:
    case PEL_LOG_TRACE:
      spdlog::debug("{}", msg);
      break;
    default:
      spdlog::info("{}", msg);
  }
}
int t_run_graph(const pel_tool_host_t*, const char* config, int argc, const char* const* args) {
  std::vector<std::string> storage;
  storage.push_back(config ? config : "");
  for (int i = 0; i < argc; ++i) storage.push_back(args[i]);
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  return cmd_run(int(argv.size()), argv.data(), false);
}

int main_impl(int argc, char** argv) {
  std::error_code ec;
  g_exe_path = fs::canonical("/proc/self/exe", ec).string();
  if (g_exe_path.empty()) g_exe_path = argv[0];
  install_signals();
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
      std::string(argv[1]) == "help") {
    setup_logging("warn");
    PluginRegistry reg;
    reg.scan(search_path({}, {}));
    std::string extra;
    if (!reg.commands().empty()) {
      extra = "\nplugin commands:\n";
      for (const auto& [name, c] : reg.commands()) {
        std::string pad(name.size() < 16 ? 16 - name.size() : 1, ' ');
        extra += "  " + name + pad + (c.desc->summary ? c.desc->summary : "") + "\n";
      }
    }
    std::printf(kUsage, extra.c_str());
    return argc < 2 ? kExitUsage : kExitOk;
  }
  std::string cmd = argv[1];
  if (cmd == "--version" || cmd == "version") {
    std::printf("pelorus %s (ABI %u.%u.%u)\n", PELORUS_VERSION, PEL_ABI_VERSION_MAJOR,
                PEL_ABI_VERSION_MINOR, PEL_ABI_VERSION_PATCH);
    return 0;
  }
  if (cmd == "run") return cmd_run(argc - 2, argv + 2, false);
  if (cmd == "validate") return cmd_run(argc - 2, argv + 2, true);
  if (cmd == "plugins") return cmd_plugins(argc - 2, argv + 2);
  if (cmd == "export") return cmd_export(argc - 2, argv + 2);
  // Plugin-provided subcommands.
  setup_logging("info");
  PluginRegistry reg;
  auto dirs = search_path({}, {});
  reg.scan(dirs, [&](const PluginRegistry& r) { return r.find_command(cmd) != nullptr; });
  if (const auto* c = reg.find_command(cmd)) {
    g_plugin_path_str = join_path(dirs);
    pel_tool_host_t th{};
    th.struct_size = sizeof th;
    th.abi_version = PEL_ABI_VERSION_INIT;
    th.log = t_log;
    th.run_graph = t_run_graph;
    th.executable_path = g_exe_path.c_str();
    th.plugin_path = g_plugin_path_str.c_str();
    std::vector<const char*> args;
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    // A command owns its signals (eval stops its workers itself); by default
    // SIGINT/SIGTERM end it as they end any program.
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    return c->desc->run(&th, int(args.size()), args.data());
  }
  std::cerr << "error: unknown command '" << cmd << "' (see pelorus --help)\n";
  print_load_problems(reg);
  return kExitUsage;
}

}  // namespace

// The error boundary: whatever escapes a command is reported, never an abort.
int main(int argc, char** argv) {
  try {
    return main_impl(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "error: internal error (unknown exception)\n";
  }
  return kExitRuntime;
}

}  // namespace pelorus::host

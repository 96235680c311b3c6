// The YAML graph: loading with includes/overlays, variables and --set
// overrides, then strict validation against the plugin registry.
//
// Every error names file:line:column (1-based) of the offending YAML and what
// was expected; validation collects all errors before reporting, so a user
// fixes a config in one pass.
#pragma once

#include <pelorus/abi/plugin.h>
#include <yaml-cpp/yaml.h>

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "loader.hpp"
#include "mcap.hpp"

namespace pelorus::host {

struct Location {
  std::string file;
  int line = 0;    // 1-based, 0 = unknown
  int column = 0;  // 1-based
  std::string str() const;
};

/// A YAML value with where it came from (for errors and relative paths).
struct Sourced {
  YAML::Node value;
  Location loc;
  std::string base_dir;  // directory of the file that set it
};

struct RawNode {
  std::string name;
  Location loc;
  size_t order = 0;
  std::map<std::string, Sourced>
      fields;  // plugin, rate_hz, trigger, on_error, enabled, description
  std::map<std::string, Sourced> params;
};

struct RawConnection {
  Sourced from, to;
  std::optional<Sourced> delay, enabled, qos, topic;
  Location loc;
};

// Ranges that keep every period and deadline in int64 nanoseconds: a period is
// at most 1e6 s, a run at most 1e9 s (~31 years), so k periods never overflow.
inline constexpr double kMinRateHz = 1e-6;
inline constexpr double kMaxRateHz = 1e6;
inline constexpr double kMaxDurationS = 1e9;
inline constexpr double kMinRealtimeFactor = 1e-3;
inline constexpr double kMaxRealtimeFactor = 1e6;
inline constexpr double kMaxSeed = 9007199254740992.0;  // 2^53: every integer exact in YAML/JSON

/// The graph clock: simulated (as fast as possible or paced) or the wall clock.
enum class ClockMode { kSim, kWall };
const char* clock_mode_name(ClockMode m);  // "sim" | "wall", as in the config
std::optional<ClockMode> parse_clock_mode(const std::string& s);

struct ClockSettings {
  ClockMode mode = ClockMode::kSim;
  double realtime_factor = 0;  // sim only; 0 = as fast as possible
  double duration_s = 0;       // 0 = until a node requests stop (or SIGINT)
  uint64_t seed = 1;
};

/// What the host does when a node's call fails (the node's `on_error`).
enum class OnError { kStop, kContinue, kDeactivate };
const char* on_error_name(OnError e);
std::optional<OnError> parse_on_error(const std::string& s);

/// The YAML tag that makes a variable a path (`vars: {scenario: !path ../x.yaml}`):
/// resolved relative to the file that sets it, or the working directory for --set.
inline constexpr const char* kPathTag = "!path";

struct ResolvedNode {
  std::string name;
  std::string plugin_id;
  Location loc;
  size_t process = 0;  // index into Graph::processes (0 when the graph declares none)
  const PluginInfo* plugin = nullptr;
  double rate_hz = 0;
  int trigger_port = -1;
  OnError on_error = OnError::kStop;
  std::vector<pel_param_value_t> params;  // by descriptor index
  // Heap storage for the strings and arrays the param values point into, so
  // that copies and moves of the node never invalidate those pointers.
  std::vector<std::shared_ptr<const std::string>> strings;
  std::vector<std::shared_ptr<const std::vector<double>>> arrays;
  std::map<std::string, std::string> param_text;  // resolved values as YAML (for the recording)
};

/// Quality of service of a connection that crosses processes (see abi/transport.h).
struct ConnectionQos {
  bool reliable = true;
  uint32_t history_depth = 0;  // 0 = keep all
  double deadline_s = 0;       // 0 = none
  double liveliness_s = 2.0;   // lease: a silent publisher is declared lost after this long
};

struct ResolvedConnection {
  size_t from_node, from_port, to_node, to_port;
  bool delay = false;
  Location loc;
  std::string text;   // "a.out -> b.in"
  ConnectionQos qos;  // used only when the ends run in different processes
  std::string topic;  // transport topic name (default: pelorus/<graph>/<from>/<port>/<to>/<port>)
};

/// A recorded topic played into an input (open-loop replay, `play:`).
struct PlayRoute {
  std::string topic;  // e.g. /obstacles/obstacles
  size_t to_node = 0;
  uint32_t to_port = 0;
  Location loc;
};

/// How the recording is written (`record_compression`, `record_chunk_kib`, `record_views`).
struct RecordSettings {
  McapCompression compression = McapCompression::Zstd;
  uint32_t chunk_kib = 1024;  // a chunk closes at this many KiB of uncompressed records
  bool views = false;         // also write the Foxglove view channels (foxglove.hpp)
};

struct Graph {
  std::string file;
  std::string name;
  std::string
      topic_name;  // the name as a transport topic level ([A-Za-z0-9_], starts with a letter)
  ClockSettings clock;
  std::optional<std::string> record_path;   // from the config (absolute)
  std::vector<std::string> record_exclude;  // topic globs left out of the recording
  RecordSettings recording;
  std::vector<std::string> plugin_paths;
  std::map<std::string, std::string> vars;
  std::deque<ResolvedNode> nodes;  // in scheduling order (topological, then declaration)
  std::vector<ResolvedConnection> connections;
  // Placement: named processes (the first is the default and drives the
  // simulated clock); empty when the graph runs in one process only.
  std::vector<std::string> processes;
  std::optional<ResolvedNode> transport;  // the plugin carrying cross-process connections
  std::string play_file;                  // recording played into inputs (absolute; empty = none)
  Location play_loc;
  std::vector<PlayRoute> play;
  std::string resolved_yaml;    // the merged config, for the recording
  bool unknown_plugin = false;  // validation failed (also) on a plugin id no library provides
};

struct RawGraph {
  std::string file;
  std::string name;
  std::map<std::string, Sourced> vars;
  std::map<std::string, Sourced> clock;
  std::optional<Sourced> record;
  std::map<std::string, Sourced> record_settings;  // record_compression, record_chunk_kib, ...
  std::vector<std::string> record_exclude;
  std::vector<std::string> plugin_paths;
  std::vector<RawNode> nodes;
  std::vector<RawConnection> connections;
  std::vector<std::pair<std::string, Location>> processes;
  std::optional<RawNode> transport;
  std::optional<Sourced> play;
};

/// Parses CONFIG and its includes; applies `overrides` ("a.b=value"). Errors appended.
RawGraph load_raw_graph(const std::string& path, const std::vector<std::string>& overrides,
                        std::vector<std::string>& errors);

/// Validates against the registry and produces a runnable graph. Errors appended.
Graph resolve_graph(const RawGraph& raw, const PluginRegistry& registry,
                    std::vector<std::string>& errors);

}  // namespace pelorus::host

#include "graph.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

#include "yaml_guard.hpp"

namespace pelorus::host {

namespace fs = std::filesystem;

namespace {
constexpr size_t kMaxIncludeLoads = 256;
constexpr size_t kMaxIncludeDepth = 32;
}  // namespace

std::optional<OnError> parse_on_error(const std::string& s) {
  if (s == "stop") return OnError::kStop;
  if (s == "continue") return OnError::kContinue;
  if (s == "deactivate") return OnError::kDeactivate;
  return std::nullopt;
}

const char* clock_mode_name(ClockMode m) {
  return m == ClockMode::kWall ? "wall" : "sim";
}

std::optional<ClockMode> parse_clock_mode(const std::string& s) {
  if (s == "sim") return ClockMode::kSim;
  if (s == "wall") return ClockMode::kWall;
  return std::nullopt;
}

const char* on_error_name(OnError e) {
  switch (e) {
    case OnError::kStop:
      return "stop";
    case OnError::kContinue:
      return "continue";
    case OnError::kDeactivate:
      return "deactivate";
  }
  return "stop";
}

std::string Location::str() const {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {

Location loc_of(const std::string& file, const YAML::Node& n) {
  Location l;
  l.file = file;
  auto m = n.Mark();
  if (m.line >= 0) {
    l.line = m.line + 1;
    l.column = m.column + 1;
  }
  return l;
}

std::string join(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + v[i];
  return s;
}

void check_keys(const YAML::Node& map, const std::string& file,
                const std::set<std::string>& allowed, const std::string& what,
                std::vector<std::string>& errors) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    std::string key = it->first.as<std::string>("");
    if (!allowed.count(key)) {
      errors.push_back(loc_of(file, it->first).str() + ": unknown key '" + key + "' in " + what +
                       " (expected one of: " +
                       join(std::vector<std::string>(allowed.begin(), allowed.end())) + ")");
    }
  }
}

// A variable declared a path (tagged !path) stays one when an overlay or
// --set gives it a new value.
void set_var(std::map<std::string, Sourced>& vars, const std::string& key, Sourced s) {
  auto it = vars.find(key);
  if (it != vars.end() && it->second.value.Tag() == kPathTag && s.value.IsScalar() &&
      s.value.Tag() != kPathTag) {
    s.value = YAML::Clone(s.value);
    s.value.SetTag(kPathTag);
  }
  vars[key] = std::move(s);
}

struct Loader {
  std::vector<std::string>& errors;
  RawGraph& g;
  std::vector<std::string> stack;

  RawNode& node(const std::string& name, const Location& loc) {
    for (auto& n : g.nodes)
      if (n.name == name) return n;
    RawNode n;
    n.name = name;
    n.loc = loc;
    n.order = g.nodes.size();
    g.nodes.push_back(std::move(n));
    return g.nodes.back();
  }

  size_t loads = 0;  // files read, counting repeated includes

  void file(const std::string& path_in) {
    std::error_code ec;
    fs::path abs = fs::absolute(path_in, ec);
    std::string path = ec ? path_in : fs::weakly_canonical(abs, ec).string();
    if (ec) {
      errors.push_back(path_in + ": cannot resolve the path: " + ec.message());
      return;
    }
    if (std::find(stack.begin(), stack.end(), path) != stack.end()) {
      errors.push_back(path + ": include cycle (" + join(stack, " -> ") + " -> " + path + ")");
      return;
    }
    // Includes without a cycle can still fan out exponentially (each file
    // including the next twice): bound the total number of files read.
    if (++loads > kMaxIncludeLoads) {
      if (loads == kMaxIncludeLoads + 1)
        errors.push_back(path + ": more than " + std::to_string(kMaxIncludeLoads) +
                         " files read through 'include' (is a file included many times over?)");
      return;
    }
    if (stack.size() >= kMaxIncludeDepth) {
      errors.push_back(path + ": includes nested deeper than " + std::to_string(kMaxIncludeDepth) +
                       " levels");
      return;
    }
    std::string text;
    YAML::Node root;
    if (!read_text_file(path, text, errors) ||
        load_yaml_checked(text, path, root, errors) != YamlLoad::kOk)
      return;
    if (!root.IsMap()) {
      // An empty file has no node marks; its only sensible location is 1:1.
      const bool empty = !root.IsDefined() || root.IsNull();
      const std::string where =
          empty || root.Mark().line < 0 ? path + ":1:1" : loc_of(path, root).str();
      errors.push_back(where + (empty ? ": the graph file is empty (expected a YAML mapping with "
                                        "'schema: pelorus.graph/1')"
                                      : ": a graph file must be a YAML mapping"));
      return;
    }
    stack.push_back(path);
    std::string dir = fs::path(path).parent_path().string();
    check_keys(root, path,
               {"schema", "name", "description", "include", "vars", "plugin_path", "clock",
                "record", "record_exclude", "record_compression", "record_chunk_kib",
                "record_views", "nodes", "connections", "processes", "transport", "play"},
               "the graph", errors);
    if (auto s = root["schema"]) {
      if (s.as<std::string>("") != "pelorus.graph/1")
        errors.push_back(loc_of(path, s).str() + ": unsupported schema '" + s.as<std::string>("") +
                         "' (expected pelorus.graph/1)");
    }
    includes(root, path, dir);
    header(root, path, dir);
    processes(root, path, dir);
    transport(root, path, dir);
    nodes(root, path, dir);
    connections(root, path, dir);
    stack.pop_back();
  }

  // Included files first, so that this file overlays them.
  void includes(const YAML::Node& root, const std::string& path, const std::string& dir) {
    if (auto inc = root["include"]) {
      std::vector<YAML::Node> items;
      if (inc.IsScalar())
        items.push_back(inc);
      else if (inc.IsSequence())
        for (auto x : inc) items.push_back(x);
      else
        errors.push_back(loc_of(path, inc).str() + ": 'include' must be a path or a list of paths");
      for (auto& x : items) {
        if (!x.IsScalar()) {
          errors.push_back(loc_of(path, x).str() + ": an include must be a path");
          continue;
        }
        fs::path p = x.as<std::string>("");
        if (p.is_relative()) p = fs::path(dir) / p;
        std::error_code iec;
        if (!fs::exists(p, iec)) {
          errors.push_back(loc_of(path, x).str() + ": included file '" + p.string() +
                           "' not found" + (iec ? " (" + iec.message() + ")" : ""));
          continue;
        }
        file(p.string());
      }
    }
  }

  // name, vars, clock, record, record_exclude, plugin_path, play.
  void header(const YAML::Node& root, const std::string& path, const std::string& dir) {
    if (stack.size() == 1 || g.name.empty())
      if (auto n = root["name"]) g.name = n.as<std::string>("");
    if (auto v = root["vars"]) {
      if (!v.IsMap())
        errors.push_back(loc_of(path, v).str() + ": 'vars' must be a mapping");
      else
        for (auto it = v.begin(); it != v.end(); ++it)
          set_var(g.vars, it->first.as<std::string>(), {it->second, loc_of(path, it->second), dir});
    }
    if (auto c = root["clock"]) {
      if (!c.IsMap())
        errors.push_back(loc_of(path, c).str() + ": 'clock' must be a mapping");
      else {
        check_keys(c, path, {"mode", "realtime_factor", "duration_s", "seed"}, "'clock'", errors);
        for (auto it = c.begin(); it != c.end(); ++it)
          g.clock[it->first.as<std::string>()] = {it->second, loc_of(path, it->second), dir};
      }
    }
    if (auto r = root["record"]) g.record = Sourced{r, loc_of(path, r), dir};
    for (const char* k : {"record_compression", "record_chunk_kib", "record_views"})
      if (auto r = root[k]) g.record_settings[k] = Sourced{r, loc_of(path, r), dir};
    if (auto rx = root["record_exclude"]) {
      if (!rx.IsSequence()) {
        errors.push_back(
            loc_of(path, rx).str() +
            ": 'record_exclude' must be a list of topic globs such as /radar_sim/spokes");
      } else {
        for (auto x : rx) g.record_exclude.push_back(x.as<std::string>(""));
      }
    }
    if (auto pp = root["plugin_path"]) {
      auto add = [&](const YAML::Node& x) {
        fs::path p = x.as<std::string>("");
        if (p.is_relative()) p = fs::path(dir) / p;
        g.plugin_paths.push_back(p.lexically_normal().string());
      };
      if (pp.IsScalar())
        add(pp);
      else if (pp.IsSequence())
        for (auto x : pp) add(x);
    }
    if (auto pl = root["play"]) g.play = Sourced{pl, loc_of(path, pl), dir};
  }

  void processes(const YAML::Node& root, const std::string& path, const std::string& /*dir*/) {
    if (auto pr = root["processes"]) {
      // A list of names, or a mapping name -> {description}; order matters (the
      // first is the default process and drives the simulated clock).
      std::vector<std::pair<YAML::Node, YAML::Node>> items;
      if (pr.IsSequence())
        for (auto x : pr) items.push_back({x, YAML::Node()});
      else if (pr.IsMap())
        for (auto it = pr.begin(); it != pr.end(); ++it) items.push_back({it->first, it->second});
      else
        errors.push_back(loc_of(path, pr).str() +
                         ": 'processes' must be a list of process names (or a mapping name -> "
                         "{description: ...})");
      for (auto& [k, body] : items) {
        std::string name = k.as<std::string>("");
        static const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
        if (!std::regex_match(name, ident)) {
          errors.push_back(loc_of(path, k).str() + ": process name '" + name +
                           "' must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
          continue;
        }
        if (body && body.IsMap())
          check_keys(body, path, {"description"}, "process '" + name + "'", errors);
        else if (body && !body.IsNull())
          errors.push_back(loc_of(path, body).str() + ": process '" + name +
                           "' must be a mapping {description: ...}");
        bool dup = false;
        for (auto& p : g.processes) dup |= p.first == name;
        if (!dup && g.processes.size() >= 64)
          errors.push_back(loc_of(path, k).str() + ": at most 64 processes");
        else if (!dup)
          g.processes.push_back({name, loc_of(path, k)});
      }
    }
  }

  void transport(const YAML::Node& root, const std::string& path, const std::string& dir) {
    if (auto tr = root["transport"]) {
      if (!tr.IsMap()) {
        errors.push_back(loc_of(path, tr).str() +
                         ": 'transport' must be a mapping {plugin: id, params: {...}}");
      } else {
        check_keys(tr, path, {"plugin", "params", "description"}, "'transport'", errors);
        if (!g.transport) {
          g.transport.emplace();
          g.transport->name = "transport";
          g.transport->loc = loc_of(path, tr);
        }
        for (auto f = tr.begin(); f != tr.end(); ++f) {
          std::string key = f->first.as<std::string>("");
          if (key == "params") {
            if (f->second.IsMap())
              for (auto p = f->second.begin(); p != f->second.end(); ++p)
                g.transport->params[p->first.as<std::string>("")] = {p->second,
                                                                     loc_of(path, p->first), dir};
            else if (!f->second.IsNull())
              errors.push_back(loc_of(path, f->second).str() +
                               ": 'params' of 'transport' must be a mapping");
          } else {
            g.transport->fields[key] = {f->second, loc_of(path, f->second), dir};
          }
        }
      }
    }
  }

  // Nodes by name: a later file adds fields and parameters to an earlier one.
  void nodes(const YAML::Node& root, const std::string& path, const std::string& dir) {
    if (auto nodes = root["nodes"]) {
      if (!nodes.IsMap())
        errors.push_back(loc_of(path, nodes).str() +
                         ": 'nodes' must be a mapping of instance name -> node");
      else
        for (auto it = nodes.begin(); it != nodes.end(); ++it) {
          std::string name = it->first.as<std::string>("");
          Location nl = loc_of(path, it->first);
          static const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
          if (!std::regex_match(name, ident)) {
            errors.push_back(nl.str() + ": node name '" + name +
                             "' must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
            continue;
          }
          YAML::Node body = it->second;  // by value: the iterator yields a temporary
          if (!body.IsMap()) {
            errors.push_back(nl.str() + ": node '" + name + "' must be a mapping");
            continue;
          }
          check_keys(body, path,
                     {"plugin", "rate_hz", "trigger", "params", "on_error", "enabled",
                      "description", "process"},
                     "node '" + name + "'", errors);
          RawNode& n = node(name, nl);
          for (auto f = body.begin(); f != body.end(); ++f) {
            std::string key = f->first.as<std::string>("");
            if (key == "params") {
              if (!f->second.IsMap()) {
                if (!f->second.IsNull())
                  errors.push_back(loc_of(path, f->second).str() + ": 'params' of node '" + name +
                                   "' must be a mapping");
                continue;
              }
              for (auto p = f->second.begin(); p != f->second.end(); ++p)
                n.params[p->first.as<std::string>("")] = {p->second, loc_of(path, p->first), dir};
            } else {
              n.fields[key] = {f->second, loc_of(path, f->second), dir};
            }
          }
        }
    }
  }

  void connections(const YAML::Node& root, const std::string& path, const std::string& dir) {
    if (auto conns = root["connections"]) {
      if (!conns.IsSequence())
        errors.push_back(loc_of(path, conns).str() + ": 'connections' must be a list");
      else
        for (auto c : conns) {
          if (!c.IsMap()) {
            errors.push_back(loc_of(path, c).str() +
                             ": a connection must be a mapping {from: node.port, to: node.port}");
            continue;
          }
          check_keys(c, path, {"from", "to", "delay", "enabled", "qos", "topic"}, "a connection",
                     errors);
          RawConnection rc;
          rc.loc = loc_of(path, c);
          if (!c["from"] || !c["to"]) {
            errors.push_back(rc.loc.str() + ": a connection needs both 'from' and 'to'");
            continue;
          }
          rc.from = {c["from"], loc_of(path, c["from"]), dir};
          rc.to = {c["to"], loc_of(path, c["to"]), dir};
          if (c["delay"]) rc.delay = Sourced{c["delay"], loc_of(path, c["delay"]), dir};
          if (c["enabled"]) rc.enabled = Sourced{c["enabled"], loc_of(path, c["enabled"]), dir};
          if (c["qos"]) rc.qos = Sourced{c["qos"], loc_of(path, c["qos"]), dir};
          if (c["topic"]) rc.topic = Sourced{c["topic"], loc_of(path, c["topic"]), dir};
          // An overlay restating a connection replaces it rather than wiring it twice.
          auto same =
              std::find_if(g.connections.begin(), g.connections.end(), [&](const RawConnection& o) {
                return o.from.value.as<std::string>("") == rc.from.value.as<std::string>("") &&
                       o.to.value.as<std::string>("") == rc.to.value.as<std::string>("");
              });
          if (same != g.connections.end())
            *same = rc;
          else
            g.connections.push_back(rc);
        }
    }
  }
};

// ${var} expansion plus a tiny "a == b" / "a != b" comparison so that one var
// can switch parts of a graph on and off.
bool expand(const std::string& in, const std::map<std::string, std::string>& vars, std::string& out,
            std::string& err) {
  out.clear();
  size_t i = 0;
  while (i < in.size()) {
    if (in[i] == '$' && i + 1 < in.size() && in[i + 1] == '{') {
      size_t end = in.find('}', i + 2);
      if (end == std::string::npos) {
        err = "unterminated '${' in '" + in + "'";
        return false;
      }
      std::string name = in.substr(i + 2, end - i - 2);
      auto it = vars.find(name);
      if (it == vars.end()) {
        err = "unknown variable '${" + name + "}' (define it under 'vars:' or with --set vars." +
              name + "=...)";
        return false;
      }
      out += it->second;
      i = end + 1;
    } else {
      out += in[i++];
    }
  }
  auto trim = [](std::string s) {
    s.erase(0, s.find_first_not_of(' '));
    s.erase(s.find_last_not_of(' ') + 1);
    return s;
  };
  // "COND ? A : B" picks a value by a comparison, so that one variable can set a
  // bundle of numbers (e.g. vars.world: ideal | realistic in configs/default.yaml).
  std::string if_true, if_false;
  bool ternary = false;
  if (auto q = out.find(" ? "); q != std::string::npos) {
    auto c = out.find(" : ", q + 3);
    if (c == std::string::npos) {
      err = "'COND ? A : B' without ' : ' in '" + out + "'";
      return false;
    }
    if_true = trim(out.substr(q + 3, c - q - 3));
    if_false = trim(out.substr(c + 3));
    out = out.substr(0, q);
    ternary = true;
  }
  bool compared = false;
  for (const char* op : {" == ", " != "}) {
    auto p = out.find(op);
    if (p != std::string::npos) {
      bool eq = trim(out.substr(0, p)) == trim(out.substr(p + 4));
      out = (eq == (op[1] == '=')) ? "true" : "false";
      compared = true;
      break;
    }
  }
  if (ternary) {
    if (!compared) {
      err = "'COND ? A : B' needs 'a == b' or 'a != b' as COND, got '" + out + "'";
      return false;
    }
    out = out == "true" ? if_true : if_false;
  }
  return true;
}

YAML::Node expand_node(const YAML::Node& n, const std::map<std::string, std::string>& vars,
                       const Location& loc, std::vector<std::string>& errors) {
  if (n.IsScalar()) {
    std::string s = n.Scalar(), out, err;
    if (s.find("${") == std::string::npos) return n;
    if (!expand(s, vars, out, err)) {
      errors.push_back(loc.str() + ": " + err);
      return n;
    }
    // The expanded text is YAML again: bounded like a file (aliases in a variable's value).
    YAML::Node v;
    std::vector<std::string> refused;
    const YamlLoad loaded = load_yaml_checked(out, loc.str(), v, refused);
    if (loaded == YamlLoad::kOk) return v;
    if (loaded == YamlLoad::kRefused) {
      errors.push_back(loc.str() + ": value of '" + s + "': " + refused.front());
      return n;
    }
    return YAML::Node(out);
  }
  if (n.IsSequence()) {
    YAML::Node r(YAML::NodeType::Sequence);
    for (auto x : n) r.push_back(expand_node(x, vars, loc, errors));
    return r;
  }
  if (n.IsMap()) {
    YAML::Node r(YAML::NodeType::Map);
    for (auto it = n.begin(); it != n.end(); ++it)
      r[it->first.as<std::string>("")] = expand_node(it->second, vars, loc, errors);
    return r;
  }
  return n;
}

std::string to_yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

bool as_bool(const YAML::Node& n, bool& out) {
  try {
    out = n.as<bool>();
    return true;
  } catch (...) {
    return false;
  }
}

bool as_double(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    const std::string& s = n.Scalar();
    if (s == ".nan" || s == ".NaN" || s == "nan") {
      out = std::nan("");
      return true;
    }
    out = n.as<double>();
    return true;
  } catch (...) {
    return false;
  }
}

const char* type_name(uint32_t t) {
  switch (t) {
    case PEL_PARAM_BOOL:
      return "bool";
    case PEL_PARAM_INT:
      return "integer";
    case PEL_PARAM_DOUBLE:
      return "number";
    case PEL_PARAM_STRING:
      return "string";
    case PEL_PARAM_PATH:
      return "path";
    case PEL_PARAM_DOUBLE_ARRAY:
      return "list of numbers";
    case PEL_PARAM_YAML:
      return "YAML value";
  }
  return "?";
}

std::string fmt_num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

RawGraph load_raw_graph(const std::string& path, const std::vector<std::string>& overrides,
                        std::vector<std::string>& errors) {
  RawGraph g;
  g.file = path;
  Loader l{errors, g, {}};
  std::error_code ec;
  if (!fs::exists(path, ec)) {
    errors.push_back(path + ": config file not found" + (ec ? " (" + ec.message() + ")" : ""));
    return g;
  }
  g.file = fs::weakly_canonical(fs::absolute(path, ec), ec).string();
  if (ec) g.file = path;
  l.file(path);
  std::error_code cwd_ec;
  std::string cwd = fs::current_path(cwd_ec).string();
  for (const auto& o : overrides) {
    Location loc{"--set " + o, 0, 0};
    auto eq = o.find('=');
    auto dot = o.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
      errors.push_back(loc.str() +
                       ": expected node.param=value, vars.name=value or clock.key=value");
      continue;
    }
    std::string head = o.substr(0, dot), key = o.substr(dot + 1, eq - dot - 1),
                val = o.substr(eq + 1);
    YAML::Node v;
    std::vector<std::string> refused;
    if (const YamlLoad loaded = load_yaml_checked(val, loc.str(), v, refused);
        loaded != YamlLoad::kOk) {
      if (loaded == YamlLoad::kRefused) {
        errors.push_back(refused.front());
        continue;
      }
      v = YAML::Node(val);  // not YAML: the text itself
    }
    if (val.empty()) v = YAML::Node("");
    Sourced s{v, loc, cwd};
    if (head == "vars")
      set_var(g.vars, key, s);
    else if (head == "transport") {
      if (!g.transport) {
        errors.push_back(loc.str() + ": the graph has no 'transport' section");
        continue;
      }
      if (key == "plugin")
        g.transport->fields[key] = s;
      else
        g.transport->params[key] = s;
    } else if (head == "clock")
      g.clock[key] = s;
    else {
      auto it = std::find_if(g.nodes.begin(), g.nodes.end(),
                             [&](const RawNode& n) { return n.name == head; });
      if (it == g.nodes.end()) {
        errors.push_back(loc.str() + ": no node named '" + head + "' in the graph");
        continue;
      }
      static const std::set<std::string> fields = {"plugin",   "rate_hz", "trigger",
                                                   "on_error", "enabled", "process"};
      if (fields.count(key))
        it->fields[key] = s;
      else
        it->params[key] = s;
    }
  }
  return g;
}

// record_compression / record_chunk_kib / record_views: how the recording is written.
static void resolve_record_settings(const RawGraph& raw, Graph& g,
                                    std::vector<std::string>& errors) {
  for (const auto& [k, v] : raw.record_settings) {
    YAML::Node val = expand_node(v.value, g.vars, v.loc, errors);
    const std::string text = val.IsScalar() ? val.Scalar() : std::string("(not a scalar)");
    double d = 0;
    bool b = false;
    if (k == "record_compression") {
      if (!val.IsScalar() || !parse_mcap_compression(text, &g.recording.compression))
        errors.push_back(v.loc.str() + ": record_compression must be none, lz4 or zstd, not '" +
                         text + "'");
    } else if (k == "record_chunk_kib") {
      if (!as_double(val, d) || !std::isfinite(d) || std::floor(d) != d || d < 1 || d > 65536)
        errors.push_back(v.loc.str() +
                         ": record_chunk_kib must be an integer in [1, 65536], not '" + text + "'");
      else
        g.recording.chunk_kib = uint32_t(d);
    } else if (k == "record_views") {
      if (!val.IsScalar() || !as_bool(val, b))
        errors.push_back(v.loc.str() + ": record_views must be true or false, not '" + text + "'");
      else
        g.recording.views = b;
    }
  }
}

namespace {

// One parameter value against its descriptor: type, range, finiteness, and
// for a required path that the file exists. Errors go to `errors`, each
// starting with `where` (file:line:column: node 'x': parameter 'y').
struct ParamCheck {
  std::vector<std::string>& errors;
  const pel_param_descriptor_t& pd;
  std::string where;

  bool fail(const std::string& why) {
    errors.push_back(where + why);
    return false;
  }

  bool range_ok(double x) {
    if (!std::isfinite(x)) return fail(" must be finite, got " + fmt_num(x));
    if (((pd.flags & PEL_PARAM_HAS_MIN) && x < pd.min) ||
        ((pd.flags & PEL_PARAM_HAS_MAX) && x > pd.max))
      return fail(" = " + fmt_num(x) + " is out of range [" +
                  ((pd.flags & PEL_PARAM_HAS_MIN) ? fmt_num(pd.min) : "-inf") + ", " +
                  ((pd.flags & PEL_PARAM_HAS_MAX) ? fmt_num(pd.max) : "inf") + "]" +
                  (pd.unit && *pd.unit ? std::string(" ") + pd.unit : ""));
    return true;
  }

  // Fills `out` (strings and arrays stored in `n`). False if an error was reported.
  bool value(const YAML::Node& val, const std::string& base, bool is_transport, ResolvedNode& n,
             pel_param_value_t& out) {
    switch (pd.type) {
      case PEL_PARAM_BOOL: {
        bool b;
        if (!val.IsScalar() || !as_bool(val, b)) return fail(" must be true or false");
        out.i = b;
        return true;
      }
      case PEL_PARAM_INT: {
        double x;
        if (!as_double(val, x) || std::floor(x) != x) return fail(" must be an integer");
        if (!range_ok(x)) return false;
        out.i = int64_t(x);
        return true;
      }
      case PEL_PARAM_DOUBLE: {
        double x;
        if (!as_double(val, x)) return fail(" must be a number");
        if (!range_ok(x)) return false;
        out.d = x;
        return true;
      }
      case PEL_PARAM_STRING:
      case PEL_PARAM_PATH:
        return text(val, base, is_transport, n, out);
      case PEL_PARAM_DOUBLE_ARRAY:
        return array(val, n, out);
      case PEL_PARAM_YAML:
        n.strings.push_back(std::make_shared<const std::string>(YAML::Dump(val)));
        out.s = n.strings.back()->c_str();
        return true;
      default:
        return fail(": plugin declares an unknown parameter type");
    }
  }

  bool text(const YAML::Node& val, const std::string& base, bool is_transport, ResolvedNode& n,
            pel_param_value_t& out) {
    if (!val.IsScalar() && !val.IsNull()) return fail(" must be a string");
    std::string s = val.IsNull() ? "" : val.Scalar();
    bool ok = true;
    if (pd.type == PEL_PARAM_PATH && !s.empty()) {
      fs::path p = s;
      if (p.is_relative()) p = fs::path(base) / p;
      s = p.lexically_normal().string();
      // A required path of a node is an input it reads (a scenario, a vessel file):
      // "valid" must not be said of a graph that cannot start. (A transport's
      // required folder may be created by it, so transports are not checked.)
      std::error_code pec;
      if ((pd.flags & PEL_PARAM_REQUIRED) && !is_transport && !fs::exists(p, pec))
        ok = fail(": '" + s + "' not found" + (pec ? " (" + pec.message() + ")" : ""));
    }
    if (pd.type == PEL_PARAM_STRING && pd.choice_count > 0) ok = ok && choice_ok(s);
    n.strings.push_back(std::make_shared<const std::string>(s));
    out.s = n.strings.back()->c_str();
    return ok;
  }

  // An enumerated string (ABI 1.2 choices): one of the declared values, named in the error.
  bool choice_ok(const std::string& s) {
    std::string allowed;
    for (uint32_t i = 0; i < pd.choice_count; ++i) {
      if (s == pd.choices[i]) return true;
      allowed += std::string(i ? ", " : "") + pd.choices[i];
    }
    return fail(" = '" + s + "' is not one of: " + allowed);
  }

  bool array(const YAML::Node& val, ResolvedNode& n, pel_param_value_t& out) {
    if (!val.IsSequence()) return fail(" must be a list of numbers");
    std::vector<double> a;
    bool ok = true;
    for (auto x : val) {
      double v;
      if (!as_double(x, v)) {
        ok = fail(" must contain only numbers");
        break;
      }
      if (!range_ok(v)) {
        ok = false;
        break;
      }
      a.push_back(v);
    }
    n.arrays.push_back(std::make_shared<const std::vector<double>>(a));
    out.array = n.arrays.back()->data();
    out.array_count = uint32_t(a.size());
    return ok;
  }
};

// ---- resolution: one pass per part of the graph, all errors collected ------------------------
//
// The passes run in this order because each needs the one before: vars (every
// ${var} below expands with them), clock (${seed}), record, nodes (plugins,
// fields, parameters), connections, placement (transport, processes), play,
// required inputs, and the scheduling order. Each error names its
// file:line:column.
class Resolver {
 public:
  Resolver(const RawGraph& raw, const PluginRegistry& registry, std::vector<std::string>& errors)
      : raw_(raw), registry_(registry), errors_(errors) {}

  Graph run() {
    identity();
    vars();
    clock();
    record();
    for (const auto& [name, _] : raw_.processes) g_.processes.push_back(name);
    nodes();
    connections();
    unique_topics();
    placement();
    play();
    required_inputs();
    if (!order()) return std::move(g_);
    g_.resolved_yaml = resolved_yaml(g_);
    return std::move(g_);
  }

 private:
  // How resolve_node ended.
  enum class NodeResult { kResolved, kDisabled, kFailed };

  const RawGraph& raw_;
  const PluginRegistry& registry_;
  std::vector<std::string>& errors_;
  Graph g_;
  std::map<std::string, size_t> index_;  // node name -> index into tmp_
  std::vector<const RawNode*> raws_;     // the RawNode of each tmp_ entry
  std::vector<ResolvedNode> tmp_;        // in declaration order until order() sorts them
  std::vector<std::string> disabled_;
  std::map<std::pair<size_t, size_t>, Location> wired_;  // (node, input) -> where it is wired

  void error(const std::string& e) { errors_.push_back(e); }
  YAML::Node expand(const Sourced& s) { return expand_node(s.value, g_.vars, s.loc, errors_); }

  void identity() {
    g_.file = raw_.file;
    g_.name = raw_.name;
    for (char ch : raw_.name.empty() ? std::string("graph") : raw_.name)
      g_.topic_name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
    if (!std::isalpha(static_cast<unsigned char>(g_.topic_name[0])))
      g_.topic_name = "g" + g_.topic_name;
    g_.plugin_paths = raw_.plugin_paths;
    g_.record_exclude = raw_.record_exclude;
  }

  // Variables may refer to each other only by plain value. A variable tagged
  // `!path` is a path: relative to the file that sets it (the working
  // directory for --set); every other value is text as written.
  void vars() {
    for (const auto& [k, v] : raw_.vars) {
      if (!v.value.IsScalar()) {
        error(v.loc.str() + ": variable '" + k + "' must be a scalar");
        continue;
      }
      const std::string& s = v.value.Scalar();
      g_.vars[k] = s;
      if (v.value.Tag() == kPathTag && !s.empty() && fs::path(s).is_relative() &&
          s.find("${") == std::string::npos)
        g_.vars[k] = (fs::path(v.base_dir) / s).lexically_normal().string();
    }
  }

  void clock() {
    for (const auto& [k, v] : raw_.clock) clock_key(k, v);
    // ${seed} is the run seed (clock.seed, `--seed`), unless the graph defines its own, so that
    // a node can tell seed k of a scenario from another (sim_world's perturb_seed).
    if (!raw_.vars.count("seed")) g_.vars["seed"] = std::to_string(g_.clock.seed);
  }

  void clock_key(const std::string& k, const Sourced& v) {
    YAML::Node val = expand(v);
    double d = 0;
    if (k == "mode") {
      std::string m = val.as<std::string>("");
      if (auto mode = parse_clock_mode(m))
        g_.clock.mode = *mode;
      else
        error(v.loc.str() + ": clock.mode must be 'sim' or 'wall', not '" + m + "'");
    } else if (k != "realtime_factor" && k != "duration_s" && k != "seed") {
      // Reached only through --set (the file's keys are checked when it is read).
      error(v.loc.str() + ": unknown clock key '" + k +
            "' (expected one of: duration_s, mode, realtime_factor, seed)");
    } else if (!as_double(val, d) || !std::isfinite(d) || d < 0) {
      error(v.loc.str() + ": clock." + k + " must be a finite number >= 0");
    } else if (k == "realtime_factor") {
      if (d != 0 && (d < kMinRealtimeFactor || d > kMaxRealtimeFactor))
        error(v.loc.str() + ": clock.realtime_factor = " + fmt_num(d) +
              " is out of range (0 = as fast as possible, or [" + fmt_num(kMinRealtimeFactor) +
              ", " + fmt_num(kMaxRealtimeFactor) + "])");
      else
        g_.clock.realtime_factor = d;
    } else if (k == "duration_s") {
      if (d > kMaxDurationS)
        error(v.loc.str() + ": clock.duration_s = " + fmt_num(d) + " s is out of range [0, " +
              fmt_num(kMaxDurationS) + "] (0 = until a node requests stop)");
      else
        g_.clock.duration_s = d;
    } else if (k == "seed") {
      if (std::floor(d) != d || d > kMaxSeed)
        error(v.loc.str() + ": clock.seed must be an integer in [0, 2^53], got " +
              v.value.as<std::string>(""));
      else
        g_.clock.seed = uint64_t(d);
    }
  }

  void record() {
    resolve_record_settings(raw_, g_, errors_);
    if (!raw_.record) return;
    YAML::Node r = expand(*raw_.record);
    bool b;
    if (r.IsScalar() && !(as_bool(r, b) && !b) && !r.Scalar().empty()) {
      fs::path p = r.Scalar();
      std::error_code ec;
      if (p.is_relative()) p = fs::current_path(ec) / p;  // recordings land where the user runs
      g_.record_path = p.lexically_normal().string();
    }
  }

  // ---- nodes

  void nodes() {
    for (const auto& rn : raw_.nodes) {
      ResolvedNode n;
      NodeResult r = resolve_node(rn, n);
      if (r == NodeResult::kDisabled) disabled_.push_back(rn.name);
      if (r != NodeResult::kResolved) continue;
      if (auto it = rn.fields.find("process"); it != rn.fields.end()) place(rn, it->second, n);
      index_[n.name] = tmp_.size();
      raws_.push_back(&rn);
      tmp_.push_back(std::move(n));
    }
  }

  void place(const RawNode& rn, const Sourced& field, ResolvedNode& n) {
    std::string pn = expand(field).as<std::string>("");
    auto pit = std::find(g_.processes.begin(), g_.processes.end(), pn);
    if (g_.processes.empty())
      error(field.loc.str() + ": node '" + rn.name + "' is placed in process '" + pn +
            "' but the graph declares no 'processes'");
    else if (pit == g_.processes.end())
      error(field.loc.str() + ": node '" + rn.name + "': unknown process '" + pn +
            "' (processes: " + join(g_.processes) + ")");
    else
      n.process = size_t(pit - g_.processes.begin());
  }

  // One node (or the transport) against its plugin's schema.
  NodeResult resolve_node(const RawNode& rn, ResolvedNode& n) {
    n.name = rn.name;
    n.loc = rn.loc;
    std::map<std::string, YAML::Node> f;
    for (const auto& [k, v] : rn.fields) f[k] = expand(v);
    if (f.count("enabled")) {
      bool en = true;
      if (!as_bool(f["enabled"], en))
        error(rn.fields.at("enabled").loc.str() + ": 'enabled' must be true or false");
      if (!en) return NodeResult::kDisabled;
    }
    if (!f.count("plugin")) {
      error(rn.loc.str() + ": node '" + rn.name +
            "' has no 'plugin' (a plugin id such as org.pelorus.ipda)");
      return NodeResult::kFailed;
    }
    n.plugin_id = f["plugin"].as<std::string>("");
    n.plugin = registry_.find(n.plugin_id);
    if (!n.plugin) {
      unknown_plugin(rn, n);
      return NodeResult::kFailed;
    }
    node_fields(rn, f, n);
    node_params(rn, n);
    return NodeResult::kResolved;
  }

  void unknown_plugin(const RawNode& rn, const ResolvedNode& n) {
    std::vector<std::string> known;
    for (const auto& [id, _] : registry_.plugins()) known.push_back(id);
    std::string msg = rn.fields.at("plugin").loc.str() + ": node '" + rn.name +
                      "': unknown plugin id '" + n.plugin_id + "'";
    msg +=
        known.empty() ? " (no plugins found on the plugin path)" : " (known: " + join(known) + ")";
    for (const auto& e : registry_.errors()) msg += "\n  note: " + e.path + ": " + e.reason;
    error(msg);
    g_.unknown_plugin = true;
  }

  // rate_hz, trigger and on_error.
  void node_fields(const RawNode& rn, std::map<std::string, YAML::Node>& f, ResolvedNode& n) {
    const auto* d = n.plugin->desc;
    if (f.count("rate_hz")) {
      double r = 0;
      // Bounded below so that the period in ns (and its multiples over a run) fit int64.
      if (!as_double(f["rate_hz"], r) || !std::isfinite(r) || r < kMinRateHz || r > kMaxRateHz)
        error(rn.fields.at("rate_hz").loc.str() + ": rate_hz must be a number in [" +
              fmt_num(kMinRateHz) + ", " + fmt_num(kMaxRateHz) + "] Hz, got " +
              f["rate_hz"].as<std::string>("?"));
      else
        n.rate_hz = r;
    }
    if (f.count("trigger")) {
      std::string t = f["trigger"].as<std::string>("");
      for (uint32_t i = 0; i < d->input_count; ++i)
        if (t == d->inputs[i].name) n.trigger_port = int(i);
      if (n.trigger_port < 0) {
        std::vector<std::string> ins;
        for (uint32_t i = 0; i < d->input_count; ++i) ins.push_back(d->inputs[i].name);
        error(rn.fields.at("trigger").loc.str() + ": trigger '" + t + "' is not an input of " +
              n.plugin_id + " (inputs: " + join(ins) + ")");
      }
    }
    if (f.count("on_error")) {
      std::string p = f["on_error"].as<std::string>("");
      if (auto pol = parse_on_error(p))
        n.on_error = *pol;
      else
        error(rn.fields.at("on_error").loc.str() +
              ": on_error must be stop, continue or deactivate, not '" + p + "'");
    }
  }

  // ---- parameters against the plugin's schema

  void node_params(const RawNode& rn, ResolvedNode& n) {
    const auto* d = n.plugin->desc;
    for (const auto& [k, v] : rn.params) {
      bool known = false;
      for (uint32_t i = 0; i < d->param_count; ++i) known |= (k == d->params[i].name);
      if (!known) {
        std::vector<std::string> names;
        for (uint32_t i = 0; i < d->param_count; ++i) names.push_back(d->params[i].name);
        error(v.loc.str() + ": node '" + rn.name + "': unknown parameter '" + k + "' for " +
              n.plugin_id +
              (names.empty() ? " (it takes none)" : " (expected one of: " + join(names) + ")"));
      }
    }
    n.params.resize(d->param_count);
    for (uint32_t i = 0; i < d->param_count; ++i) param(rn, d->params[i], n, n.params[i]);
  }

  // The value of one parameter: set in the graph, the plugin's default, or missing.
  void param(const RawNode& rn, const pel_param_descriptor_t& pd, ResolvedNode& n,
             pel_param_value_t& out) {
    out = pel_param_value_t{};
    out.struct_size = sizeof(pel_param_value_t);
    out.type = pd.type;
    YAML::Node val;
    Location vloc = rn.loc;
    std::string base = fs::path(raw_.file).parent_path().string();
    auto it = rn.params.find(pd.name);
    if (it != rn.params.end()) {
      val = expand(it->second);
      vloc = it->second.loc;
      base = it->second.base_dir;
    } else if (pd.default_yaml) {
      try {
        val = YAML::Load(pd.default_yaml);
      } catch (...) {
        error(std::string(n.plugin->library->path) + ": plugin " + n.plugin_id +
              " declares an unparsable default for '" + pd.name + "'");
        return;
      }
    } else {
      if (pd.flags & PEL_PARAM_REQUIRED)
        error(rn.loc.str() + ": node '" + rn.name + "': required parameter '" + pd.name + "' (" +
              type_name(pd.type) +
              (pd.description && *pd.description ? ": " + std::string(pd.description) : "") +
              ") is missing");
      return;
    }
    ParamCheck c{errors_, pd, vloc.str() + ": node '" + rn.name + "': parameter '" + pd.name + "'"};
    const bool is_transport = raw_.transport && &rn == &*raw_.transport;
    if (c.value(val, base, is_transport, n, out)) {
      out.is_set = 1;
      n.param_text[pd.name] = to_yaml_text(val);
    }
  }

  // ---- connections

  // Resolves "node.port" to indices. Returns kResolved, kDisabled (an end on a
  // disabled node: the connection is dropped) or kFailed (error reported).
  NodeResult parse_end(const Sourced& s, bool output, size_t& node, size_t& port) {
    std::string text = expand(s).as<std::string>("");
    auto dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) {
      error(s.loc.str() + ": '" + text + "' must be node.port");
      return NodeResult::kFailed;
    }
    std::string nn = text.substr(0, dot), pn = text.substr(dot + 1);
    if (std::find(disabled_.begin(), disabled_.end(), nn) != disabled_.end())
      return NodeResult::kDisabled;
    auto it = index_.find(nn);
    if (it == index_.end()) {
      bool exists = std::any_of(raw_.nodes.begin(), raw_.nodes.end(),
                                [&](const RawNode& r) { return r.name == nn; });
      if (!exists) error(s.loc.str() + ": no node named '" + nn + "'");
      return NodeResult::kFailed;
    }
    node = it->second;
    const auto* d = tmp_[node].plugin->desc;
    uint32_t count = output ? d->output_count : d->input_count;
    const pel_port_descriptor_t* ports = output ? d->outputs : d->inputs;
    for (uint32_t i = 0; i < count; ++i)
      if (pn == ports[i].name) {
        port = i;
        return NodeResult::kResolved;
      }
    std::vector<std::string> names;
    for (uint32_t i = 0; i < count; ++i) names.push_back(ports[i].name);
    error(s.loc.str() + ": '" + pn + "' is not an " + (output ? "output" : "input") + " of node '" +
          nn + "' (" + tmp_[node].plugin_id + " " + (output ? "outputs" : "inputs") + ": " +
          (names.empty() ? "none" : join(names)) + ")");
    return NodeResult::kFailed;
  }

  // Marks an input wired; false (error reported) if it already is and takes one connection.
  bool wire(size_t node, size_t port, const Location& loc) {
    const auto& in = tmp_[node].plugin->desc->inputs[port];
    auto key = std::make_pair(node, port);
    if (wired_.count(key) && !(in.flags & PEL_PORT_MULTIPLE)) {
      error(loc.str() + ": input " + tmp_[node].name + "." + in.name + " is already wired at " +
            wired_[key].str() + " (an input takes one connection)");
      return false;
    }
    wired_[key] = loc;
    return true;
  }

  void connections() {
    for (const auto& rc : raw_.connections) connection(rc);
  }

  void connection(const RawConnection& rc) {
    if (rc.enabled) {
      bool en = true;
      if (!as_bool(expand(*rc.enabled), en))
        error(rc.enabled->loc.str() + ": 'enabled' must be true or false");
      if (!en) return;
    }
    ResolvedConnection c;
    c.loc = rc.loc;
    NodeResult a = parse_end(rc.from, true, c.from_node, c.from_port);
    NodeResult b = parse_end(rc.to, false, c.to_node, c.to_port);
    if (a != NodeResult::kResolved || b != NodeResult::kResolved) return;
    if (rc.delay) {
      bool dl = false;
      if (!as_bool(expand(*rc.delay), dl))
        error(rc.delay->loc.str() + ": 'delay' must be true or false");
      c.delay = dl;
    }
    const auto& out = tmp_[c.from_node].plugin->desc->outputs[c.from_port];
    const auto& in = tmp_[c.to_node].plugin->desc->inputs[c.to_port];
    c.text =
        tmp_[c.from_node].name + "." + out.name + " -> " + tmp_[c.to_node].name + "." + in.name;
    if (std::string(out.schema) != in.schema || out.schema_version != in.schema_version) {
      error(rc.loc.str() + ": type mismatch on " + c.text + ": output is " + out.schema + "/" +
            std::to_string(out.schema_version) + ", input expects " + in.schema + "/" +
            std::to_string(in.schema_version));
      return;
    }
    if (!wire(c.to_node, c.to_port, rc.loc)) return;
    if (rc.qos) qos(*rc.qos, c);
    if (rc.topic) {
      YAML::Node t = expand(*rc.topic);
      static const std::regex topic_re("[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*");
      c.topic = t.as<std::string>("");
      if (!std::regex_match(c.topic, topic_re))
        error(rc.topic->loc.str() + ": topic '" + c.topic +
              "' must be '/'-separated identifiers, e.g. pelorus/fig4/tracks");
    } else {
      c.topic = "pelorus/" + g_.topic_name + "/" + tmp_[c.from_node].name + "/" + out.name + "/" +
                tmp_[c.to_node].name + "/" + in.name;
    }
    g_.connections.push_back(c);
  }

  void qos(const Sourced& s, ResolvedConnection& c) {
    YAML::Node q = expand(s);
    std::string where = s.loc.str() + ": qos of " + c.text;
    if (!q.IsMap()) {
      error(where + " must be a mapping {reliability, history_depth, deadline_s, liveliness_s}");
      return;
    }
    check_keys(s.value, s.loc.file, {"reliability", "history_depth", "deadline_s", "liveliness_s"},
               "'qos'", errors_);
    if (auto r = q["reliability"]) {
      std::string v = r.as<std::string>("");
      if (v == "reliable" || v == "best_effort")
        c.qos.reliable = v == "reliable";
      else
        error(where + ": reliability must be 'reliable' or 'best_effort', not '" + v + "'");
    }
    double x = 0;
    if (auto h = q["history_depth"]) {
      if (!as_double(h, x) || std::floor(x) != x || x < 0 || x > 1e6)
        error(where + ": history_depth must be an integer in [0, 1e6] (0 = keep all)");
      else
        c.qos.history_depth = uint32_t(x);
    }
    if (auto d = q["deadline_s"]) {
      if (!as_double(d, x) || !std::isfinite(x) || x < 0)
        error(where + ": deadline_s must be a finite number >= 0 s (0 = none)");
      else
        c.qos.deadline_s = x;
    }
    if (auto l = q["liveliness_s"]) {
      if (!as_double(l, x) || !std::isfinite(x) || x < 0)
        error(where + ": liveliness_s must be a finite number >= 0 s (0 = infinite)");
      else
        c.qos.liveliness_s = x;
    }
  }

  // Each crossing connection needs a topic of its own: the lockstep counts samples per topic.
  void unique_topics() {
    std::map<std::string, const ResolvedConnection*> topics;
    for (const auto& c : g_.connections) {
      if (c.topic.find("/_") != std::string::npos)
        error(c.loc.str() + ": topic '" + c.topic +
              "': levels starting with '_' are reserved for the host");
      auto [it, fresh] = topics.emplace(c.topic, &c);
      if (!fresh)
        error(c.loc.str() + ": topic '" + c.topic + "' is already used by " + it->second->text +
              " (" + it->second->loc.str() + ")");
    }
  }

  // ---- placement: a connection between processes needs a transport
  void placement() {
    if (raw_.transport) {
      ResolvedNode t;
      if (resolve_node(*raw_.transport, t) == NodeResult::kResolved) {
        if (t.plugin->desc->kind != PEL_KIND_TRANSPORT)
          error(raw_.transport->fields.at("plugin").loc.str() + ": plugin '" + t.plugin_id +
                "' is not a transport (its kind is not 'transport')");
        else
          g_.transport = std::move(t);
      }
    }
    if (g_.processes.empty() || raw_.transport) return;
    for (const auto& c : g_.connections)
      if (tmp_[c.from_node].process != tmp_[c.to_node].process) {
        error(c.loc.str() + ": connection " + c.text + " crosses processes '" +
              g_.processes[tmp_[c.from_node].process] + "' -> '" +
              g_.processes[tmp_[c.to_node].process] +
              "' but the graph has no 'transport' (e.g. transport: {plugin: org.pelorus.dds})");
        break;
      }
  }

  // ---- play: recorded topics into inputs (the recording is read when the run starts)
  void play() {
    if (!raw_.play) return;
    const Sourced& ps = *raw_.play;
    YAML::Node pl = expand(ps);
    if (!pl.IsMap() || !pl["file"] || !pl["topics"] || !pl["topics"].IsSequence()) {
      error(ps.loc.str() +
            ": 'play' must be {file: RECORDING.mcap, topics: [{topic: /node/port, to: "
            "node.input}, ...]}");
      return;
    }
    check_keys(ps.value, ps.loc.file, {"file", "topics"}, "'play'", errors_);
    fs::path f = pl["file"].as<std::string>("");
    if (f.is_relative()) f = fs::path(ps.base_dir) / f;
    g_.play_file = f.lexically_normal().string();
    g_.play_loc = ps.loc;
    size_t k = 0;
    for (auto t : pl["topics"]) {
      const YAML::Node raw_t = ps.value["topics"][k++];
      Location tl = loc_of(ps.loc.file, raw_t);
      if (!t.IsMap() || !t["topic"] || !t["to"]) {
        error(tl.str() + ": a played topic is {topic: /node/port, to: node.input}");
        continue;
      }
      check_keys(raw_t, ps.loc.file, {"topic", "to"}, "a played topic", errors_);
      PlayRoute r;
      r.topic = t["topic"].as<std::string>("");
      r.loc = tl;
      size_t node = 0, port = 0;
      if (parse_end(Sourced{t["to"], tl, ps.base_dir}, false, node, port) != NodeResult::kResolved)
        continue;
      r.to_node = node;
      r.to_port = uint32_t(port);
      if (!wire(node, port, tl)) continue;
      g_.play.push_back(r);
    }
  }

  void required_inputs() {
    for (size_t i = 0; i < tmp_.size(); ++i) {
      const auto* d = tmp_[i].plugin->desc;
      for (uint32_t p = 0; p < d->input_count; ++p)
        if ((d->inputs[p].flags & PEL_PORT_REQUIRED) && !wired_.count({i, p}))
          error(tmp_[i].loc.str() + ": node '" + tmp_[i].name + "': required input '" +
                d->inputs[p].name + "' (" + d->inputs[p].schema + ") is not connected");
    }
  }

  // ---- cycles and order: Kahn over undelayed connections, ties by declaration order.
  bool order() {
    const size_t n = tmp_.size();
    std::vector<std::vector<size_t>> adj(n);
    std::vector<int> indeg(n, 0);
    for (const auto& c : g_.connections)
      if (!c.delay && c.from_node != c.to_node) {
        adj[c.from_node].push_back(c.to_node);
        indeg[c.to_node]++;
      } else if (!c.delay) {
        error(c.loc.str() + ": connection " + c.text +
              " feeds a node back into itself without 'delay: true'");
      }
    std::vector<size_t> order;
    std::set<std::pair<size_t, size_t>> ready;  // (declaration order, index)
    for (size_t i = 0; i < n; ++i)
      if (!indeg[i]) ready.insert({raws_[i]->order, i});
    while (!ready.empty()) {
      size_t i = ready.begin()->second;
      ready.erase(ready.begin());
      order.push_back(i);
      for (size_t j : adj[i])
        if (--indeg[j] == 0) ready.insert({raws_[j]->order, j});
    }
    if (order.size() != n) {
      report_cycle(adj);
      return false;
    }
    std::vector<size_t> remap(n);
    for (size_t k = 0; k < n; ++k) remap[order[k]] = k;
    for (size_t k = 0; k < n; ++k) g_.nodes.push_back(std::move(tmp_[order[k]]));
    for (auto& c : g_.connections) {
      c.from_node = remap[c.from_node];
      c.to_node = remap[c.to_node];
    }
    for (auto& r : g_.play) r.to_node = remap[r.to_node];
    return true;
  }

  // One concrete cycle, so that the user sees where to put the delay.
  void report_cycle(const std::vector<std::vector<size_t>>& adj) {
    const size_t n = tmp_.size();
    std::vector<int> state(n, 0);
    std::vector<size_t> path;
    std::function<bool(size_t)> dfs = [&](size_t u) {
      state[u] = 1;
      path.push_back(u);
      for (size_t v : adj[u]) {
        if (state[v] == 1) {
          std::string cyc;
          auto it = std::find(path.begin(), path.end(), v);
          for (; it != path.end(); ++it) cyc += tmp_[*it].name + " -> ";
          cyc += tmp_[v].name;
          Location where;
          for (const auto& c : g_.connections)
            if (!c.delay && c.from_node == u && c.to_node == v) where = c.loc;
          error(where.str() + ": cycle without a declared delay: " + cyc +
                " (mark one connection of the loop with 'delay: true')");
          return true;
        }
        if (state[v] == 0 && dfs(v)) return true;
      }
      state[u] = 2;
      path.pop_back();
      return false;
    };
    for (size_t i = 0; i < n; ++i)
      if (state[i] == 0 && dfs(i)) break;
  }

  // The resolved config, as recorded: deterministic text independent of includes.
  static std::string resolved_yaml(const Graph& g) {
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "schema" << YAML::Value << "pelorus.graph/1";
    // The transport's parameters are left out on purpose: the parts of a
    // distributed run compare this text, and each host may need its own peers.
    if (!g.processes.empty())
      e << YAML::Key << "processes" << YAML::Value << YAML::Flow << g.processes;
    e << YAML::Key << "nodes" << YAML::Value << YAML::BeginMap;
    for (const auto& nd : g.nodes) {
      e << YAML::Key << nd.name << YAML::Value << YAML::BeginMap << YAML::Key << "plugin"
        << YAML::Value << nd.plugin_id;
      if (nd.rate_hz > 0) e << YAML::Key << "rate_hz" << YAML::Value << nd.rate_hz;
      if (!g.processes.empty())
        e << YAML::Key << "process" << YAML::Value << g.processes[nd.process];
      if (nd.trigger_port >= 0)
        e << YAML::Key << "trigger" << YAML::Value << nd.plugin->desc->inputs[nd.trigger_port].name;
      e << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
      for (const auto& [k, v] : nd.param_text) e << YAML::Key << k << YAML::Value << v;
      e << YAML::EndMap << YAML::EndMap;
    }
    e << YAML::EndMap << YAML::Key << "connections" << YAML::Value << YAML::BeginSeq;
    for (const auto& c : g.connections) e << c.text + (c.delay ? " (delay)" : "");
    e << YAML::EndSeq << YAML::EndMap;
    return e.c_str();
  }
};

}  // namespace

Graph resolve_graph(const RawGraph& raw, const PluginRegistry& registry,
                    std::vector<std::string>& errors) {
  return Resolver(raw, registry, errors).run();
}

}  // namespace pelorus::host

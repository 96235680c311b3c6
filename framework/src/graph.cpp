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
    if (!read_text_file(path, text, errors) || !load_yaml_checked(text, path, root, errors)) return;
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
    if (stack.size() == 1 || g.name.empty())
      if (auto n = root["name"]) g.name = n.as<std::string>("");
    if (auto v = root["vars"]) {
      if (!v.IsMap())
        errors.push_back(loc_of(path, v).str() + ": 'vars' must be a mapping");
      else
        for (auto it = v.begin(); it != v.end(); ++it)
          g.vars[it->first.as<std::string>()] = {it->second, loc_of(path, it->second), dir};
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
    if (auto pl = root["play"]) g.play = Sourced{pl, loc_of(path, pl), dir};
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
    stack.pop_back();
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
    if (load_yaml_checked(out, loc.str(), v, refused)) return v;
    if (!refused.empty() && refused.front().find("YAML syntax error") == std::string::npos) {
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
    if (!load_yaml_checked(val, loc.str(), v, refused)) {
      if (refused.front().find("YAML syntax error") == std::string::npos) {
        errors.push_back(refused.front());
        continue;
      }
      v = YAML::Node(val);  // not YAML: the text itself
    }
    if (val.empty()) v = YAML::Node("");
    Sourced s{v, loc, cwd};
    if (head == "vars")
      g.vars[key] = s;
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

Graph resolve_graph(const RawGraph& raw, const PluginRegistry& registry,
                    std::vector<std::string>& errors) {
  Graph g;
  g.file = raw.file;
  g.name = raw.name;
  for (char ch : raw.name.empty() ? std::string("graph") : raw.name)
    g.topic_name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  if (!std::isalpha(static_cast<unsigned char>(g.topic_name[0]))) g.topic_name = "g" + g.topic_name;
  g.plugin_paths = raw.plugin_paths;
  g.record_exclude = raw.record_exclude;
  // Variables first: they may refer to each other only by plain value.
  for (const auto& [k, v] : raw.vars) {
    if (v.value.IsScalar())
      g.vars[k] = v.value.Scalar();
    else
      errors.push_back(v.loc.str() + ": variable '" + k + "' must be a scalar");
  }
  // Paths in vars are relative to the file that defines them; resolve those that look like files.
  std::error_code path_ec;  // a name the OS refuses (too long, ...) is simply not a file
  for (const auto& [k, v] : raw.vars) {
    if (!v.value.IsScalar()) continue;
    const std::string& s = v.value.Scalar();
    if ((s.find('/') != std::string::npos || s.size() > 5) && fs::path(s).is_relative() &&
        s.find("${") == std::string::npos && fs::exists(fs::path(v.base_dir) / s, path_ec))
      g.vars[k] = (fs::path(v.base_dir) / s).lexically_normal().string();
  }
  for (const auto& [k, v] : raw.clock) {
    YAML::Node val = expand_node(v.value, g.vars, v.loc, errors);
    double d = 0;
    if (k == "mode") {
      std::string m = val.as<std::string>("");
      if (m != "sim" && m != "wall")
        errors.push_back(v.loc.str() + ": clock.mode must be 'sim' or 'wall', not '" + m + "'");
      else
        g.clock.mode = m;
    } else if (k != "realtime_factor" && k != "duration_s" && k != "seed") {
      // Reached only through --set (the file's keys are checked when it is read).
      errors.push_back(v.loc.str() + ": unknown clock key '" + k +
                       "' (expected one of: duration_s, mode, realtime_factor, seed)");
    } else if (!as_double(val, d) || !std::isfinite(d) || d < 0) {
      errors.push_back(v.loc.str() + ": clock." + k + " must be a finite number >= 0");
    } else if (k == "realtime_factor") {
      if (d != 0 && (d < kMinRealtimeFactor || d > kMaxRealtimeFactor))
        errors.push_back(v.loc.str() + ": clock.realtime_factor = " + fmt_num(d) +
                         " is out of range (0 = as fast as possible, or [" +
                         fmt_num(kMinRealtimeFactor) + ", " + fmt_num(kMaxRealtimeFactor) + "])");
      else
        g.clock.realtime_factor = d;
    } else if (k == "duration_s") {
      if (d > kMaxDurationS)
        errors.push_back(v.loc.str() + ": clock.duration_s = " + fmt_num(d) +
                         " s is out of range [0, " + fmt_num(kMaxDurationS) +
                         "] (0 = until a node requests stop)");
      else
        g.clock.duration_s = d;
    } else if (k == "seed") {
      if (std::floor(d) != d || d > kMaxSeed)
        errors.push_back(v.loc.str() + ": clock.seed must be an integer in [0, 2^53], got " +
                         v.value.as<std::string>(""));
      else
        g.clock.seed = uint64_t(d);
    }
  }
  // ${seed} is the run seed (clock.seed, `--seed`), unless the graph defines its own, so that
  // a node can tell seed k of a scenario from another (sim_world's perturb_seed).
  if (!raw.vars.count("seed")) g.vars["seed"] = std::to_string(g.clock.seed);
  if (raw.record) {
    YAML::Node r = expand_node(raw.record->value, g.vars, raw.record->loc, errors);
    bool b;
    if (r.IsScalar() && !(as_bool(r, b) && !b) && !r.Scalar().empty()) {
      fs::path p = r.Scalar();
      if (p.is_relative())
        p = fs::current_path(path_ec) / p;  // recordings land where the user runs
      g.record_path = p.lexically_normal().string();
    }
  }
  resolve_record_settings(raw, g, errors);

  for (const auto& [name, _] : raw.processes) g.processes.push_back(name);

  // ---- nodes
  std::map<std::string, size_t> index;
  std::vector<const RawNode*> raws;
  std::vector<ResolvedNode> tmp;
  std::vector<std::string> disabled;
  // One node (or the transport) against its plugin's schema: 1 = resolved,
  // 0 = disabled, -1 = errors reported.
  auto resolve_node = [&](const RawNode& rn, ResolvedNode& n) -> int {
    n.name = rn.name;
    n.loc = rn.loc;
    std::map<std::string, YAML::Node> f;
    for (const auto& [k, v] : rn.fields) f[k] = expand_node(v.value, g.vars, v.loc, errors);
    if (f.count("enabled")) {
      bool en = true;
      if (!as_bool(f["enabled"], en))
        errors.push_back(rn.fields.at("enabled").loc.str() + ": 'enabled' must be true or false");
      if (!en) return 0;
    }
    if (!f.count("plugin")) {
      errors.push_back(rn.loc.str() + ": node '" + rn.name +
                       "' has no 'plugin' (a plugin id such as org.pelorus.ipda)");
      return -1;
    }
    n.plugin_id = f["plugin"].as<std::string>("");
    n.plugin = registry.find(n.plugin_id);
    const Location& ploc = rn.fields.at("plugin").loc;
    if (!n.plugin) {
      std::vector<std::string> known;
      for (const auto& [id, _] : registry.plugins()) known.push_back(id);
      std::string msg =
          ploc.str() + ": node '" + rn.name + "': unknown plugin id '" + n.plugin_id + "'";
      msg += known.empty() ? " (no plugins found on the plugin path)"
                           : " (known: " + join(known) + ")";
      for (const auto& e : registry.errors()) msg += "\n  note: " + e.path + ": " + e.reason;
      errors.push_back(msg);
      g.unknown_plugin = true;
      return -1;
    }
    const auto* d = n.plugin->desc;
    if (f.count("rate_hz")) {
      double r = 0;
      // Bounded below so that the period in ns (and its multiples over a run) fit int64.
      if (!as_double(f["rate_hz"], r) || !std::isfinite(r) || r < kMinRateHz || r > kMaxRateHz)
        errors.push_back(rn.fields.at("rate_hz").loc.str() + ": rate_hz must be a number in [" +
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
        errors.push_back(rn.fields.at("trigger").loc.str() + ": trigger '" + t +
                         "' is not an input of " + n.plugin_id + " (inputs: " + join(ins) + ")");
      }
    }
    if (f.count("on_error")) {
      std::string p = f["on_error"].as<std::string>("");
      if (p == "stop")
        n.on_error = OnError::kStop;
      else if (p == "continue")
        n.on_error = OnError::kContinue;
      else if (p == "deactivate")
        n.on_error = OnError::kDeactivate;
      else
        errors.push_back(rn.fields.at("on_error").loc.str() +
                         ": on_error must be stop, continue or deactivate, not '" + p + "'");
    }
    // ---- parameters against the plugin's schema
    for (const auto& [k, v] : rn.params) {
      bool known = false;
      for (uint32_t i = 0; i < d->param_count; ++i) known |= (k == d->params[i].name);
      if (!known) {
        std::vector<std::string> names;
        for (uint32_t i = 0; i < d->param_count; ++i) names.push_back(d->params[i].name);
        errors.push_back(
            v.loc.str() + ": node '" + rn.name + "': unknown parameter '" + k + "' for " +
            n.plugin_id +
            (names.empty() ? " (it takes none)" : " (expected one of: " + join(names) + ")"));
      }
    }
    n.params.resize(d->param_count);
    for (uint32_t i = 0; i < d->param_count; ++i) {
      const auto& pd = d->params[i];
      pel_param_value_t& out = n.params[i];
      out = pel_param_value_t{};
      out.type = pd.type;
      YAML::Node val;
      Location vloc = rn.loc;
      std::string base = fs::path(raw.file).parent_path().string();
      auto it = rn.params.find(pd.name);
      if (it != rn.params.end()) {
        val = expand_node(it->second.value, g.vars, it->second.loc, errors);
        vloc = it->second.loc;
        base = it->second.base_dir;
      } else if (pd.default_yaml) {
        try {
          val = YAML::Load(pd.default_yaml);
        } catch (...) {
          errors.push_back(std::string(n.plugin->library->path) + ": plugin " + n.plugin_id +
                           " declares an unparsable default for '" + pd.name + "'");
          continue;
        }
      } else {
        if (pd.flags & PEL_PARAM_REQUIRED)
          errors.push_back(
              rn.loc.str() + ": node '" + rn.name + "': required parameter '" + pd.name + "' (" +
              type_name(pd.type) +
              (pd.description && *pd.description ? ": " + std::string(pd.description) : "") +
              ") is missing");
        continue;
      }
      std::string where = vloc.str() + ": node '" + rn.name + "': parameter '" + pd.name + "'";
      auto range_ok = [&](double x) {
        if (!std::isfinite(x)) {
          errors.push_back(where + " must be finite, got " + fmt_num(x));
          return false;
        }
        if (((pd.flags & PEL_PARAM_HAS_MIN) && x < pd.min) ||
            ((pd.flags & PEL_PARAM_HAS_MAX) && x > pd.max)) {
          errors.push_back(where + " = " + fmt_num(x) + " is out of range [" +
                           ((pd.flags & PEL_PARAM_HAS_MIN) ? fmt_num(pd.min) : "-inf") + ", " +
                           ((pd.flags & PEL_PARAM_HAS_MAX) ? fmt_num(pd.max) : "inf") + "]" +
                           (pd.unit && *pd.unit ? std::string(" ") + pd.unit : ""));
          return false;
        }
        return true;
      };
      bool ok = true;
      switch (pd.type) {
        case PEL_PARAM_BOOL: {
          bool b;
          if (!val.IsScalar() || !as_bool(val, b)) {
            errors.push_back(where + " must be true or false");
            ok = false;
          } else
            out.i = b;
          break;
        }
        case PEL_PARAM_INT: {
          double x;
          if (!as_double(val, x) || std::floor(x) != x) {
            errors.push_back(where + " must be an integer");
            ok = false;
          } else if (range_ok(x))
            out.i = int64_t(x);
          else
            ok = false;
          break;
        }
        case PEL_PARAM_DOUBLE: {
          double x;
          if (!as_double(val, x)) {
            errors.push_back(where + " must be a number");
            ok = false;
          } else if (range_ok(x))
            out.d = x;
          else
            ok = false;
          break;
        }
        case PEL_PARAM_STRING:
        case PEL_PARAM_PATH: {
          if (!val.IsScalar() && !val.IsNull()) {
            errors.push_back(where + " must be a string");
            ok = false;
            break;
          }
          std::string s = val.IsNull() ? "" : val.Scalar();
          if (pd.type == PEL_PARAM_PATH && !s.empty()) {
            fs::path p = s;
            if (p.is_relative()) p = fs::path(base) / p;
            s = p.lexically_normal().string();
            // A required path of a node is an input it reads (a scenario, a vessel file):
            // "valid" must not be said of a graph that cannot start. (A transport's
            // required folder may be created by it, so transports are not checked.)
            std::error_code pec;
            const bool is_transport = raw.transport && &rn == &*raw.transport;
            if ((pd.flags & PEL_PARAM_REQUIRED) && !is_transport && !fs::exists(p, pec)) {
              errors.push_back(where + ": '" + s + "' not found" +
                               (pec ? " (" + pec.message() + ")" : ""));
              ok = false;
            }
          }
          n.strings.push_back(std::make_shared<const std::string>(s));
          out.s = n.strings.back()->c_str();
          break;
        }
        case PEL_PARAM_DOUBLE_ARRAY: {
          if (!val.IsSequence()) {
            errors.push_back(where + " must be a list of numbers");
            ok = false;
            break;
          }
          std::vector<double> a;
          for (auto x : val) {
            double v;
            if (!as_double(x, v)) {
              errors.push_back(where + " must contain only numbers");
              ok = false;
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
          break;
        }
        case PEL_PARAM_YAML: {
          n.strings.push_back(std::make_shared<const std::string>(YAML::Dump(val)));
          out.s = n.strings.back()->c_str();
          break;
        }
        default:
          errors.push_back(where + ": plugin declares an unknown parameter type");
          ok = false;
      }
      if (ok) {
        out.is_set = 1;
        n.param_text[pd.name] = to_yaml_text(val);
      }
    }
    return 1;
  };
  for (const auto& rn : raw.nodes) {
    ResolvedNode n;
    int r = resolve_node(rn, n);
    if (r == 0) disabled.push_back(rn.name);
    if (r <= 0) continue;
    if (auto it = rn.fields.find("process"); it != rn.fields.end()) {
      YAML::Node v = expand_node(it->second.value, g.vars, it->second.loc, errors);
      std::string pn = v.as<std::string>("");
      auto pit = std::find(g.processes.begin(), g.processes.end(), pn);
      if (g.processes.empty())
        errors.push_back(it->second.loc.str() + ": node '" + rn.name + "' is placed in process '" +
                         pn + "' but the graph declares no 'processes'");
      else if (pit == g.processes.end())
        errors.push_back(it->second.loc.str() + ": node '" + rn.name + "': unknown process '" + pn +
                         "' (processes: " + join(g.processes) + ")");
      else
        n.process = size_t(pit - g.processes.begin());
    }
    index[n.name] = tmp.size();
    raws.push_back(&rn);
    tmp.push_back(std::move(n));
  }

  // ---- connections
  auto parse_end = [&](const Sourced& s, bool output, size_t& node, size_t& port) -> int {
    YAML::Node v = expand_node(s.value, g.vars, s.loc, errors);
    std::string text = v.as<std::string>("");
    auto dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) {
      errors.push_back(s.loc.str() + ": '" + text + "' must be node.port");
      return -1;
    }
    std::string nn = text.substr(0, dot), pn = text.substr(dot + 1);
    if (std::find(disabled.begin(), disabled.end(), nn) != disabled.end()) return 0;  // dropped
    auto it = index.find(nn);
    if (it == index.end()) {
      bool exists = std::any_of(raw.nodes.begin(), raw.nodes.end(),
                                [&](const RawNode& r) { return r.name == nn; });
      if (!exists) errors.push_back(s.loc.str() + ": no node named '" + nn + "'");
      return -1;
    }
    node = it->second;
    const auto* d = tmp[node].plugin->desc;
    uint32_t count = output ? d->output_count : d->input_count;
    const pel_port_descriptor_t* ports = output ? d->outputs : d->inputs;
    for (uint32_t i = 0; i < count; ++i)
      if (pn == ports[i].name) {
        port = i;
        return 1;
      }
    std::vector<std::string> names;
    for (uint32_t i = 0; i < count; ++i) names.push_back(ports[i].name);
    errors.push_back(s.loc.str() + ": '" + pn + "' is not an " + (output ? "output" : "input") +
                     " of node '" + nn + "' (" + tmp[node].plugin_id + " " +
                     (output ? "outputs" : "inputs") + ": " +
                     (names.empty() ? "none" : join(names)) + ")");
    return -1;
  };
  std::map<std::pair<size_t, size_t>, Location> wired;
  for (const auto& rc : raw.connections) {
    if (rc.enabled) {
      bool en = true;
      YAML::Node v = expand_node(rc.enabled->value, g.vars, rc.enabled->loc, errors);
      if (!as_bool(v, en))
        errors.push_back(rc.enabled->loc.str() + ": 'enabled' must be true or false");
      if (!en) continue;
    }
    ResolvedConnection c;
    c.loc = rc.loc;
    int a = parse_end(rc.from, true, c.from_node, c.from_port);
    int b = parse_end(rc.to, false, c.to_node, c.to_port);
    if (a <= 0 || b <= 0) continue;
    if (rc.delay) {
      bool dl = false;
      if (!as_bool(expand_node(rc.delay->value, g.vars, rc.delay->loc, errors), dl))
        errors.push_back(rc.delay->loc.str() + ": 'delay' must be true or false");
      c.delay = dl;
    }
    const auto& out = tmp[c.from_node].plugin->desc->outputs[c.from_port];
    const auto& in = tmp[c.to_node].plugin->desc->inputs[c.to_port];
    c.text = tmp[c.from_node].name + "." + out.name + " -> " + tmp[c.to_node].name + "." + in.name;
    if (std::string(out.schema) != in.schema || out.schema_version != in.schema_version) {
      errors.push_back(rc.loc.str() + ": type mismatch on " + c.text + ": output is " + out.schema +
                       "/" + std::to_string(out.schema_version) + ", input expects " + in.schema +
                       "/" + std::to_string(in.schema_version));
      continue;
    }
    auto key = std::make_pair(c.to_node, c.to_port);
    if (wired.count(key) && !(in.flags & PEL_PORT_MULTIPLE)) {
      errors.push_back(rc.loc.str() + ": input " + tmp[c.to_node].name + "." + in.name +
                       " is already wired at " + wired[key].str() +
                       " (an input takes one connection)");
      continue;
    }
    wired[key] = rc.loc;
    if (rc.qos) {
      YAML::Node q = expand_node(rc.qos->value, g.vars, rc.qos->loc, errors);
      std::string where = rc.qos->loc.str() + ": qos of " + c.text;
      if (!q.IsMap()) {
        errors.push_back(where +
                         " must be a mapping {reliability, history_depth, deadline_s, "
                         "liveliness_s}");
      } else {
        check_keys(rc.qos->value, rc.qos->loc.file,
                   {"reliability", "history_depth", "deadline_s", "liveliness_s"}, "'qos'", errors);
        if (auto r = q["reliability"]) {
          std::string v = r.as<std::string>("");
          if (v == "reliable" || v == "best_effort")
            c.qos.reliable = v == "reliable";
          else
            errors.push_back(where + ": reliability must be 'reliable' or 'best_effort', not '" +
                             v + "'");
        }
        double x = 0;
        if (auto h = q["history_depth"]) {
          if (!as_double(h, x) || std::floor(x) != x || x < 0 || x > 1e6)
            errors.push_back(where +
                             ": history_depth must be an integer in [0, 1e6] (0 = keep all)");
          else
            c.qos.history_depth = uint32_t(x);
        }
        if (auto d = q["deadline_s"]) {
          if (!as_double(d, x) || !std::isfinite(x) || x < 0)
            errors.push_back(where + ": deadline_s must be a finite number >= 0 s (0 = none)");
          else
            c.qos.deadline_s = x;
        }
        if (auto l = q["liveliness_s"]) {
          if (!as_double(l, x) || !std::isfinite(x) || x < 0)
            errors.push_back(where +
                             ": liveliness_s must be a finite number >= 0 s (0 = infinite)");
          else
            c.qos.liveliness_s = x;
        }
      }
    }
    if (rc.topic) {
      YAML::Node t = expand_node(rc.topic->value, g.vars, rc.topic->loc, errors);
      static const std::regex topic_re("[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*");
      c.topic = t.as<std::string>("");
      if (!std::regex_match(c.topic, topic_re))
        errors.push_back(rc.topic->loc.str() + ": topic '" + c.topic +
                         "' must be '/'-separated identifiers, e.g. pelorus/fig4/tracks");
    } else {
      c.topic = "pelorus/" + g.topic_name + "/" + tmp[c.from_node].name + "/" + out.name + "/" +
                tmp[c.to_node].name + "/" + in.name;
    }
    g.connections.push_back(c);
  }
  // Each crossing connection needs a topic of its own: the lockstep counts samples per topic.
  {
    std::map<std::string, const ResolvedConnection*> topics;
    for (const auto& c : g.connections) {
      if (c.topic.find("/_") != std::string::npos)
        errors.push_back(c.loc.str() + ": topic '" + c.topic +
                         "': levels starting with '_' are reserved for the host");
      auto [it, fresh] = topics.emplace(c.topic, &c);
      if (!fresh)
        errors.push_back(c.loc.str() + ": topic '" + c.topic + "' is already used by " +
                         it->second->text + " (" + it->second->loc.str() + ")");
    }
  }
  // ---- placement: a connection between processes needs a transport
  if (raw.transport) {
    ResolvedNode t;
    if (resolve_node(*raw.transport, t) > 0) {
      if (t.plugin->desc->kind != PEL_KIND_TRANSPORT)
        errors.push_back(raw.transport->fields.at("plugin").loc.str() + ": plugin '" + t.plugin_id +
                         "' is not a transport (its kind is not 'transport')");
      else
        g.transport = std::move(t);
    }
  }
  if (!g.processes.empty() && !raw.transport) {
    for (const auto& c : g.connections)
      if (tmp[c.from_node].process != tmp[c.to_node].process) {
        errors.push_back(c.loc.str() + ": connection " + c.text + " crosses processes '" +
                         g.processes[tmp[c.from_node].process] + "' -> '" +
                         g.processes[tmp[c.to_node].process] +
                         "' but the graph has no 'transport' (e.g. transport: {plugin: "
                         "org.pelorus.dds})");
        break;
      }
  }
  // ---- play: recorded topics into inputs (the recording is read when the run starts)
  if (raw.play) {
    const Sourced& ps = *raw.play;
    YAML::Node pl = expand_node(ps.value, g.vars, ps.loc, errors);
    if (!pl.IsMap() || !pl["file"] || !pl["topics"] || !pl["topics"].IsSequence()) {
      errors.push_back(ps.loc.str() +
                       ": 'play' must be {file: RECORDING.mcap, topics: [{topic: /node/port, to: "
                       "node.input}, ...]}");
    } else {
      check_keys(ps.value, ps.loc.file, {"file", "topics"}, "'play'", errors);
      fs::path f = pl["file"].as<std::string>("");
      if (f.is_relative()) f = fs::path(ps.base_dir) / f;
      g.play_file = f.lexically_normal().string();
      g.play_loc = ps.loc;
      size_t k = 0;
      for (auto t : pl["topics"]) {
        const YAML::Node raw_t = ps.value["topics"][k++];
        Location tl = loc_of(ps.loc.file, raw_t);
        if (!t.IsMap() || !t["topic"] || !t["to"]) {
          errors.push_back(tl.str() + ": a played topic is {topic: /node/port, to: node.input}");
          continue;
        }
        check_keys(raw_t, ps.loc.file, {"topic", "to"}, "a played topic", errors);
        PlayRoute r;
        r.topic = t["topic"].as<std::string>("");
        r.loc = tl;
        size_t node = 0, port = 0;
        if (parse_end(Sourced{t["to"], tl, ps.base_dir}, false, node, port) <= 0) continue;
        r.to_node = node;
        r.to_port = uint32_t(port);
        const auto& in = tmp[node].plugin->desc->inputs[port];
        auto key = std::make_pair(node, port);
        if (wired.count(key) && !(in.flags & PEL_PORT_MULTIPLE)) {
          errors.push_back(tl.str() + ": input " + tmp[node].name + "." + in.name +
                           " is already wired at " + wired[key].str() +
                           " (an input takes one connection)");
          continue;
        }
        wired[key] = tl;
        g.play.push_back(r);
      }
    }
  }
  for (size_t i = 0; i < tmp.size(); ++i) {
    const auto* d = tmp[i].plugin->desc;
    for (uint32_t p = 0; p < d->input_count; ++p)
      if ((d->inputs[p].flags & PEL_PORT_REQUIRED) && !wired.count({i, p}))
        errors.push_back(tmp[i].loc.str() + ": node '" + tmp[i].name + "': required input '" +
                         d->inputs[p].name + "' (" + d->inputs[p].schema + ") is not connected");
  }

  // ---- cycles and order: Kahn over undelayed connections, ties by declaration order.
  size_t n = tmp.size();
  std::vector<std::vector<size_t>> adj(n);
  std::vector<int> indeg(n, 0);
  for (const auto& c : g.connections)
    if (!c.delay && c.from_node != c.to_node) {
      adj[c.from_node].push_back(c.to_node);
      indeg[c.to_node]++;
    } else if (!c.delay) {
      errors.push_back(c.loc.str() + ": connection " + c.text +
                       " feeds a node back into itself without 'delay: true'");
    }
  std::vector<size_t> order;
  std::set<std::pair<size_t, size_t>> ready;  // (declaration order, index)
  for (size_t i = 0; i < n; ++i)
    if (!indeg[i]) ready.insert({raws[i]->order, i});
  while (!ready.empty()) {
    size_t i = ready.begin()->second;
    ready.erase(ready.begin());
    order.push_back(i);
    for (size_t j : adj[i])
      if (--indeg[j] == 0) ready.insert({raws[j]->order, j});
  }
  if (order.size() != n) {
    // Report one concrete cycle so the user sees where to put the delay.
    std::vector<int> state(n, 0);
    std::vector<size_t> path;
    std::function<bool(size_t)> dfs = [&](size_t u) {
      state[u] = 1;
      path.push_back(u);
      for (size_t v : adj[u]) {
        if (state[v] == 1) {
          std::string cyc;
          auto it = std::find(path.begin(), path.end(), v);
          for (; it != path.end(); ++it) cyc += tmp[*it].name + " -> ";
          cyc += tmp[v].name;
          Location where;
          for (const auto& c : g.connections)
            if (!c.delay && c.from_node == u && c.to_node == v) where = c.loc;
          errors.push_back(where.str() + ": cycle without a declared delay: " + cyc +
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
    return g;
  }
  std::vector<size_t> remap(n);
  for (size_t k = 0; k < n; ++k) remap[order[k]] = k;
  for (size_t k = 0; k < n; ++k) g.nodes.push_back(std::move(tmp[order[k]]));
  for (auto& c : g.connections) {
    c.from_node = remap[c.from_node];
    c.to_node = remap[c.to_node];
  }
  for (auto& r : g.play) r.to_node = remap[r.to_node];

  // The resolved config, as recorded: deterministic text independent of includes.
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
    if (!g.processes.empty()) e << YAML::Key << "process" << YAML::Value << g.processes[nd.process];
    if (nd.trigger_port >= 0)
      e << YAML::Key << "trigger" << YAML::Value << nd.plugin->desc->inputs[nd.trigger_port].name;
    e << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : nd.param_text) e << YAML::Key << k << YAML::Value << v;
    e << YAML::EndMap << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::Key << "connections" << YAML::Value << YAML::BeginSeq;
  for (const auto& c : g.connections) e << c.text + (c.delay ? " (delay)" : "");
  e << YAML::EndSeq << YAML::EndMap;
  g.resolved_yaml = e.c_str();
  return g;
}

}  // namespace pelorus::host

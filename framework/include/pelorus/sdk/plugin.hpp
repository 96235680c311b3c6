// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: write a plugin in C++ without touching the C ABI.
//
// Derive a class from pelorus::Node, give it a static `spec()` describing its
// ports and parameters, register it with PEL_REGISTER_NODE(Class) in one of the
// plugin's own .cpp files, and put PEL_PLUGIN_LIBRARY() in exactly one .cpp.
// The SDK generates the C tables of pelorus/abi/plugin.h, and every call from
// the host goes through a trampoline that catches all exceptions, so nothing
// but status codes and C strings ever crosses the library boundary.
//
//   class Echo : public pelorus::Node {
//    public:
//     static pelorus::PluginSpec spec() {
//       return pelorus::PluginSpec("org.example.echo", PEL_KIND_OTHER)
//           .input<pel_nav_state_t>("in", PEL_PORT_REQUIRED)
//           .output<pel_nav_state_t>("out")
//           .param_double("gain", 1.0, 0.0, 10.0, "", "scale");
//     }
//     using Node::Node;
//     void on_input(uint32_t, const void* msg) override {
//       auto m = *static_cast<const pel_nav_state_t*>(msg);
//       publish(0, m);
//     }
//   };
//   PEL_REGISTER_NODE(Echo);
//   PEL_PLUGIN_LIBRARY();
//
// Registrations must live in the plugin module's own object files: objects
// pulled from a static library are dropped by the linker when nothing refers
// to them.
#pragma once

#include <pelorus/abi/pelorus.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <pelorus/sdk/messages.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#define PEL_SDK_HIDDEN __attribute__((visibility("hidden")))

namespace pelorus {

/// Throw from any Node method to fail the call with a status and message.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, pel_status_t status = PEL_ERR_RUNTIME)
      : std::runtime_error(what), status_(status) {}
  pel_status_t status() const { return status_; }

 private:
  pel_status_t status_;
};

class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& what) : Error(what, PEL_ERR_CONFIG) {}
};

/// Builder for a plugin descriptor. Owns every string it hands out.
class PluginSpec {
 public:
  PluginSpec(std::string id, pel_plugin_kind_t kind) {
    desc_.struct_size = sizeof(pel_plugin_descriptor_t);
    desc_.id = keep(std::move(id));
    desc_.kind = static_cast<uint32_t>(kind);
    desc_.name = desc_.id;
    desc_.vendor = keep("");
    desc_.version = keep("0.1.0");
    desc_.description = keep("");
  }
  PluginSpec& name(std::string v) {
    desc_.name = keep(std::move(v));
    return *this;
  }
  PluginSpec& vendor(std::string v) {
    desc_.vendor = keep(std::move(v));
    return *this;
  }
  PluginSpec& version(std::string v) {
    desc_.version = keep(std::move(v));
    return *this;
  }
  PluginSpec& description(std::string v) {
    desc_.description = keep(std::move(v));
    return *this;
  }

  template <class M>
  PluginSpec& input(std::string name, uint32_t flags = 0, std::string description = "") {
    const pel_schema_descriptor_t* d = uses<M>();
    inputs_.push_back(port(std::move(name), d->name, d->version, flags, std::move(description)));
    return *this;
  }
  template <class M>
  PluginSpec& output(std::string name, std::string description = "") {
    const pel_schema_descriptor_t* d = uses<M>();
    outputs_.push_back(port(std::move(name), d->name, d->version, 0u, std::move(description)));
    return *this;
  }
  /// The message types of the ports that the host does not have built in (PEL_MESSAGE).
  const std::vector<const pel_schema_descriptor_t*>& declared_schemas() const { return schemas_; }
  /// Port with a schema the SDK has no traits for (third-party message types).
  PluginSpec& raw_input(std::string name, std::string schema, uint32_t version,
                        uint32_t flags = 0) {
    inputs_.push_back(port(std::move(name), keep(std::move(schema)), version, flags, ""));
    return *this;
  }

  PluginSpec& param_double(std::string name, double def, double min, double max, std::string unit,
                           std::string description) {
    return add_param(std::move(name), PEL_PARAM_DOUBLE, num(def),
                     PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX, min, max, std::move(unit),
                     std::move(description));
  }
  PluginSpec& param_int(std::string name, int64_t def, int64_t min, int64_t max,
                        std::string description) {
    return add_param(std::move(name), PEL_PARAM_INT, std::to_string(def),
                     PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX, double(min), double(max), "",
                     std::move(description));
  }
  PluginSpec& param_bool(std::string name, bool def, std::string description) {
    return add_param(std::move(name), PEL_PARAM_BOOL, def ? "true" : "false", 0, 0, 0, "",
                     std::move(description));
  }
  PluginSpec& param_string(std::string name, std::string def, std::string description) {
    return add_param(std::move(name), PEL_PARAM_STRING, quote(def), 0, 0, 0, "",
                     std::move(description));
  }
  /// A file path; relative values are resolved against the YAML file that sets them.
  /// An empty default makes the path optional; `required` makes the graph provide it.
  PluginSpec& param_path(std::string name, bool required, std::string description) {
    return add_param(std::move(name), PEL_PARAM_PATH,
                     required ? std::string() : std::string("\"\""),
                     required ? PEL_PARAM_REQUIRED : 0, 0, 0, "", std::move(description), required);
  }
  PluginSpec& param_array(std::string name, const std::vector<double>& def, double min, double max,
                          std::string unit, std::string description) {
    std::string y = "[";
    for (size_t i = 0; i < def.size(); ++i) y += (i ? ", " : "") + num(def[i]);
    y += "]";
    return add_param(std::move(name), PEL_PARAM_DOUBLE_ARRAY, y,
                     PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX, min, max, std::move(unit),
                     std::move(description));
  }
  /// Any YAML subtree (lists of waypoints, maps...), handed to the plugin as text.
  /// default_yaml empty + required=false means "absent unless given".
  PluginSpec& param_yaml(std::string name, std::string default_yaml, bool required,
                         std::string description) {
    return add_param(std::move(name), PEL_PARAM_YAML, std::move(default_yaml),
                     required ? PEL_PARAM_REQUIRED : 0, 0, 0, "", std::move(description), required);
  }
  PluginSpec& required_double(std::string name, double min, double max, std::string unit,
                              std::string description) {
    return add_param(std::move(name), PEL_PARAM_DOUBLE, "",
                     PEL_PARAM_REQUIRED | PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX, min, max,
                     std::move(unit), std::move(description), true);
  }

  /// The C descriptor; pointers stay valid as long as this object lives.
  const pel_plugin_descriptor_t* descriptor() {
    desc_.inputs = inputs_.empty() ? nullptr : inputs_.data();
    desc_.input_count = static_cast<uint32_t>(inputs_.size());
    desc_.outputs = outputs_.empty() ? nullptr : outputs_.data();
    desc_.output_count = static_cast<uint32_t>(outputs_.size());
    desc_.params = params_.empty() ? nullptr : params_.data();
    desc_.param_count = static_cast<uint32_t>(params_.size());
    return &desc_;
  }
  const char* id() const { return desc_.id; }

 private:
  const char* keep(std::string s) {
    strings_->push_back(std::move(s));
    return strings_->back().c_str();
  }
  // A port's stable id is a hash of its name (FNV-1a, 32 bits): it survives
  // adding and reordering ports; the host refuses a library where two collide.
  static uint32_t port_id(const std::string& name) {
    uint32_t h = 2166136261u;
    for (unsigned char c : name) h = (h ^ c) * 16777619u;
    return h;
  }
  template <class M>
  const pel_schema_descriptor_t* uses() {
    const pel_schema_descriptor_t* d = MessageTraits<M>::descriptor();
    if (!MessageTraits<M>::builtin &&
        std::find(schemas_.begin(), schemas_.end(), d) == schemas_.end())
      schemas_.push_back(d);
    return d;
  }
  pel_port_descriptor_t port(std::string name, const char* schema, uint32_t version, uint32_t flags,
                             std::string description) {
    pel_port_descriptor_t p{};
    p.struct_size = sizeof(pel_port_descriptor_t);
    p.id = port_id(name);
    p.name = keep(std::move(name));
    p.schema = schema;
    p.schema_version = version;
    p.flags = flags;
    p.description = keep(std::move(description));
    return p;
  }
  static std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }
  static std::string quote(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
      if (c == '"' || c == '\\') q += '\\';
      q += c;
    }
    return q + "\"";
  }
  PluginSpec& add_param(std::string name, pel_param_type_t type, std::string def, uint32_t flags,
                        double min, double max, std::string unit, std::string description,
                        bool no_default = false) {
    pel_param_descriptor_t p{};
    p.struct_size = sizeof(pel_param_descriptor_t);
    p.name = keep(std::move(name));
    p.type = static_cast<uint32_t>(type);
    p.flags = flags;
    p.default_yaml = (no_default || def.empty()) ? nullptr : keep(std::move(def));
    p.min = min;
    p.max = max;
    p.unit = keep(std::move(unit));
    p.description = keep(std::move(description));
    params_.push_back(p);
    return *this;
  }

  pel_plugin_descriptor_t desc_{};
  std::vector<pel_port_descriptor_t> inputs_;
  std::vector<pel_port_descriptor_t> outputs_;
  std::vector<pel_param_descriptor_t> params_;
  std::vector<const pel_schema_descriptor_t*> schemas_;
  // Shared so that copies of a spec (the builder returns by reference and is
  // copied into place) keep every descriptor pointer valid.
  std::shared_ptr<std::deque<std::string>> strings_ = std::make_shared<std::deque<std::string>>();
};

/// Base class of every C++ plugin instance. Every virtual may throw; the SDK
/// turns exceptions into status codes at the boundary.
class Node {
 public:
  explicit Node(const pel_host_t* host) : host_(host) {}
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Read and check parameters; throw ConfigError on bad values.
  virtual void configure() {}
  /// Open devices, sockets, files.
  virtual void activate() {}
  /// A message on input `port` (index in spec order); valid during the call only.
  virtual void on_input(uint32_t port, const void* message) {
    (void)port;
    (void)message;
  }
  /// Periodic (rate_hz) or triggered step.
  virtual void step(int64_t now_ns) { (void)now_ns; }
  virtual void deactivate() {}
  /// Optional versioned interface (e.g. PEL_EXT_TRANSPORT); the pointer must
  /// stay valid until the instance is destroyed. Must not throw.
  virtual const void* extension(const char* id) noexcept {
    (void)id;
    return nullptr;
  }

  // ---- host services -------------------------------------------------------
  const pel_host_t* host() const { return host_; }
  std::string node_name() const { return host_->node_name ? host_->node_name : ""; }
  int64_t now_ns() const { return host_->now_ns(host_); }
  double now_s() const { return double(now_ns()) * 1e-9; }
  uint64_t seed() const { return host_->seed(host_); }
  void request_stop(const std::string& reason) const { host_->request_stop(host_, reason.c_str()); }
  bool input_connected(uint32_t port) const { return host_->input_connected(host_, port) != 0; }

  void log(pel_log_level_t level, const std::string& msg) const {
    host_->log(host_, level, msg.c_str());
  }
  /// A host service by versioned id (e.g. PEL_HOST_EXT_LOG), cast to its table; null if the
  /// host has none (an older host, or a table smaller than T).
  template <class T>
  const T* host_extension(const char* id) const {
    if (host_->struct_size < sizeof(pel_host_t) || !host_->get_extension) return nullptr;
    auto* t = static_cast<const T*>(host_->get_extension(host_, id));
    return t && t->struct_size >= sizeof(T) ? t : nullptr;
  }
  /// True if a message at `level` would be shown (always true on a host without the log
  /// extension), so that costly messages are built only when needed.
  bool log_enabled(pel_log_level_t level) const {
    const auto* l = host_extension<pel_host_log_t>(PEL_HOST_EXT_LOG);
    return !l || l->enabled(host_, level) != 0;
  }
  void log_debug(const std::string& m) const { log(PEL_LOG_DEBUG, m); }
  void log_info(const std::string& m) const { log(PEL_LOG_INFO, m); }
  void log_warn(const std::string& m) const { log(PEL_LOG_WARN, m); }
  void log_error(const std::string& m) const { log(PEL_LOG_ERROR, m); }

  /// Publish on output `port`; the host copies before returning.
  template <class M>
  void publish(uint32_t port, const M& message) const {
    static_assert(std::is_trivially_copyable_v<M>, "ABI messages are POD");
    pel_status_t st = host_->publish(host_, port, &message);
    if (st != PEL_OK) {
      throw Error("publish on output " + std::to_string(port) + " rejected by the host (status " +
                      std::to_string(int(st)) + ")",
                  st);
    }
  }

  pel_param_value_t param(const std::string& name) const {
    pel_param_value_t v{};
    v.struct_size = sizeof v;
    if (host_->get_param(host_, name.c_str(), &v) != PEL_OK) {
      throw ConfigError("parameter '" + name + "' is not declared in the plugin's schema");
    }
    return v;
  }
  bool has_param(const std::string& name) const { return param(name).is_set != 0; }
  double param_double(const std::string& name) const { return require(name).d; }
  int64_t param_int(const std::string& name) const { return require(name).i; }
  bool param_bool(const std::string& name) const { return require(name).i != 0; }
  std::string param_string(const std::string& name) const {
    auto v = param(name);
    return (v.is_set && v.s) ? std::string(v.s) : std::string();
  }
  std::vector<double> param_array(const std::string& name) const {
    auto v = require(name);
    return std::vector<double>(v.array, v.array + v.array_count);
  }

 private:
  pel_param_value_t require(const std::string& name) const {
    auto v = param(name);
    if (!v.is_set) throw ConfigError("parameter '" + name + "' is required");
    return v;
  }
  const pel_host_t* host_;
};

/// C++ face of the tool host given to commands.
class ToolHost {
 public:
  explicit ToolHost(const pel_tool_host_t* h) : h_(h) {}
  int run_graph(const std::string& config, const std::vector<std::string>& args) const {
    std::vector<const char*> argv;
    for (auto& a : args) argv.push_back(a.c_str());
    return h_->run_graph(h_, config.c_str(), int(argv.size()), argv.data());
  }
  void log(pel_log_level_t level, const std::string& m) const { h_->log(h_, level, m.c_str()); }
  std::string executable_path() const { return h_->executable_path ? h_->executable_path : ""; }
  std::string plugin_path() const { return h_->plugin_path ? h_->plugin_path : ""; }
  const pel_tool_host_t* raw() const { return h_; }

 private:
  const pel_tool_host_t* h_;
};

using CommandFn = int (*)(const ToolHost& host, const std::vector<std::string>& args);

namespace sdk_detail {

struct NodeRegistration {
  std::function<PluginSpec()> make_spec;
  std::function<std::unique_ptr<Node>(const pel_host_t*)> create;
  std::unique_ptr<PluginSpec> spec;  // built on first use
};

struct CommandRegistration {
  pel_command_descriptor_t desc;
  CommandFn fn;
};

/// The library's own path, given to init() by the host (empty before).
PEL_SDK_HIDDEN inline std::string& library_path() {
  static std::string p;
  return p;
}

PEL_SDK_HIDDEN inline std::deque<NodeRegistration>& nodes() {
  static std::deque<NodeRegistration> r;
  return r;
}
PEL_SDK_HIDDEN inline std::deque<CommandRegistration>& commands() {
  static std::deque<CommandRegistration> r;
  return r;
}

PEL_SDK_HIDDEN inline PluginSpec& spec_of(NodeRegistration& r) {
  if (!r.spec) r.spec = std::make_unique<PluginSpec>(r.make_spec());
  return *r.spec;
}

struct Instance {
  pel_plugin_t table{};
  std::unique_ptr<Node> node;
  std::string last_error;
};

template <class F>
pel_status_t guarded(const pel_plugin_t* self, F&& f) {
  auto* inst = static_cast<Instance*>(self->plugin_data);
  try {
    f(*inst->node);
    return PEL_OK;
  } catch (const Error& e) {
    inst->last_error = e.what();
    return e.status();
  } catch (const std::exception& e) {
    inst->last_error = e.what();
    return PEL_ERR_RUNTIME;
  } catch (...) {
    inst->last_error = "unknown exception";
    return PEL_ERR_RUNTIME;
  }
}

inline pel_status_t tr_configure(const pel_plugin_t* s) {
  return guarded(s, [](Node& n) { n.configure(); });
}
inline pel_status_t tr_activate(const pel_plugin_t* s) {
  return guarded(s, [](Node& n) { n.activate(); });
}
inline pel_status_t tr_on_input(const pel_plugin_t* s, uint32_t port, const void* msg) {
  return guarded(s, [&](Node& n) { n.on_input(port, msg); });
}
inline pel_status_t tr_step(const pel_plugin_t* s, int64_t now) {
  return guarded(s, [&](Node& n) { n.step(now); });
}
inline pel_status_t tr_deactivate(const pel_plugin_t* s) {
  return guarded(s, [](Node& n) { n.deactivate(); });
}
inline void tr_destroy(const pel_plugin_t* s) {
  auto* inst = static_cast<Instance*>(s->plugin_data);
  try {
    delete inst;
  } catch (...) {
  }
}
inline const char* tr_last_error(const pel_plugin_t* s) {
  return static_cast<Instance*>(s->plugin_data)->last_error.c_str();
}
inline const void* tr_get_extension(const pel_plugin_t* s, const char* id) {
  if (!id) return nullptr;
  return static_cast<Instance*>(s->plugin_data)->node->extension(id);
}

inline void copy_error(char* buf, uint32_t size, const std::string& msg) {
  if (!buf || size == 0) return;
  std::snprintf(buf, size, "%s", msg.c_str());
}

PEL_SDK_HIDDEN inline uint32_t f_plugin_count(const pel_plugin_factory_t*) {
  return static_cast<uint32_t>(nodes().size());
}
PEL_SDK_HIDDEN inline const pel_plugin_descriptor_t* f_plugin_descriptor(
    const pel_plugin_factory_t*, uint32_t i) {
  try {
    if (i >= nodes().size()) return nullptr;
    return spec_of(nodes()[i]).descriptor();
  } catch (...) {
    return nullptr;
  }
}
PEL_SDK_HIDDEN inline const pel_plugin_t* f_create(const pel_plugin_factory_t*, const char* id,
                                                   const pel_host_t* host, char* err,
                                                   uint32_t err_size) {
  try {
    for (auto& r : nodes()) {
      if (std::strcmp(spec_of(r).id(), id) != 0) continue;
      auto inst = std::make_unique<Instance>();
      inst->node = r.create(host);
      inst->table.struct_size = sizeof(pel_plugin_t);
      inst->table.plugin_data = inst.get();
      inst->table.configure = tr_configure;
      inst->table.activate = tr_activate;
      inst->table.on_input = tr_on_input;
      inst->table.step = tr_step;
      inst->table.deactivate = tr_deactivate;
      inst->table.destroy = tr_destroy;
      inst->table.last_error = tr_last_error;
      inst->table.get_extension = tr_get_extension;
      return &inst.release()->table;
    }
    copy_error(err, err_size, std::string("no plugin with id '") + id + "' in this library");
  } catch (const std::exception& e) {
    copy_error(err, err_size, e.what());
  } catch (...) {
    copy_error(err, err_size, "unknown exception while creating the instance");
  }
  return nullptr;
}
PEL_SDK_HIDDEN inline uint32_t f_command_count(const pel_command_factory_t*) {
  return static_cast<uint32_t>(commands().size());
}
PEL_SDK_HIDDEN inline const pel_command_descriptor_t* f_command_descriptor(
    const pel_command_factory_t*, uint32_t i) {
  return i < commands().size() ? &commands()[i].desc : nullptr;
}

// The library's own message types: those its plugins' ports use, each once.
PEL_SDK_HIDDEN inline std::vector<const pel_schema_descriptor_t*> declared_schemas() {
  std::vector<const pel_schema_descriptor_t*> all;
  for (auto& r : nodes())
    for (const auto* d : spec_of(r).declared_schemas())
      if (std::find(all.begin(), all.end(), d) == all.end()) all.push_back(d);
  return all;
}
PEL_SDK_HIDDEN inline uint32_t f_schema_count(const pel_schema_factory_t*) {
  try {
    return static_cast<uint32_t>(declared_schemas().size());
  } catch (...) {
    return 0;
  }
}
PEL_SDK_HIDDEN inline const pel_schema_descriptor_t* f_schema_descriptor(
    const pel_schema_factory_t*, uint32_t i) {
  try {
    auto all = declared_schemas();
    return i < all.size() ? all[i] : nullptr;
  } catch (...) {
    return nullptr;
  }
}

PEL_SDK_HIDDEN inline pel_status_t f_init(const char* plugin_path) {
  try {
    library_path() = plugin_path ? plugin_path : "";
    return PEL_OK;
  } catch (...) {
    return PEL_ERR_RUNTIME;
  }
}

PEL_SDK_HIDDEN inline const void* f_get_factory(const char* id) {
  static const pel_plugin_factory_t plugins = {sizeof(pel_plugin_factory_t), &f_plugin_count,
                                               &f_plugin_descriptor, &f_create};
  static const pel_command_factory_t cmds = {sizeof(pel_command_factory_t), &f_command_count,
                                             &f_command_descriptor};
  static const pel_schema_factory_t schemas = {sizeof(pel_schema_factory_t), &f_schema_count,
                                               &f_schema_descriptor};
  if (!id) return nullptr;
  if (std::strcmp(id, PEL_PLUGIN_FACTORY_ID) == 0) return &plugins;
  if (std::strcmp(id, PEL_SCHEMA_FACTORY_ID) == 0) return &schemas;
  if (std::strcmp(id, PEL_COMMAND_FACTORY_ID) == 0) return &cmds;
  return nullptr;
}

template <class T>
struct NodeRegistrar {
  NodeRegistrar() {
    NodeRegistration r;
    r.make_spec = [] { return T::spec(); };
    r.create = [](const pel_host_t* h) -> std::unique_ptr<Node> { return std::make_unique<T>(h); };
    nodes().push_back(std::move(r));
  }
};

template <CommandFn Fn>
int command_trampoline(const pel_tool_host_t* h, int argc, const char* const* argv) {
  try {
    std::vector<std::string> args;
    for (int i = 1; i < argc; ++i) args.emplace_back(argv[i]);
    return Fn(ToolHost(h), args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "error: unknown exception\n");
  }
  return 1;
}

template <CommandFn Fn>
struct CommandRegistrar {
  CommandRegistrar(const char* name, const char* summary) {
    commands().push_back({pel_command_descriptor_t{sizeof(pel_command_descriptor_t), 0u, name,
                                                   summary, &command_trampoline<Fn>},
                          Fn});
  }
};

}  // namespace sdk_detail
}  // namespace pelorus

#define PEL_SDK_CONCAT2(a, b) a##b
#define PEL_SDK_CONCAT(a, b) PEL_SDK_CONCAT2(a, b)

/// Register a Node subclass with a static `PluginSpec spec()` and a
/// constructor taking `const pel_host_t*`.
#define PEL_REGISTER_NODE(Class) \
  static ::pelorus::sdk_detail::NodeRegistrar<Class> PEL_SDK_CONCAT(pel_reg_node_, __COUNTER__)

/// Register `int fn(const pelorus::ToolHost&, const std::vector<std::string>& args)`
/// as the subcommand `pelorus <name> args...` (args exclude the command name).
#define PEL_REGISTER_COMMAND(name, summary, fn)                                                 \
  static ::pelorus::sdk_detail::CommandRegistrar<fn> PEL_SDK_CONCAT(pel_reg_cmd_, __COUNTER__)( \
      name, summary)

/// The path of this plugin library (as the host loaded it), e.g. to find data installed next
/// to it; empty before the host called init().
namespace pelorus {
inline std::string plugin_library_path() {
  return sdk_detail::library_path();
}
}  // namespace pelorus

/// Defines the library's exported entry point. Exactly once per plugin library.
#define PEL_PLUGIN_LIBRARY()                                                            \
  namespace {                                                                           \
  void pel_sdk_deinit() {}                                                              \
  }                                                                                     \
  extern "C" PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {                   \
      sizeof(pel_plugin_entry_t), PEL_ABI_VERSION_INIT, &::pelorus::sdk_detail::f_init, \
      &pel_sdk_deinit, &::pelorus::sdk_detail::f_get_factory}

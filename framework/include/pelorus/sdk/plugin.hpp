// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: write a plugin in C++ without touching the C ABI.
//
// Derive a class from pelorus::Node (or a role base of kinds.hpp), give it a
// static `spec()` describing its ports and parameters, register it with
// PEL_REGISTER_NODE(Class) in one of the plugin's own .cpp files, and put
// PEL_PLUGIN_LIBRARY() in exactly one .cpp. The SDK generates the C tables of
// pelorus/abi/plugin.h, and every call from the host goes through a trampoline
// that catches all exceptions, so nothing but status codes and C strings ever
// crosses the library boundary.
//
// Each port is declared once, as a typed handle (its name, flags and text);
// the spec lists it with the member function that reads it, and publish()
// takes the output handle, so a message of the wrong type does not compile and
// no port index is written by hand. Parameters are bound to the members of a
// config struct whose default member initialisers are the defaults; a
// std::optional member is a parameter that may be absent, choice() an
// enumeration the host checks (`pelorus validate`):
//
//   class Echo : public pelorus::Node {
//    public:
//     struct Config {
//       double gain = 1.0;
//       std::optional<double> limit;  // absent: no limit
//       Mode mode = Mode::kCopy;
//     };
//     static constexpr pelorus::Input<pel_nav_state_t> in{"in", PEL_PORT_REQUIRED, "state"};
//     static constexpr pelorus::Output<pel_nav_state_t> out{"out", "scaled state"};
//     static pelorus::PluginSpec spec() {
//       return pelorus::PluginSpec("org.example.echo", PEL_KIND_OTHER)
//           .input(in, &Echo::on_state)
//           .output(out)
//           .param("gain", &Config::gain, 0.0, 10.0, "", "scale")
//           .param("limit", &Config::limit, 0.0, 1e3, "m/s", "clamp the speed (absent: none)")
//           .choice("mode", &Config::mode, {{"copy", Mode::kCopy}, {"scale", Mode::kScale}},
//                   "what to do");
//     }
//     using Node::Node;
//     void configure() override { cfg_ = params<Config>(); }
//     void on_state(const pel_nav_state_t& m) { publish(out, m); }
//    private:
//     Config cfg_;
//   };
//   PEL_REGISTER_NODE(Echo);
//   PEL_PLUGIN_LIBRARY();
//
// The older spellings (param_double(...), publish(0, ...), on_input(port, msg))
// still work, so plugins convert one at a time.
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
#include <initializer_list>
#include <memory>
#include <optional>
#include <pelorus/sdk/messages.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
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

class Node;

namespace sdk_detail {
struct NodeAccess;
// A port's stable id is a hash of its name (FNV-1a, 32 bits): it survives
// adding and reordering ports; the host refuses a library where two collide.
constexpr uint32_t port_id(const char* name) {
  uint32_t h = 2166136261u;
  for (; *name; ++name) h = (h ^ static_cast<unsigned char>(*name)) * 16777619u;
  return h;
}
// One address per config struct type, to find its bindings without RTTI.
template <class C>
PEL_SDK_HIDDEN const void* type_key() {
  static const char key = 0;
  return &key;
}
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct unwrap {
  using type = T;
};
template <class T>
struct unwrap<std::optional<T>> {
  using type = T;
};
}  // namespace sdk_detail

/// An input port of message type M, declared once (usually a static constexpr member).
template <class M>
struct Input {
  const char* name;
  uint32_t flags = 0;  // PEL_PORT_*
  const char* description = "";
  constexpr uint32_t id() const { return sdk_detail::port_id(name); }
};

/// An output port of message type M; publish(handle, message) checks the type.
template <class M>
struct Output {
  const char* name;
  const char* description = "";
  constexpr uint32_t id() const { return sdk_detail::port_id(name); }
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
  /// A declared input; messages on it go to Node::on_input(index, message).
  template <class M>
  PluginSpec& input(const Input<M>& p) {
    return input<M>(p.name, p.flags, p.description);
  }
  /// A declared input whose messages go to `handler` of the plugin class N.
  template <class M, class N>
  PluginSpec& input(const Input<M>& p, void (N::*handler)(const M&)) {
    static_assert(std::is_base_of_v<Node, N>, "the handler must be a member of the plugin");
    input(p);
    handlers_.resize(inputs_.size());
    handlers_.back() = [handler](Node& n, const void* m) {
      (static_cast<N&>(n).*handler)(*static_cast<const M*>(m));
    };
    return *this;
  }
  template <class M>
  PluginSpec& output(const Output<M>& p) {
    return output<M>(p.name, p.description);
  }
  /// Replaces the description of a port declared before (e.g. by a role base of kinds.hpp)
  /// with what this plugin does with it.
  PluginSpec& describe(const std::string& port, std::string description) {
    bool found = false;
    for (auto* ports : {&inputs_, &outputs_})
      for (auto& p : *ports)
        if (port == p.name) {
          p.description = keep(description);
          found = true;
        }
    if (!found) throw Error("describe(): no port '" + port + "' in " + desc_.id);
    return *this;
  }
  /// Index of a declared port in this spec, or -1.
  int input_index(uint32_t id) const { return index_of(inputs_, id); }
  int output_index(uint32_t id) const { return index_of(outputs_, id); }
  const char* input_name(uint32_t i) const { return i < inputs_.size() ? inputs_[i].name : ""; }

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

  // ---- parameters bound to a config struct ---------------------------------
  // The default is the member's initial value in a default-constructed C; a
  // std::optional member has none (absent unless the graph sets it). Node::params<C>()
  // returns a C with every bound parameter read.

  /// bool, int, double, std::string or std::vector<double> member (or std::optional of one).
  template <class C, class T>
  PluginSpec& param(std::string name, T C::*member, std::string description) {
    return bind(std::move(name), member, 0u, 0.0, 0.0, "", std::move(description));
  }
  /// A number or number-array member with an inclusive range and a unit.
  template <class C, class T>
  PluginSpec& param(std::string name, T C::*member, double min, double max, std::string unit,
                    std::string description) {
    using V = typename sdk_detail::unwrap<T>::type;
    static_assert(std::is_arithmetic_v<V> || std::is_same_v<V, std::vector<double>>,
                  "a range applies to numbers and number arrays");
    return bind(std::move(name), member, PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX, min, max,
                std::move(unit), std::move(description));
  }
  /// A number the graph must give (no default), with an inclusive range and a unit.
  template <class C, class T>
  PluginSpec& required(std::string name, T C::*member, double min, double max, std::string unit,
                       std::string description) {
    static_assert(std::is_arithmetic_v<T>, "required() binds a number");
    return bind(std::move(name), member, PEL_PARAM_REQUIRED | PEL_PARAM_HAS_MIN | PEL_PARAM_HAS_MAX,
                min, max, std::move(unit), std::move(description));
  }
  /// A std::string (or std::optional<std::string>) member holding a file path; relative
  /// values are resolved against the YAML file that sets them. `required`: the graph must
  /// give it; otherwise a std::string member defaults to "" (none).
  template <class C, class T>
  PluginSpec& path(std::string name, T C::*member, bool required, std::string description) {
    return text_param(std::move(name), member, PEL_PARAM_PATH, required, std::move(description));
  }
  /// A std::string member holding a YAML subtree as text (lists, maps); empty or a
  /// std::optional member without a value when the graph does not set it.
  template <class C, class T>
  PluginSpec& yaml(std::string name, T C::*member, bool required, std::string description) {
    return text_param(std::move(name), member, PEL_PARAM_YAML, required, std::move(description));
  }
  /// An enumerated string: the member (an enum, or std::optional of one) takes the value
  /// paired with the string the graph gives; any other string is refused by the host
  /// (`pelorus validate`) and by the SDK, naming the allowed ones.
  template <class C, class E>
  PluginSpec& choice(
      std::string name, E C::*member,
      std::initializer_list<std::pair<const char*, typename sdk_detail::unwrap<E>::type>> values,
      std::string description) {
    using V = typename sdk_detail::unwrap<E>::type;
    std::vector<std::pair<std::string, V>> table;
    for (const auto& v : values) table.emplace_back(v.first, v.second);
    std::string def;
    if constexpr (!sdk_detail::is_optional<E>::value) {
      const V d = C{}.*member;
      for (const auto& v : table)
        if (v.second == d) def = quote(v.first);
      if (def.empty()) throw Error("choice '" + name + "': the default is not in the list");
    }
    std::vector<std::string> names;
    for (const auto& v : table) names.push_back(v.first);
    add_param(name, PEL_PARAM_STRING, def, 0, 0, 0, "", std::move(description));
    set_choices(names);
    bindings_.push_back(
        {sdk_detail::type_key<C>(), [name, member, table, names](const Node& n, void* c) {
           auto& dst = static_cast<C*>(c)->*member;
           auto text = read_text(n, name);
           if (!text) {
             if constexpr (sdk_detail::is_optional<E>::value) dst.reset();
             return;
           }
           for (const auto& v : table)
             if (v.first == *text) {
               dst = v.second;
               return;
             }
           throw_not_a_choice(name, *text, names);
         }});
    return *this;
  }
  /// An enumerated std::string member: one of `values`.
  template <class C>
  PluginSpec& choice(std::string name, std::string C::*member,
                     std::initializer_list<const char*> values, std::string description) {
    std::vector<std::string> names(values.begin(), values.end());
    const std::string d = C{}.*member;
    if (std::find(names.begin(), names.end(), d) == names.end())
      throw Error("choice '" + name + "': the default is not in the list");
    add_param(name, PEL_PARAM_STRING, quote(d), 0, 0, 0, "", std::move(description));
    set_choices(names);
    bindings_.push_back({sdk_detail::type_key<C>(), [name, member, names](const Node& n, void* c) {
                           auto text = read_text(n, name);
                           if (!text) return;
                           if (std::find(names.begin(), names.end(), *text) == names.end())
                             throw_not_a_choice(name, *text, names);
                           static_cast<C*>(c)->*member = *text;
                         }});
    return *this;
  }
  /// An enumerated string read with Node::param_string (no config struct).
  PluginSpec& param_choice(std::string name, std::string def,
                           std::initializer_list<const char*> values, std::string description) {
    add_param(std::move(name), PEL_PARAM_STRING, quote(def), 0, 0, 0, "", std::move(description));
    set_choices(std::vector<std::string>(values.begin(), values.end()));
    return *this;
  }

  /// Reads every parameter bound to members of C into `out` (used by Node::params<C>()).
  void read_bound(const Node& node, const void* key, void* out) const {
    for (const auto& b : bindings_)
      if (b.key == key) b.read(node, out);
  }
  /// The input handler of input `index` (set with input(handle, &Class::fn)), or null.
  const std::function<void(Node&, const void*)>* handler(uint32_t index) const {
    return index < handlers_.size() && handlers_[index] ? &handlers_[index] : nullptr;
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
  static uint32_t port_id(const std::string& name) { return sdk_detail::port_id(name.c_str()); }
  static int index_of(const std::vector<pel_port_descriptor_t>& ports, uint32_t id) {
    for (size_t i = 0; i < ports.size(); ++i)
      if (ports[i].id == id) return int(i);
    return -1;
  }

  struct Binding {
    const void* key;  // sdk_detail::type_key<C>()
    std::function<void(const Node&, void*)> read;
  };
  // Defined after Node (they call it).
  static std::optional<std::string> read_text(const Node& n, const std::string& name);
  static pel_param_value_t read_value(const Node& n, const std::string& name);
  [[noreturn]] static void throw_not_a_choice(const std::string& name, const std::string& value,
                                              const std::vector<std::string>& allowed) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw ConfigError("parameter '" + name + "' = '" + value + "' is not one of: " + list);
  }
  void set_choices(const std::vector<std::string>& names) {
    choices_->emplace_back();
    for (const auto& c : names) choices_->back().push_back(keep(c));
    params_.back().choices = choices_->back().data();
    params_.back().choice_count = static_cast<uint32_t>(names.size());
  }

  template <class V>
  static constexpr pel_param_type_t type_of() {
    if constexpr (std::is_same_v<V, bool>)
      return PEL_PARAM_BOOL;
    else if constexpr (std::is_integral_v<V>)
      return PEL_PARAM_INT;
    else if constexpr (std::is_floating_point_v<V>)
      return PEL_PARAM_DOUBLE;
    else if constexpr (std::is_same_v<V, std::string>)
      return PEL_PARAM_STRING;
    else {
      static_assert(std::is_same_v<V, std::vector<double>>,
                    "bound parameters are bool, integers, double, std::string or "
                    "std::vector<double> (or std::optional of one)");
      return PEL_PARAM_DOUBLE_ARRAY;
    }
  }
  template <class V>
  static std::string yaml_of(const V& v) {
    if constexpr (std::is_same_v<V, bool>)
      return v ? "true" : "false";
    else if constexpr (std::is_integral_v<V>)
      return std::to_string(v);
    else if constexpr (std::is_floating_point_v<V>)
      return num(double(v));
    else if constexpr (std::is_same_v<V, std::string>)
      return quote(v);
    else {
      std::string y = "[";
      for (size_t i = 0; i < v.size(); ++i) y += (i ? ", " : "") + num(v[i]);
      return y + "]";
    }
  }
  template <class V>
  static V from_value(const pel_param_value_t& v) {
    if constexpr (std::is_same_v<V, bool>)
      return v.i != 0;
    else if constexpr (std::is_integral_v<V>)
      return static_cast<V>(v.i);
    else if constexpr (std::is_floating_point_v<V>)
      return static_cast<V>(v.d);
    else if constexpr (std::is_same_v<V, std::string>)
      return v.s ? std::string(v.s) : std::string();
    else
      return std::vector<double>(v.array, v.array + v.array_count);
  }

  template <class C, class T>
  PluginSpec& bind(std::string name, T C::*member, uint32_t flags, double min, double max,
                   std::string unit, std::string description) {
    using V = typename sdk_detail::unwrap<T>::type;
    constexpr bool optional = sdk_detail::is_optional<T>::value;
    const bool required = (flags & PEL_PARAM_REQUIRED) != 0;
    std::string def;
    if constexpr (!optional) def = yaml_of<V>(C{}.*member);
    add_param(name, type_of<V>(), def, flags, min, max, std::move(unit), std::move(description),
              optional || required);
    const bool ranged = (flags & PEL_PARAM_HAS_MIN) != 0;
    bindings_.push_back({sdk_detail::type_key<C>(),
                         [name, member, ranged, required, min, max](const Node& n, void* c) {
                           const pel_param_value_t v = read_value(n, name);
                           auto& dst = static_cast<C*>(c)->*member;
                           if (!v.is_set) {
                             // The host refuses a graph without a required value; a host that does
                             // not (FakeHost) must not hand the struct's default over as if it were
                             // given.
                             if (required)
                               throw ConfigError("parameter '" + name + "' is required");
                             if constexpr (optional) dst.reset();
                             return;
                           }
                           V value = from_value<V>(v);
                           // The host checks ranges too; this is for hosts that hand over unchecked
                           // values (FakeHost in unit tests).
                           if constexpr (std::is_arithmetic_v<V> && !std::is_same_v<V, bool>)
                             if (ranged && (double(value) < min || double(value) > max))
                               throw ConfigError(
                                   "parameter '" + name + "' = " + num(double(value)) +
                                   " is out of range [" + num(min) + ", " + num(max) + "]");
                           dst = std::move(value);
                         }});
    return *this;
  }
  template <class C, class T>
  PluginSpec& text_param(std::string name, T C::*member, pel_param_type_t type, bool required,
                         std::string description) {
    constexpr bool optional = sdk_detail::is_optional<T>::value;
    static_assert(std::is_same_v<typename sdk_detail::unwrap<T>::type, std::string>,
                  "path and yaml parameters bind std::string members");
    // As param_path / param_yaml: an optional path defaults to "" unless it is std::optional.
    const std::string def = required || optional || type == PEL_PARAM_YAML ? "" : "\"\"";
    add_param(name, type, def, required ? PEL_PARAM_REQUIRED : 0, 0, 0, "", std::move(description),
              required);
    bindings_.push_back(
        {sdk_detail::type_key<C>(), [name, member, required](const Node& n, void* c) {
           auto text = read_text(n, name);
           auto& dst = static_cast<C*>(c)->*member;
           if (!text && required) throw ConfigError("parameter '" + name + "' is required");
           if (text)
             dst = *text;
           else if constexpr (optional)
             dst.reset();
           else
             dst.clear();
         }});
    return *this;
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
  std::vector<std::function<void(Node&, const void*)>> handlers_;  // by input index
  std::vector<Binding> bindings_;
  std::shared_ptr<std::deque<std::vector<const char*>>> choices_ =
      std::make_shared<std::deque<std::vector<const char*>>>();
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

  /// Publish on a declared output; the host copies before returning.
  template <class M>
  void publish(const Output<M>& port, const M& message) const {
    publish(output_index(port), message);
  }
  /// Non-zero if the declared input is connected in the graph.
  template <class M>
  bool input_connected(const Input<M>& port) const {
    return input_connected(input_index(port));
  }
  /// Every parameter bound to a member of C in spec() (PluginSpec::param/path/yaml/choice),
  /// read from the host into a C whose other members keep their initial values.
  template <class C>
  C params() const {
    C c{};
    if (!spec_) throw Error("params<C>(): the node was not created by the SDK's factory");
    spec_->read_bound(*this, sdk_detail::type_key<C>(), &c);
    return c;
  }
  /// The spec this instance was created from (null if it was constructed directly).
  const PluginSpec* plugin_spec() const { return spec_; }

  /// Publish on output `port` (index in spec order); the host copies before returning.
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
  template <class P>
  uint32_t index_in(const P& port, bool input) const {
    if (!spec_) throw Error("port handles need a node created by the SDK's factory");
    const int i = input ? spec_->input_index(port.id()) : spec_->output_index(port.id());
    if (i < 0)
      throw Error(std::string(input ? "input '" : "output '") + port.name +
                  "' is not declared in the spec of " + spec_->id());
    return uint32_t(i);
  }
  template <class M>
  uint32_t output_index(const Output<M>& p) const {
    return index_in(p, false);
  }
  template <class M>
  uint32_t input_index(const Input<M>& p) const {
    return index_in(p, true);
  }
  friend struct sdk_detail::NodeAccess;
  const pel_host_t* host_;
  const PluginSpec* spec_ = nullptr;
};

inline pel_param_value_t PluginSpec::read_value(const Node& n, const std::string& name) {
  return n.param(name);
}
inline std::optional<std::string> PluginSpec::read_text(const Node& n, const std::string& name) {
  const pel_param_value_t v = n.param(name);
  if (!v.is_set || !v.s) return std::nullopt;
  return std::string(v.s);
}

namespace sdk_detail {
struct NodeAccess {
  static void set_spec(Node& n, const PluginSpec* s) { n.spec_ = s; }
};
}  // namespace sdk_detail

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
  return guarded(s, [&](Node& n) {
    const auto* h = n.plugin_spec() ? n.plugin_spec()->handler(port) : nullptr;
    if (h)
      (*h)(n, msg);
    else
      n.on_input(port, msg);
  });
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
      NodeAccess::set_spec(*inst->node, &spec_of(r));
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

// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: a host for unit tests of a plugin, without the pelorus binary.
//
// FakeHost loads the built plugin module (.so) with dlopen and drives one
// instance through the C ABI with an in-process host table, so a test
// exercises exactly the artefact the real host loads (descriptor, parameter
// defaults, exception trampolines). Parameters are given as YAML scalar text
// (lists as "[1, 2, 3]"), published messages reach `on_publish` during the
// call (copy what you keep: spans are valid only then), log lines are kept.
//
//   pelorus::testing::FakeHost h(PLUGIN_SO, "org.example.echo");
//   h.set("gain", "2.0");
//   ASSERT_EQ(h.create_and_configure(), PEL_OK) << h.last_error();
//   h.on_publish = [&](uint32_t port, const void* msg) { ... };
//   h.activate();
//   h.input(0, &msg);
//
// Test-only: it throws std::runtime_error when the module cannot be loaded.
#pragma once

#include <dlfcn.h>
#include <pelorus/abi/pelorus.h>

#include <cstdlib>
#include <cstring>
#include <deque>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace pelorus::testing {

class FakeHost {
 public:
  using PublishFn = std::function<void(uint32_t port, const void* msg)>;

  FakeHost(const std::string& so_path, const std::string& plugin_id, std::string node_name = "node")
      : node_name_(std::move(node_name)) {
    lib_ = dlopen(so_path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
    auto* entry = static_cast<const pel_plugin_entry_t*>(dlsym(lib_, PEL_ENTRY_SYMBOL));
    if (!entry) throw std::runtime_error("no pel_plugin_entry in " + so_path);
    if (entry->init(so_path.c_str()) != PEL_OK) throw std::runtime_error("plugin init failed");
    factory_ = static_cast<const pel_plugin_factory_t*>(entry->get_factory(PEL_PLUGIN_FACTORY_ID));
    if (!factory_) throw std::runtime_error("no plugin factory in " + so_path);
    for (uint32_t i = 0; i < factory_->plugin_count(factory_); ++i) {
      const pel_plugin_descriptor_t* d = factory_->plugin_descriptor(factory_, i);
      if (std::strcmp(d->id, plugin_id.c_str()) == 0) desc_ = d;
    }
    if (!desc_) throw std::runtime_error("no plugin " + plugin_id + " in " + so_path);
    host_.struct_size = sizeof(host_);
    host_.abi_version = PEL_ABI_VERSION_INIT;
    host_.host_data = this;
    host_.node_name = node_name_.c_str();
    host_.log = [](const pel_host_t* h, pel_log_level_t lvl, const char* m) {
      self(h)->logs.push_back({lvl, m});
    };
    host_.now_ns = [](const pel_host_t* h) { return self(h)->now; };
    host_.publish = [](const pel_host_t* h, uint32_t port, const void* msg) {
      // As the real host: a port the descriptor does not have is the plugin's error.
      if (port >= self(h)->desc_->output_count || !msg) return PEL_ERR_INVALID_ARGUMENT;
      if (self(h)->on_publish) self(h)->on_publish(port, msg);
      return PEL_OK;
    };
    host_.get_param = [](const pel_host_t* h, const char* name, pel_param_value_t* out) {
      return self(h)->get_param(name, out);
    };
    host_.seed = [](const pel_host_t* h) { return self(h)->seed_value; };
    host_.request_stop = [](const pel_host_t* h, const char* reason) {
      self(h)->stop_reason = reason ? reason : "";
      self(h)->stop_requested = true;
    };
    host_.input_connected = [](const pel_host_t* h, uint32_t port) {
      const FakeHost* f = self(h);
      return (f->connected ? f->connected(port) : f->inputs_connected) ? 1 : 0;
    };
    host_.get_extension = [](const pel_host_t*, const char*) -> const void* { return nullptr; };
  }
  ~FakeHost() {
    if (inst_) inst_->destroy(inst_);
    // Not dlclose'd: registrations live in static storage of the module.
  }
  FakeHost(const FakeHost&) = delete;
  FakeHost& operator=(const FakeHost&) = delete;

  /// Graph value of a parameter, as YAML scalar text (or YAML text for yaml params).
  void set(const std::string& name, const std::string& value) { params_[name] = value; }

  /// create + configure; returns the configure status (error text in last_error()). A
  /// refused create is PEL_ERR_CONFIG with the factory's reason as last_error().
  pel_status_t create_and_configure() {
    char err[512] = {0};
    inst_ = factory_->create(factory_, desc_->id, &host_, err, sizeof err);
    if (!inst_) {
      create_error_ = err[0] ? err : "create refused without a reason";
      return PEL_ERR_CONFIG;
    }
    return inst_->configure(inst_);
  }
  pel_status_t activate() { return inst_->activate(inst_); }
  pel_status_t input(uint32_t port, const void* msg) { return inst_->on_input(inst_, port, msg); }
  pel_status_t step(int64_t t_ns) {
    now = t_ns;
    return inst_->step(inst_, t_ns);
  }
  pel_status_t deactivate() { return inst_->deactivate(inst_); }
  std::string last_error() const { return inst_ ? inst_->last_error(inst_) : create_error_; }
  /// The instance's optional interface `id` (e.g. PEL_EXT_TRANSPORT), or nullptr.
  const void* extension(const char* id) const {
    return inst_ ? inst_->get_extension(inst_, id) : nullptr;
  }
  /// destroy() now instead of in the destructor (e.g. to test what peers see).
  void destroy() {
    if (inst_) inst_->destroy(inst_);
    inst_ = nullptr;
  }
  const pel_plugin_descriptor_t* descriptor() const { return desc_; }

  struct LogLine {
    pel_log_level_t level;
    std::string text;
  };
  std::vector<LogLine> logs;
  PublishFn on_publish;
  int64_t now = 0;
  uint64_t seed_value = 42;
  bool stop_requested = false;
  std::string stop_reason;
  bool inputs_connected = true;                  // what input_connected() answers for every port...
  std::function<bool(uint32_t port)> connected;  // ...unless this answers per port

 private:
  static FakeHost* self(const pel_host_t* h) { return static_cast<FakeHost*>(h->host_data); }

  static std::string unquote(const std::string& s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') return s.substr(1, s.size() - 2);
    return s;
  }

  pel_status_t get_param(const char* name, pel_param_value_t* out) {
    const pel_param_descriptor_t* pd = nullptr;
    for (uint32_t i = 0; i < desc_->param_count; ++i)
      if (std::strcmp(pel_param_at(desc_->params, i)->name, name) == 0)
        pd = pel_param_at(desc_->params, i);
    if (!pd) return PEL_ERR_NOT_FOUND;
    if (out->struct_size < sizeof(pel_param_value_t)) return PEL_ERR_INVALID_ARGUMENT;
    *out = pel_param_value_t{};
    out->struct_size = sizeof(pel_param_value_t);
    out->type = pd->type;
    std::string text;
    auto it = params_.find(name);
    if (it != params_.end()) {
      text = it->second;
    } else if (pd->default_yaml) {
      text = pd->default_yaml;
    } else {
      out->is_set = 0;
      return PEL_OK;
    }
    out->is_set = 1;
    strings_.push_back(pd->type == PEL_PARAM_YAML ? text : unquote(text));
    const std::string& s = strings_.back();
    switch (pd->type) {
      case PEL_PARAM_BOOL:
        out->i = (s == "true") ? 1 : 0;
        break;
      case PEL_PARAM_INT:
        out->i = std::strtoll(s.c_str(), nullptr, 10);
        break;
      case PEL_PARAM_DOUBLE:
        out->d = std::strtod(s.c_str(), nullptr);
        break;
      case PEL_PARAM_DOUBLE_ARRAY: {
        // "[1, 2.5, 3]": numbers separated by commas or blanks.
        auto& a = arrays_.emplace_back();
        std::string t = s;
        for (char& c : t)
          if (c == '[' || c == ']' || c == ',') c = ' ';
        const char* p = t.c_str();
        char* end = nullptr;
        for (double v = std::strtod(p, &end); end != p; v = std::strtod(p, &end)) {
          a.push_back(v);
          p = end;
        }
        out->array = a.data();
        out->array_count = uint32_t(a.size());
        break;
      }
      default:
        out->s = s.c_str();
        break;
    }
    return PEL_OK;
  }

  void* lib_ = nullptr;
  const pel_plugin_factory_t* factory_ = nullptr;
  const pel_plugin_descriptor_t* desc_ = nullptr;
  const pel_plugin_t* inst_ = nullptr;
  pel_host_t host_{};
  std::string node_name_;
  std::string create_error_;
  std::map<std::string, std::string> params_;
  std::deque<std::string> strings_;
  std::deque<std::vector<double>> arrays_;
};

}  // namespace pelorus::testing

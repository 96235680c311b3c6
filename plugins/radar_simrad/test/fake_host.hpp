// A minimal in-test host: loads the real plugin module with dlopen and drives one instance
// through the C ABI (params, publish capture, log), so node tests exercise the shipped .so.
#pragma once

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <pelorus/abi/pelorus.h>

#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace radar_test {

struct Published {
  uint32_t port;
  std::vector<uint8_t> bytes;               // the message struct
  std::vector<std::vector<uint8_t>> spans;  // deep copies of its spans (by known schema)
};

class FakeHost {
 public:
  explicit FakeHost(const std::string& plugin_id) : id_(plugin_id) {
    const std::string so = std::string(PELORUS_PLUGIN_DIR) + "/pelorus_radar_simrad.so";
    lib_ = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
    auto* entry = static_cast<const pel_plugin_entry_t*>(dlsym(lib_, PEL_ENTRY_SYMBOL));
    if (!entry) throw std::runtime_error("no pel_plugin_entry");
    factory_ = static_cast<const pel_plugin_factory_t*>(entry->get_factory(PEL_PLUGIN_FACTORY_ID));
    for (uint32_t i = 0; i < factory_->plugin_count(factory_); ++i)
      if (std::strcmp(factory_->plugin_descriptor(factory_, i)->id, plugin_id.c_str()) == 0)
        desc_ = factory_->plugin_descriptor(factory_, i);
    if (!desc_) throw std::runtime_error("no plugin " + plugin_id);
    host_.struct_size = sizeof host_;
    host_.abi_version = PEL_ABI_VERSION_INIT;
    host_.host_data = this;
    host_.node_name = "test";
    host_.log = [](const pel_host_t* h, pel_log_level_t lv, const char* m) {
      self(h)->logs.push_back(std::to_string(int(lv)) + " " + m);
    };
    host_.now_ns = [](const pel_host_t* h) { return self(h)->now; };
    host_.publish = [](const pel_host_t* h, uint32_t port, const void* msg) {
      return self(h)->on_publish(port, msg);
    };
    host_.get_param = [](const pel_host_t* h, const char* name, pel_param_value_t* out) {
      return self(h)->get_param(name, out);
    };
    host_.seed = [](const pel_host_t*) -> uint64_t { return 1234; };
    host_.request_stop = [](const pel_host_t* h, const char* r) {
      self(h)->stop_requested = true;
      self(h)->stop_reason = r ? r : "";
    };
    host_.input_connected = [](const pel_host_t*, uint32_t) { return 1; };
  }
  ~FakeHost() {
    if (inst_) inst_->destroy(inst_);
    // The module stays loaded: its static registrations must outlive any late logging.
  }

  const pel_plugin_descriptor_t* descriptor() const { return desc_; }
  void set(const std::string& k, const std::string& v) { strings_[k] = v; }
  void set(const std::string& k, double v) { numbers_[k] = v; }

  pel_status_t create_and_configure() {
    char err[256] = {0};
    inst_ = factory_->create(factory_, id_.c_str(), &host_, err, sizeof err);
    if (!inst_) {
      last_error = err;
      return PEL_ERR_CONFIG;
    }
    return check(inst_->configure(inst_));
  }
  pel_status_t activate() { return check(inst_->activate(inst_)); }
  pel_status_t step(int64_t t) {
    now = t;
    return check(inst_->step(inst_, t));
  }
  pel_status_t input(uint32_t port, const void* msg) {
    return check(inst_->on_input(inst_, port, msg));
  }
  pel_status_t deactivate() { return check(inst_->deactivate(inst_)); }

  int64_t now = 0;
  std::vector<Published> published;
  std::vector<std::string> logs;
  bool stop_requested = false;
  std::string stop_reason, last_error;

 private:
  static FakeHost* self(const pel_host_t* h) { return static_cast<FakeHost*>(h->host_data); }
  pel_status_t check(pel_status_t s) {
    if (s != PEL_OK) last_error = inst_->last_error(inst_);
    return s;
  }
  pel_status_t get_param(const char* name, pel_param_value_t* out) {
    for (uint32_t i = 0; i < desc_->param_count; ++i) {
      const auto& pd = desc_->params[i];
      if (std::strcmp(pd.name, name) != 0) continue;
      *out = pel_param_value_t{};
      out->type = pd.type;
      const std::string k = name;
      std::string text;
      if (strings_.count(k))
        text = strings_[k];
      else if (numbers_.count(k))
        text = std::to_string(numbers_[k]);
      else if (pd.default_yaml)
        text = pd.default_yaml;
      else
        return PEL_OK;  // absent
      if (text.size() >= 2 && text.front() == '"') text = text.substr(1, text.size() - 2);
      keep_.push_back(std::make_unique<std::string>(text));
      out->is_set = 1;
      out->s = keep_.back()->c_str();
      out->d = std::atof(text.c_str());
      out->i = (text == "true") ? 1 : (text == "false") ? 0 : std::atoll(text.c_str());
      return PEL_OK;
    }
    return PEL_ERR_NOT_FOUND;
  }
  pel_status_t on_publish(uint32_t port, const void* msg);

  std::string id_;
  void* lib_ = nullptr;
  const pel_plugin_factory_t* factory_ = nullptr;
  const pel_plugin_descriptor_t* desc_ = nullptr;
  const pel_plugin_t* inst_ = nullptr;
  pel_host_t host_{};
  std::map<std::string, std::string> strings_;
  std::map<std::string, double> numbers_;
  std::vector<std::unique_ptr<std::string>> keep_;
};

inline void copy_span(const pel_span_t& s, std::vector<std::vector<uint8_t>>& out) {
  const auto* p = static_cast<const uint8_t*>(s.data);
  out.emplace_back(p, p + size_t(s.count) * s.stride);
}

inline pel_status_t FakeHost::on_publish(uint32_t port, const void* msg) {
  if (port >= desc_->output_count) return PEL_ERR_INVALID_ARGUMENT;
  const uint32_t size = *static_cast<const uint32_t*>(msg);
  Published p;
  p.port = port;
  p.bytes.assign(static_cast<const uint8_t*>(msg), static_cast<const uint8_t*>(msg) + size);
  const std::string schema = desc_->outputs[port].schema;
  if (schema == PEL_SCHEMA_RADAR_SPOKES) {
    auto* m = static_cast<const pel_radar_spokes_t*>(msg);
    copy_span(m->spokes, p.spans);
    copy_span(m->samples, p.spans);
  } else if (schema == PEL_SCHEMA_RADAR_PLOTS) {
    copy_span(static_cast<const pel_radar_plots_t*>(msg)->plots, p.spans);
  }
  published.push_back(std::move(p));
  return PEL_OK;
}

}  // namespace radar_test

// A minimal in-test host: loads pelorus_nmea.so with dlopen, resolves
// parameters from a map (falling back to the descriptor defaults) and records
// everything the node publishes, deep-copied like the real host does.
#pragma once

#include <dlfcn.h>
#include <pelorus/abi/pelorus.h>

#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace nmea_test {

struct Published {
  std::vector<pel_nav_state_t> nav;
  std::vector<std::vector<pel_ais_target_t>> ais;
  std::vector<std::vector<pel_track_t>> tracks;
};

class Library {
 public:
  explicit Library(const std::string& path) {
    h_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h_) throw std::runtime_error(std::string("dlopen: ") + dlerror());
    auto* e = static_cast<const pel_plugin_entry_t*>(dlsym(h_, PEL_ENTRY_SYMBOL));
    if (!e) throw std::runtime_error("no pel_plugin_entry");
    if (e->init(nullptr) != PEL_OK) throw std::runtime_error("init refused");
    factory_ = static_cast<const pel_plugin_factory_t*>(e->get_factory(PEL_PLUGIN_FACTORY_ID));
  }
  ~Library() {
    if (h_) dlclose(h_);
  }
  const pel_plugin_factory_t* factory() const { return factory_; }
  const pel_plugin_descriptor_t* descriptor(const std::string& id) const {
    for (uint32_t i = 0; i < factory_->plugin_count(factory_); ++i) {
      auto* d = factory_->plugin_descriptor(factory_, i);
      if (id == d->id) return d;
    }
    return nullptr;
  }

 private:
  void* h_ = nullptr;
  const pel_plugin_factory_t* factory_ = nullptr;
};

class Node {
 public:
  Node(const Library& lib, const std::string& id, std::map<std::string, std::string> params,
       std::vector<int> connected_inputs = {})
      : params_(std::move(params)), connected_(std::move(connected_inputs)) {
    desc_ = lib.descriptor(id);
    if (!desc_) throw std::runtime_error("no plugin " + id);
    host_.struct_size = sizeof host_;
    host_.host_data = this;
    host_.node_name = "test_node";
    host_.log = [](const pel_host_t* h, pel_log_level_t lvl, const char* m) {
      self(h)->logs.push_back(std::to_string(int(lvl)) + " " + m);
    };
    host_.now_ns = [](const pel_host_t* h) { return self(h)->now; };
    host_.publish = [](const pel_host_t* h, uint32_t port, const void* msg) {
      return self(h)->on_publish(port, msg);
    };
    host_.get_param = [](const pel_host_t* h, const char* name, pel_param_value_t* out) {
      return self(h)->get_param(name, out);
    };
    host_.seed = [](const pel_host_t*) -> uint64_t { return 1; };
    host_.request_stop = [](const pel_host_t* h, const char* reason) {
      self(h)->stop_reason = reason ? reason : "";
      self(h)->stopped = true;
    };
    host_.input_connected = [](const pel_host_t* h, uint32_t port) -> int {
      for (int p : self(h)->connected_)
        if (p == static_cast<int>(port)) return 1;
      return 0;
    };
    char err[256] = {0};
    inst_ = lib.factory()->create(lib.factory(), id.c_str(), &host_, err, sizeof err);
    if (!inst_) throw std::runtime_error(std::string("create: ") + err);
  }
  ~Node() {
    if (inst_) inst_->destroy(inst_);
  }
  pel_status_t configure() { return inst_->configure(inst_); }
  pel_status_t activate() { return inst_->activate(inst_); }
  pel_status_t step(int64_t t) {
    now = t;
    return inst_->step(inst_, t);
  }
  pel_status_t input(uint32_t port, const void* m) { return inst_->on_input(inst_, port, m); }
  pel_status_t deactivate() { return inst_->deactivate(inst_); }
  std::string error() const { return inst_->last_error(inst_); }

  Published out;
  std::vector<std::string> logs;
  bool stopped = false;
  std::string stop_reason;
  int64_t now = 0;

 private:
  static Node* self(const pel_host_t* h) { return static_cast<Node*>(h->host_data); }

  pel_status_t on_publish(uint32_t port, const void* msg) {
    if (port >= desc_->output_count) return PEL_ERR_INVALID_ARGUMENT;
    std::string schema = desc_->outputs[port].schema;
    if (schema == PEL_SCHEMA_NAV_STATE) {
      out.nav.push_back(*static_cast<const pel_nav_state_t*>(msg));
    } else if (schema == PEL_SCHEMA_AIS_TARGETS) {
      auto* m = static_cast<const pel_ais_targets_t*>(msg);
      std::vector<pel_ais_target_t> v;
      for (uint32_t i = 0; i < m->targets.count; ++i)
        v.push_back(*reinterpret_cast<const pel_ais_target_t*>(
            static_cast<const char*>(m->targets.data) + size_t(i) * m->targets.stride));
      out.ais.push_back(v);
    } else if (schema == PEL_SCHEMA_TRACKS) {
      auto* m = static_cast<const pel_tracks_t*>(msg);
      std::vector<pel_track_t> v;
      for (uint32_t i = 0; i < m->tracks.count; ++i)
        v.push_back(*reinterpret_cast<const pel_track_t*>(static_cast<const char*>(m->tracks.data) +
                                                          size_t(i) * m->tracks.stride));
      out.tracks.push_back(v);
    }
    return PEL_OK;
  }

  pel_status_t get_param(const char* name, pel_param_value_t* v) {
    const pel_param_descriptor_t* d = nullptr;
    for (uint32_t i = 0; i < desc_->param_count; ++i)
      if (std::strcmp(desc_->params[i].name, name) == 0) d = &desc_->params[i];
    if (!d) return PEL_ERR_NOT_FOUND;
    std::memset(v, 0, sizeof *v);
    v->type = d->type;
    std::string text;
    auto it = params_.find(name);
    if (it != params_.end()) {
      text = it->second;
    } else if (d->default_yaml) {
      text = d->default_yaml;
      if (text.size() >= 2 && text.front() == '"') text = text.substr(1, text.size() - 2);
    } else {
      return PEL_OK;  // absent
    }
    v->is_set = 1;
    switch (d->type) {
      case PEL_PARAM_BOOL:
        v->i = text == "true" ? 1 : 0;
        break;
      case PEL_PARAM_INT:
        v->i = std::strtoll(text.c_str(), nullptr, 10);
        break;
      case PEL_PARAM_DOUBLE:
        v->d = std::strtod(text.c_str(), nullptr);
        break;
      default:
        strings_.push_back(text);
        v->s = strings_.back().c_str();
        break;
    }
    return PEL_OK;
  }

  const pel_plugin_descriptor_t* desc_ = nullptr;
  pel_host_t host_{};
  const pel_plugin_t* inst_ = nullptr;
  std::map<std::string, std::string> params_;
  std::vector<int> connected_;
  std::deque<std::string> strings_;
};

}  // namespace nmea_test

#include "loader.hpp"

#include <pelorus/abi/version.h>

#include <algorithm>
#include <filesystem>

namespace pelorus::host {

namespace fs = std::filesystem;

std::string kind_name(uint32_t kind) {
  switch (kind) {
    case PEL_KIND_HARDWARE_DRIVER:
      return "hardware-driver";
    case PEL_KIND_SENSOR_PROCESSING:
      return "sensor-processing";
    case PEL_KIND_TRACKER:
      return "tracker";
    case PEL_KIND_OBSTACLE_MANAGER:
      return "obstacle-manager";
    case PEL_KIND_COLLISION_AVOIDANCE:
      return "collision-avoidance";
    case PEL_KIND_GUIDANCE:
      return "guidance";
    case PEL_KIND_CONTROLLER:
      return "controller";
    case PEL_KIND_SIMULATOR:
      return "simulator";
    case PEL_KIND_EVALUATION:
      return "evaluation";
    case PEL_KIND_TRANSPORT:
      return "transport";
    default:
      return "other";
  }
}

PluginRegistry::~PluginRegistry() {
  for (auto it = libs_.rbegin(); it != libs_.rend(); ++it) {
    if ((*it)->initialised && (*it)->entry->deinit) (*it)->entry->deinit();
  }
}

void PluginRegistry::scan(const std::vector<std::string>& dirs) {
  for (const auto& d : dirs) {
    std::error_code ec;
    if (d.empty() || !fs::is_directory(d, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // deterministic order
    for (const auto& f : files) load_file(fs::absolute(f).lexically_normal().string());
  }
}

bool PluginRegistry::load_file(const std::string& path) {
  for (const auto& l : libs_)
    if (l->path == path) return true;
  auto lib = std::make_unique<LoadedLibrary>();
  lib->path = path;
  std::error_code ec;
  lib->lib.load(path, boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now, ec);
  if (ec) {
    errors_.push_back({path, "cannot load library: " + ec.message()});
    return false;
  }
  if (!lib->lib.has(PEL_ENTRY_SYMBOL)) {
    errors_.push_back({path, "not a Pelorus plugin (no '" PEL_ENTRY_SYMBOL "' symbol)"});
    return false;
  }
  lib->entry = &lib->lib.get<const pel_plugin_entry_t>(PEL_ENTRY_SYMBOL);
  const auto* e = lib->entry;
  // Every field of the 0.x entry is used; a smaller struct cannot be one.
  if (e->struct_size < sizeof(pel_plugin_entry_t)) {
    errors_.push_back({path, "entry struct has " + std::to_string(e->struct_size) +
                                 " bytes, expected at least " +
                                 std::to_string(sizeof(pel_plugin_entry_t))});
    return false;
  }
  pel_version_t host_v = PEL_ABI_VERSION_INIT;
  if (!pel_abi_compatible(host_v, e->abi_version)) {
    errors_.push_back({path, "plugin ABI " + std::to_string(e->abi_version.major) + "." +
                                 std::to_string(e->abi_version.minor) +
                                 " is incompatible with host ABI " + std::to_string(host_v.major) +
                                 "." + std::to_string(host_v.minor) +
                                 " (majors must match and the plugin minor must not be newer)"});
    return false;
  }
  if (e->init && e->init() != PEL_OK) {
    errors_.push_back({path, "library init() failed"});
    return false;
  }
  lib->initialised = true;
  lib->factory = e->get_factory ? e->get_factory() : nullptr;
  if (!lib->factory || lib->factory->struct_size < sizeof(pel_plugin_factory_t)) {
    errors_.push_back({path, "library returned no usable factory"});
    return false;
  }
  LoadedLibrary* raw = lib.get();
  libs_.push_back(std::move(lib));
  const auto* f = raw->factory;
  uint32_t n = f->plugin_count ? f->plugin_count() : 0;
  for (uint32_t i = 0; i < n; ++i) {
    const auto* d = f->plugin_descriptor(i);
    if (!d || !d->id) {
      warnings_.push_back(path + ": descriptor " + std::to_string(i) + " is null");
      continue;
    }
    auto [it, inserted] = plugins_.emplace(d->id, PluginInfo{d, raw});
    if (!inserted)
      warnings_.push_back(path + ": plugin id '" + d->id + "' already provided by " +
                          it->second.library->path + " (ignored)");
  }
  uint32_t nc = f->command_count ? f->command_count() : 0;
  for (uint32_t i = 0; i < nc; ++i) {
    const auto* c = f->command_descriptor(i);
    if (!c || !c->name || !c->run) continue;
    auto [it, inserted] = commands_.emplace(c->name, CommandInfo{c, raw});
    if (!inserted)
      warnings_.push_back(path + ": command '" + c->name + "' already provided by " +
                          it->second.library->path + " (ignored)");
  }
  return true;
}

const PluginInfo* PluginRegistry::find(const std::string& id) const {
  auto it = plugins_.find(id);
  return it == plugins_.end() ? nullptr : &it->second;
}

const CommandInfo* PluginRegistry::find_command(const std::string& name) const {
  auto it = commands_.find(name);
  return it == commands_.end() ? nullptr : &it->second;
}

}  // namespace pelorus::host

#include "loader.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <pelorus/abi/version.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstddef>
#include <cstring>
#include <deque>
#include <filesystem>

#include "schema.hpp"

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

namespace {

// The library being mapped or initialised, for the fault handler.
std::atomic<const char*> g_loading{nullptr};

void say(const char* s) {
  ssize_t r = ::write(STDERR_FILENO, s, std::strlen(s));
  (void)r;
}

void on_fault(int sig) {
  if (const char* lib = g_loading.load()) {
    say("error: plugin library ");
    say(lib);
    say(": crashed while loading (");
    say(sig == SIGBUS ? "SIGBUS" : sig == SIGILL ? "SIGILL" : sig == SIGFPE ? "SIGFPE" : "SIGSEGV");
    say("); the file is damaged or not built for this host\n");
    _exit(3);  // kExitPluginLoad
  }
  signal(sig, SIG_DFL);
  raise(sig);
}

// Catches faults only while a library is being loaded; the previous handlers come back after.
struct LoadGuard {
  struct sigaction old[4];
  static constexpr int kSigs[4] = {SIGSEGV, SIGBUS, SIGILL, SIGFPE};
  explicit LoadGuard(const std::string& path) {
    g_loading.store(path.c_str());
    struct sigaction sa {};
    sa.sa_handler = on_fault;
    sigemptyset(&sa.sa_mask);
    for (int i = 0; i < 4; ++i) sigaction(kSigs[i], &sa, &old[i]);
  }
  ~LoadGuard() {
    for (int i = 0; i < 4; ++i) sigaction(kSigs[i], &old[i], nullptr);
    g_loading.store(nullptr);
  }
};

#if defined(__x86_64__)
constexpr uint16_t kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr uint16_t kMachine = EM_AARCH64;
#else
constexpr uint16_t kMachine = EM_NONE;  // not checked
#endif

}  // namespace

std::string check_elf_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
  struct stat st {};
  std::string why;
  Elf64_Ehdr eh{};
  auto read_at = [&](void* buf, size_t n, uint64_t off) {
    return ::pread(fd, buf, n, off_t(off)) == ssize_t(n);
  };
  auto fmt = [](uint64_t v) { return std::to_string(v); };
  if (::fstat(fd, &st) != 0) {
    why = std::string("cannot stat: ") + std::strerror(errno);
  } else if (!read_at(&eh, sizeof eh, 0) || std::memcmp(eh.e_ident, ELFMAG, SELFMAG) != 0) {
    why = "not an ELF file (bad magic)";
  } else if (eh.e_ident[EI_CLASS] != ELFCLASS64 || eh.e_ident[EI_DATA] != ELFDATA2LSB) {
    why = "not a 64-bit little-endian ELF file";
  } else if (eh.e_type != ET_DYN) {
    why = "not a shared object (ELF type " + fmt(eh.e_type) + ")";
  } else if (kMachine != EM_NONE && eh.e_machine != kMachine) {
    why = "built for another machine (ELF machine " + fmt(eh.e_machine) + ")";
  } else if (eh.e_phentsize != sizeof(Elf64_Phdr) || eh.e_phnum == 0 ||
             eh.e_phoff + uint64_t(eh.e_phnum) * sizeof(Elf64_Phdr) > uint64_t(st.st_size)) {
    why = "program headers outside the file (truncated?)";
  } else if (eh.e_shoff != 0 &&
             eh.e_shoff + uint64_t(eh.e_shnum) * eh.e_shentsize > uint64_t(st.st_size)) {
    why = "section headers end at byte " + fmt(eh.e_shoff + uint64_t(eh.e_shnum) * eh.e_shentsize) +
          " but the file has " + fmt(uint64_t(st.st_size)) + " bytes (truncated)";
  } else {
    for (uint16_t i = 0; i < eh.e_phnum && why.empty(); ++i) {
      Elf64_Phdr ph{};
      if (!read_at(&ph, sizeof ph, eh.e_phoff + uint64_t(i) * sizeof ph)) {
        why = "cannot read program header " + fmt(i);
      } else if ((ph.p_type == PT_LOAD || ph.p_type == PT_DYNAMIC) &&
                 (ph.p_offset > uint64_t(st.st_size) ||
                  ph.p_filesz > uint64_t(st.st_size) - ph.p_offset)) {
        why = "segment " + fmt(i) + " ends at byte " + fmt(ph.p_offset + ph.p_filesz) +
              " but the file has " + fmt(uint64_t(st.st_size)) + " bytes (truncated)";
      } else if (ph.p_type == PT_LOAD && ph.p_filesz > ph.p_memsz) {
        why = "segment " + fmt(i) + " is larger in the file than in memory (damaged header)";
      }
    }
  }
  ::close(fd);
  return why;
}

PluginRegistry::~PluginRegistry() {
  for (auto it = libs_.rbegin(); it != libs_.rend(); ++it) {
    if ((*it)->initialised && (*it)->entry->deinit) (*it)->entry->deinit();
  }
}

void PluginRegistry::scan(const std::vector<std::string>& dirs,
                          const std::function<bool(const PluginRegistry&)>& enough) {
  if (enough && enough(*this)) return;
  for (const auto& d : dirs) {
    std::error_code ec;
    if (d.empty() || !fs::is_directory(d, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());  // deterministic order
    for (const auto& f : files) {
      load_file(fs::absolute(f, ec).lexically_normal().string());
      if (enough && enough(*this)) return;
    }
  }
}

bool PluginRegistry::load_file(const std::string& path) {
  for (const auto& l : libs_)
    if (l->path == path) return true;
  auto lib = std::make_unique<LoadedLibrary>();
  lib->path = path;
  if (std::string why = check_elf_file(path); !why.empty()) {
    errors_.push_back({path, "refused before loading: " + why});
    return false;
  }
  LoadGuard guard(lib->path);     // until init() and the factory have run
  boost::dll::fs::error_code ec;  // std::error_code where BOOST_DLL_USE_STD_FS is set
  lib->lib.load(path, boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now, ec);
  if (ec) {
    // Boost.DLL turns every dlopen failure into one error code ("Bad file
    // descriptor"); the loader's reason (missing dependency, undefined symbol,
    // wrong class) is what a user needs, so ask the loader again: a failed
    // dlopen maps nothing and has no side effect.
    dlerror();
    void* again = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    const char* why = again ? nullptr : dlerror();
    std::string reason = why ? std::string(why) : ec.message();
    if (again) dlclose(again);
    errors_.push_back({path, "cannot load library: " + reason});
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
  if (e->init && e->init(path.c_str()) != PEL_OK) {
    errors_.push_back({path, "library init() failed"});
    return false;
  }
  lib->initialised = true;
  if (e->get_factory) {
    lib->factory = static_cast<const pel_plugin_factory_t*>(e->get_factory(PEL_PLUGIN_FACTORY_ID));
    lib->command_factory =
        static_cast<const pel_command_factory_t*>(e->get_factory(PEL_COMMAND_FACTORY_ID));
    lib->schema_factory =
        static_cast<const pel_schema_factory_t*>(e->get_factory(PEL_SCHEMA_FACTORY_ID));
  }
  if (lib->factory && lib->factory->struct_size < sizeof(pel_plugin_factory_t)) {
    errors_.push_back({path, "its plugin factory table is too small (" +
                                 std::to_string(lib->factory->struct_size) + " bytes)"});
    return false;
  }
  if (lib->command_factory && lib->command_factory->struct_size < sizeof(pel_command_factory_t)) {
    errors_.push_back({path, "its command factory table is too small (" +
                                 std::to_string(lib->command_factory->struct_size) + " bytes)"});
    return false;
  }
  if (lib->schema_factory && lib->schema_factory->struct_size < sizeof(pel_schema_factory_t)) {
    errors_.push_back({path, "its schema factory table is too small (" +
                                 std::to_string(lib->schema_factory->struct_size) + " bytes)"});
    return false;
  }
  // Before any plugin of the library is indexed: a port may use a type it declares.
  if (std::string why = register_schemas(*lib); !why.empty()) {
    errors_.push_back({path, why});
    return false;
  }
  if (!lib->factory && !lib->command_factory) {
    errors_.push_back({path, "library has neither a " PEL_PLUGIN_FACTORY_ID
                             " nor a " PEL_COMMAND_FACTORY_ID " factory"});
    return false;
  }
  LoadedLibrary* raw = lib.get();
  libs_.push_back(std::move(lib));
  index_plugins(*raw);
  index_commands(*raw);
  return true;
}

namespace {

// A descriptor array read with its stride. Empty with `why` set if it is unusable.
template <class T, class At>
std::vector<T> read_array(const T* first, uint32_t count, At at, const char* what,
                          std::string& why) {
  std::vector<T> out;
  if (count == 0) return out;
  // The fields the host reads unconditionally (name, schema, ...) must be there.
  if (!first || first->struct_size < offsetof(T, flags) + sizeof(uint32_t)) {
    why = std::string(what) + " descriptors are missing or smaller than the 1.0 layout";
    return out;
  }
  for (uint32_t i = 0; i < count; ++i) out.push_back(grown_copy(at(first, i)));
  return out;
}

}  // namespace

void PluginRegistry::index_plugins(LoadedLibrary& lib) {
  const auto* f = lib.factory;
  if (!f) return;
  uint32_t n = f->plugin_count ? f->plugin_count(f) : 0;
  for (uint32_t i = 0; i < n; ++i) {
    const auto* d = f->plugin_descriptor(f, i);
    if (!d || !d->id) {
      warnings_.push_back(lib.path + ": descriptor " + std::to_string(i) + " is null");
      continue;
    }
    HostDescriptor h;
    h.desc = grown_copy(d);
    std::string why;
    h.inputs = read_array(d->inputs, d->input_count, pel_port_at, "input", why);
    h.outputs = read_array(d->outputs, d->output_count, pel_port_at, "output", why);
    h.params = read_array(d->params, d->param_count, pel_param_at, "parameter", why);
    for (const auto* ports : {&h.inputs, &h.outputs})
      for (size_t a = 0; a < ports->size(); ++a)
        for (size_t b = a + 1; b < ports->size(); ++b)
          if ((*ports)[a].id == (*ports)[b].id)
            why = std::string("ports '") + (*ports)[a].name + "' and '" + (*ports)[b].name +
                  "' have the same stable id " + std::to_string((*ports)[a].id);
    for (const auto& pd : h.params) {
      if (pd.choice_count == 0) continue;
      bool ok = pd.type == PEL_PARAM_STRING && pd.choices;
      for (uint32_t c = 0; ok && c < pd.choice_count; ++c) ok = pd.choices[c] != nullptr;
      if (!ok)
        why = std::string("parameter '") + (pd.name ? pd.name : "?") +
              "': " + std::to_string(pd.choice_count) + " choices declared but " +
              (pd.type == PEL_PARAM_STRING ? "not all given" : "the type is not string");
    }
    if (!why.empty()) {
      errors_.push_back({lib.path, "plugin '" + std::string(d->id) + "': " + why});
      continue;
    }
    // Strings a plugin of an older layout did not have read as empty, not NULL.
    for (auto* ports : {&h.inputs, &h.outputs})
      for (auto& pd : *ports)
        if (!pd.description) pd.description = "";
    for (auto& pd : h.params) {
      if (!pd.unit) pd.unit = "";
      if (!pd.description) pd.description = "";
    }
    HostDescriptor& kept = lib.descriptors.emplace_back(std::move(h));
    kept.desc.inputs = kept.inputs.empty() ? nullptr : kept.inputs.data();
    kept.desc.outputs = kept.outputs.empty() ? nullptr : kept.outputs.data();
    kept.desc.params = kept.params.empty() ? nullptr : kept.params.data();
    auto [it, inserted] = plugins_.emplace(d->id, PluginInfo{&kept.desc, &lib});
    if (!inserted)
      warnings_.push_back(lib.path + ": plugin id '" + d->id + "' already provided by " +
                          it->second.library->path + " (ignored)");
  }
}

// Every descriptor is read and checked before any is registered, so that a
// library with one bad message type adds none.
std::string PluginRegistry::register_schemas(LoadedLibrary& lib) {
  const auto* f = lib.schema_factory;
  if (!f) return {};
  auto plugins_of = [&] {
    std::string ids;
    const auto* pf = lib.factory;
    uint32_t n = pf && pf->plugin_count ? pf->plugin_count(pf) : 0;
    for (uint32_t i = 0; i < n; ++i)
      if (const auto* d = pf->plugin_descriptor(pf, i); d && d->id)
        ids += std::string(ids.empty() ? "" : ", ") + "'" + d->id + "'";
    return ids.empty() ? std::string("a library without plugins") : "plugin " + ids;
  };
  uint32_t n = f->schema_count ? f->schema_count(f) : 0;
  if (n > 4096) return plugins_of() + ": declares " + std::to_string(n) + " message schemas";
  std::vector<Schema> mine;
  for (uint32_t i = 0; i < n; ++i) {
    Schema s;
    std::string why = f->schema_descriptor
                          ? schema_from_descriptor(f->schema_descriptor(f, i), s)
                          : std::string("the schema factory has no schema_descriptor function");
    if (why.empty()) why = can_register(s);
    bool again = false;  // e.g. one copy of a static inline descriptor per translation unit
    for (const auto& m : mine)
      if (why.empty() && m.name == s.name) {
        again = true;
        if (!same_layout(m, s))
          why = "schema '" + s.name + "' is declared twice with different layouts";
      }
    if (!why.empty()) return plugins_of() + ": message schema " + std::to_string(i) + ": " + why;
    s.origin = lib.path;
    if (!again) mine.push_back(std::move(s));
  }
  for (auto& s : mine) {
    lib.schemas.push_back(s.name + "/" + std::to_string(s.version));
    register_schema(std::move(s));
  }
  return {};
}

void PluginRegistry::index_commands(LoadedLibrary& lib) {
  const auto* f = lib.command_factory;
  if (!f) return;
  uint32_t nc = f->command_count ? f->command_count(f) : 0;
  for (uint32_t i = 0; i < nc; ++i) {
    const auto* c = f->command_descriptor(f, i);
    if (!c || c->struct_size < offsetof(pel_command_descriptor_t, run) + sizeof c->run ||
        !c->name || !c->run)
      continue;
    const pel_command_descriptor_t* kept = &lib.command_descriptors.emplace_back(grown_copy(c));
    auto [it, inserted] = commands_.emplace(c->name, CommandInfo{kept, &lib});
    if (!inserted)
      warnings_.push_back(lib.path + ": command '" + c->name + "' already provided by " +
                          it->second.library->path + " (ignored)");
  }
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

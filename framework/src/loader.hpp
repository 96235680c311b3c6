// Finds plugin libraries on the plugin path, loads them with Boost.DLL, checks
// their ABI version and indexes the plugins and commands they provide.
//
// A damaged library must not take the host down: before dlopen each file's
// ELF header and program headers are checked against the file (class, byte
// order, machine, type, every segment inside the file), so a truncated or
// overwritten .so is refused naming the file and what is wrong; the dynamic
// loader's own reason is kept (Boost.DLL reports only an error code); and a fault while a library's
// constructors or init() run ends the process with exit 3 naming the library, not a core dump.
// Commands load only as many libraries (in path order) as they need.
//
// Libraries are never unloaded while the registry lives: instances, descriptor
// strings and function pointers all point into them (see Boost.DLL#68 and
// MOOS's experience with dlclose during a run).
#pragma once

#include <pelorus/abi/plugin.h>
#include <pelorus/abi/schema.h>

#include <boost/dll/shared_library.hpp>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pelorus::host {

// A plugin's descriptor as the host reads it: copied out of the library into
// the host's own layout (fields beyond the plugin's struct_size take their
// defaults), so that the rest of the host indexes plain arrays whatever
// minor the plugin was built with. Strings still point into the library.
struct HostDescriptor {
  pel_plugin_descriptor_t desc{};
  std::vector<pel_port_descriptor_t> inputs, outputs;
  std::vector<pel_param_descriptor_t> params;
};

struct LoadedLibrary {
  std::string path;
  boost::dll::shared_library lib;  // never unloaded while the registry lives (see above)
  const pel_plugin_entry_t* entry = nullptr;
  const pel_plugin_factory_t* factory = nullptr;           // PEL_PLUGIN_FACTORY_ID, may be null
  const pel_command_factory_t* command_factory = nullptr;  // PEL_COMMAND_FACTORY_ID, may be null
  const pel_schema_factory_t* schema_factory = nullptr;    // PEL_SCHEMA_FACTORY_ID, may be null
  std::vector<std::string> schemas;  // "name/version" of the message types it declares
  std::deque<HostDescriptor> descriptors;
  std::deque<pel_command_descriptor_t> command_descriptors;
  bool initialised = false;
};

struct PluginInfo {
  const pel_plugin_descriptor_t* desc;
  LoadedLibrary* library;
};

struct CommandInfo {
  const pel_command_descriptor_t* desc;
  LoadedLibrary* library;
};

struct LoadError {
  std::string path;
  std::string reason;
};

class PluginRegistry {
 public:
  ~PluginRegistry();
  /// Scans each directory (non-recursive) for *.so files, in order; the first
  /// library to provide an id wins, later duplicates are reported. With
  /// `enough`, scanning stops as soon as it returns true (checked after each
  /// library): a command then loads only the libraries it needs.
  void scan(const std::vector<std::string>& dirs,
            const std::function<bool(const PluginRegistry&)>& enough = {});
  /// Loads one library file explicitly.
  bool load_file(const std::string& path);

  const PluginInfo* find(const std::string& id) const;
  const CommandInfo* find_command(const std::string& name) const;
  const std::map<std::string, PluginInfo>& plugins() const { return plugins_; }
  const std::map<std::string, CommandInfo>& commands() const { return commands_; }
  const std::vector<LoadError>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void index_plugins(LoadedLibrary& lib);
  std::string register_schemas(LoadedLibrary& lib);
  void index_commands(LoadedLibrary& lib);

  std::vector<std::unique_ptr<LoadedLibrary>> libs_;
  std::map<std::string, PluginInfo> plugins_;
  std::map<std::string, CommandInfo> commands_;
  std::vector<LoadError> errors_;
  std::vector<std::string> warnings_;
};

std::string kind_name(uint32_t kind);

/// Checks that `path` is a whole ELF shared object for this machine before it
/// is mapped. Returns an empty string if it is, else the reason.
std::string check_elf_file(const std::string& path);

}  // namespace pelorus::host

// What `pelorus plugins` prints about the libraries on the plugin path: their
// descriptors as JSON (for tools and tests) and, per library, the YAML manifest
// that is checked in beside each plugin's sources. The manifest is generated from
// the compiled descriptors (never typed by hand), so it cannot drift from what the
// host actually loads; a CTest check per plugin fails when a committed manifest is
// stale. The host itself never reads manifests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "loader.hpp"

namespace pelorus::host {

/// Every plugin, command and load error of the registry, with every descriptor
/// field (ports with ids and descriptions, parameters with default, range, unit).
nlohmann::ordered_json registry_json(const PluginRegistry& reg);

/// The manifest of the library at `library_path` (as loaded into `reg`): YAML
/// text starting with a "generated" comment. Empty if no library of `reg` has
/// that path.
std::string library_manifest_yaml(const PluginRegistry& reg, const std::string& library_path);

/// The parameter type's name as configs and manifests spell it ("double[]", ...).
std::string param_type_name(uint32_t type);

}  // namespace pelorus::host

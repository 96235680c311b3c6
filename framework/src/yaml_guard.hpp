// Bounded, strict YAML loading for the host's own files (graphs, --set values).
//
// yaml-cpp accepts anchors and aliases whose expansion is exponential in the
// file size ("billion laughs"), complex mapping keys and duplicate keys (the
// first wins silently). Everything downstream walks the expanded tree, so a
// 443-byte file could hang validation. This pre-pass reads the event stream
// once, in time linear in the file, and refuses before anything is built:
//  * a document whose expanded size exceeds a node budget;
//  * a mapping key that is not a scalar (`? [a, b] : 1`);
//  * a key repeated in one mapping.
// Each refusal names file:line:column.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pelorus::host {

/// Nodes a document may expand to (aliases counted with their full size).
inline constexpr uint64_t kYamlMaxExpandedNodes = 1'000'000;
/// Bytes a graph file may have (graphs are small; this bounds memory, not design).
inline constexpr uint64_t kYamlMaxFileBytes = 16u << 20;

/// How load_yaml_checked ended: a syntax error is text that is not YAML (a
/// --set value may then be taken as plain text); a refusal is YAML beyond the
/// limits above.
enum class YamlLoad { kOk, kSyntaxError, kRefused };

/// Checks `text` (from `file`, for messages) and loads its first document into `out`.
/// Unless kOk, an error is appended (file:line:column: reason).
YamlLoad load_yaml_checked(const std::string& text, const std::string& file, YAML::Node& out,
                           std::vector<std::string>& errors,
                           uint64_t max_nodes = kYamlMaxExpandedNodes);

/// Reads a file for load_yaml_checked: refuses directories, unreadable and oversized
/// files with the operating system's reason. Returns false with an error appended.
bool read_text_file(const std::string& path, std::string& text, std::vector<std::string>& errors,
                    uint64_t max_bytes = kYamlMaxFileBytes);

}  // namespace pelorus::host

// Strict YAML access for the scenario loaders: every read either succeeds
// with a finite, typed value or throws ScenarioError pointing at the node.
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "pelorus/scenario/loader.hpp"

namespace pelorus::scenario::detail {

struct Ctx {
  std::string file;  // for messages
  std::string dir;   // for relative paths
};

[[noreturn]] void fail(const Ctx& c, const YAML::Node& at, const std::string& reason);
[[noreturn]] void fail_mark(const Ctx& c, const YAML::Mark& m, const std::string& reason);
std::string where(const Ctx& c, const YAML::Node& at);

/// A mapping whose keys were checked against an allowed list (unknown and
/// duplicate keys are errors). Keeps the node so that "missing key" errors
/// point at the mapping itself.
class Map {
 public:
  Map(const Ctx& c, const YAML::Node& node, const std::string& what,
      std::initializer_list<const char*> allowed);
  /// Without a key list: accepts any key (used for foreign formats).
  Map(const Ctx& c, const YAML::Node& node, const std::string& what);

  bool has(const char* key) const;
  YAML::Node get(const char* key) const;      // null node if absent
  YAML::Node require(const char* key) const;  // error if absent
  const YAML::Node& node() const { return node_; }
  const std::string& what() const { return what_; }
  const Ctx& ctx() const { return c_; }

  double number(const char* key) const;  // required finite number
  std::optional<double> opt_number(const char* key) const;
  std::string string(const char* key) const;
  std::optional<std::string> opt_string(const char* key) const;
  std::optional<bool> opt_bool(const char* key) const;

 private:
  const Ctx& c_;
  YAML::Node node_;
  std::string what_;
};

double as_number(const Ctx& c, const YAML::Node& n, const std::string& what);
std::string as_string(const Ctx& c, const YAML::Node& n, const std::string& what);
bool as_bool(const Ctx& c, const YAML::Node& n, const std::string& what);
std::vector<double> as_numbers(const Ctx& c, const YAML::Node& n, const std::string& what);
void require_sequence(const Ctx& c, const YAML::Node& n, const std::string& what);

/// Resolves a path relative to the scenario file's folder.
std::string resolve_path(const Ctx& c, const std::string& p);

}  // namespace pelorus::scenario::detail

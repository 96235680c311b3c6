#include "yaml_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace pelorus::scenario::detail {

void fail_mark(const Ctx& c, const YAML::Mark& m, const std::string& reason) {
  // yaml-cpp marks are 0-based; -1 when the node has no position.
  const int line = m.line >= 0 ? m.line + 1 : 0;
  const int col = m.column >= 0 ? m.column + 1 : 0;
  throw ScenarioError(c.file, line, col, reason);
}

void fail(const Ctx& c, const YAML::Node& at, const std::string& reason) {
  fail_mark(c, at.IsDefined() ? at.Mark() : YAML::Mark::null_mark(), reason);
}

std::string where(const Ctx& c, const YAML::Node& at) {
  const YAML::Mark m = at.Mark();
  return c.file + ":" + std::to_string(m.line + 1);
}

namespace {
std::string join(std::initializer_list<const char*> l) {
  std::string s;
  for (const char* k : l) {
    if (!s.empty()) s += ", ";
    s += k;
  }
  return s;
}
}  // namespace

Map::Map(const Ctx& c, const YAML::Node& node, const std::string& what,
         std::initializer_list<const char*> allowed)
    : Map(c, node, what) {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok)
      fail(c_, it->first,
           "unknown key '" + key + "' in " + what_ + " (allowed: " + join(allowed) + ")");
  }
}

Map::Map(const Ctx& c, const YAML::Node& node, const std::string& what)
    : c_(c), node_(node), what_(what) {
  if (!node_.IsMap()) fail(c_, node_, what_ + " must be a mapping");
  // yaml-cpp keeps duplicate keys and lookups see only the first: a second
  // value would be silently lost, so reject it.
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) fail(c_, it->first, "keys of " + what_ + " must be plain strings");
    if (!seen.insert(it->first.Scalar()).second)
      fail(c_, it->first, "duplicate key '" + it->first.Scalar() + "' in " + what_);
  }
}

bool Map::has(const char* key) const {
  return static_cast<bool>(get(key));
}

YAML::Node Map::get(const char* key) const {
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (it->first.Scalar() == key) return it->second;
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node Map::require(const char* key) const {
  YAML::Node n = get(key);
  if (!n) fail(c_, node_, "missing required key '" + std::string(key) + "' in " + what_);
  return n;
}

double Map::number(const char* key) const {
  return as_number(c_, require(key), what_ + "." + key);
}

std::optional<double> Map::opt_number(const char* key) const {
  YAML::Node n = get(key);
  if (!n) return std::nullopt;
  return as_number(c_, n, what_ + "." + key);
}

std::string Map::string(const char* key) const {
  return as_string(c_, require(key), what_ + "." + key);
}

std::optional<std::string> Map::opt_string(const char* key) const {
  YAML::Node n = get(key);
  if (!n) return std::nullopt;
  return as_string(c_, n, what_ + "." + key);
}

std::optional<bool> Map::opt_bool(const char* key) const {
  YAML::Node n = get(key);
  if (!n) return std::nullopt;
  return as_bool(c_, n, what_ + "." + key);
}

double as_number(const Ctx& c, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(c, n, what + " must be a number");
  const std::string& s = n.Scalar();
  // YAML spells the non-finite values .nan/.inf; reject them (and their C
  // spellings) explicitly: a NaN position would poison the whole run.
  std::string lower;
  for (char ch : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (lower.find("nan") != std::string::npos || lower.find("inf") != std::string::npos)
    fail(c, n, what + " is not a finite number ('" + s + "')");
  if (s.empty()) fail(c, n, what + " is empty, expected a number");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0') fail(c, n, what + " must be a number, got '" + s + "'");
  if (errno == ERANGE || !std::isfinite(v)) fail(c, n, what + " is out of range ('" + s + "')");
  return v;
}

std::string as_string(const Ctx& c, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(c, n, what + " must be a string");
  return n.Scalar();
}

bool as_bool(const Ctx& c, const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) fail(c, n, what + " must be true or false");
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  fail(c, n, what + " must be true or false, got '" + s + "'");
}

void require_sequence(const Ctx& c, const YAML::Node& n, const std::string& what) {
  if (!n.IsSequence()) fail(c, n, what + " must be a list");
}

std::vector<double> as_numbers(const Ctx& c, const YAML::Node& n, const std::string& what) {
  require_sequence(c, n, what);
  std::vector<double> v;
  for (size_t i = 0; i < n.size(); ++i)
    v.push_back(as_number(c, n[i], what + "[" + std::to_string(i) + "]"));
  return v;
}

std::string resolve_path(const Ctx& c, const std::string& p) {
  namespace fs = std::filesystem;
  fs::path path(p);
  if (path.is_relative() && !c.dir.empty()) path = fs::path(c.dir) / path;
  return path.lexically_normal().string();
}

}  // namespace pelorus::scenario::detail

// The JSON value of the evaluation tool's files (runs/*.json, summary.json,
// campaign.json, plan.json, shard lists).
//
// Parsing and string escaping are Debian's nlohmann-json (a JsonError names the
// byte where it stopped reading; nesting is bounded at 64 levels). The writer is
// kept here for two properties the campaign files depend on: keys stay in
// insertion order (objects are vectors of pairs) so that output files are
// stable and diff-friendly, and numbers are written as they always were
// (integers without a fraction, others with %.10g; non-finite numbers as null),
// so that results stay byte-identical across versions.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pelorus::eval {

class JsonError : public std::runtime_error {
 public:
  JsonError(const std::string& what, size_t offset)
      : std::runtime_error(what + " at byte " + std::to_string(offset)), offset_(offset) {}
  size_t offset() const { return offset_; }

 private:
  size_t offset_;
};

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Object = std::vector<std::pair<std::string, Json>>;
  using Array = std::vector<Json>;

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::kBool), b_(b) {}
  Json(double d) : type_(Type::kNumber), d_(d) {}
  Json(int i) : type_(Type::kNumber), d_(i) {}
  Json(int64_t i) : type_(Type::kNumber), d_(double(i)) {}
  Json(uint32_t i) : type_(Type::kNumber), d_(i) {}
  Json(uint64_t i) : type_(Type::kNumber), d_(double(i)) {}
  Json(const char* s) : type_(Type::kString), s_(s) {}
  Json(std::string s) : type_(Type::kString), s_(std::move(s)) {}

  static Json array() {
    Json j;
    j.type_ = Type::kArray;
    return j;
  }
  static Json object() {
    Json j;
    j.type_ = Type::kObject;
    return j;
  }

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }
  bool is_bool() const { return type_ == Type::kBool; }

  /// Typed access; throws std::runtime_error naming the expected type.
  double number() const;
  bool boolean() const;
  const std::string& str() const;
  const Array& items() const;
  const Object& members() const;

  /// Member lookup; nullptr if absent (or not an object).
  const Json* find(const std::string& key) const;
  /// Number member or `fallback` when absent/null/not a number.
  double num_or(const std::string& key, double fallback) const;

  /// Appends to an array / sets (replacing) a member of an object.
  Json& push(Json v);
  Json& set(const std::string& key, Json v);

  /// Compact when indent < 0, otherwise pretty-printed with `indent` spaces.
  std::string dump(int indent = -1) const;

  static Json parse(const std::string& text);

 private:
  void dump_to(std::string& out, int indent, int level) const;

  Type type_ = Type::kNull;
  bool b_ = false;
  double d_ = 0.0;
  std::string s_;
  Array a_;
  Object o_;
};

/// JSON string literal of `s` (with quotes).
std::string json_quote(const std::string& s);

}  // namespace pelorus::eval

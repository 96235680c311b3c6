// A minimal ordered JSON value for decoder output.
//
// The decoders emit gpsd-style JSON objects whose key order is the order the
// fields appear in the message, so a tiny insertion-ordered value type is all
// that is needed; it also lets tests and the plugins read decoded fields by
// name without a third-party JSON dependency.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pelorus::nmea {

struct JsonMember;

class Json {
 public:
  enum class Kind { kNull, kBool, kInt, kDouble, kString, kObject, kArray };

  Json() = default;
  static Json null();
  static Json boolean(bool v);
  static Json integer(int64_t v);
  static Json number(double v);
  static Json string(std::string v);
  static Json object();
  static Json array();

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::kNull; }
  bool is_number() const { return kind_ == Kind::kInt || kind_ == Kind::kDouble; }
  bool as_bool() const { return b_; }
  int64_t as_int() const { return kind_ == Kind::kDouble ? static_cast<int64_t>(d_) : i_; }
  double as_double() const { return kind_ == Kind::kInt ? static_cast<double>(i_) : d_; }
  const std::string& as_string() const { return s_; }

  // Object access. set() replaces an existing key in place (keeps its position).
  Json& set(std::string_view key, Json value);
  const Json* find(std::string_view key) const;
  const std::vector<JsonMember>& members() const { return members_; }

  // Array access.
  void push(Json value);
  const std::vector<Json>& items() const { return items_; }

  // Compact serialisation; doubles use the shortest round-trip form and
  // non-finite doubles become null (JSON has no NaN).
  std::string dump() const;
  void dump_to(std::string& out) const;

 private:
  Kind kind_ = Kind::kNull;
  bool b_ = false;
  int64_t i_ = 0;
  double d_ = 0.0;
  std::string s_;
  std::vector<JsonMember> members_;
  std::vector<Json> items_;
};

struct JsonMember {
  std::string key;
  Json value;
};

// Appends `s` JSON-escaped (with quotes) to `out`.
void json_escape(std::string_view s, std::string& out);

// Parses a JSON text (used by tests to read golden files). Returns false and
// fills `error` on malformed input.
bool json_parse(std::string_view text, Json& out, std::string& error);

}  // namespace pelorus::nmea

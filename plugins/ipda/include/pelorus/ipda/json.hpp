// Minimal JSON reader for the dataset files and result files of track-eval.
//
// The project has no JSON dependency and the autoferry files are plain
// arrays of objects of numbers; this DOM reader (RFC 8259 subset: no \u
// surrogate pairs beyond the BMP) is enough and reports the byte offset of
// any syntax error, which a generic YAML parser would not.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace pelorus::ipda::json {

struct Value {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool b = false;
  double num = 0.0;
  std::string str;
  std::vector<Value> arr;
  std::map<std::string, Value> obj;

  bool is_number() const { return type == Type::kNumber; }
  bool is_array() const { return type == Type::kArray; }
  bool is_object() const { return type == Type::kObject; }
  // nullptr if this is not an object or has no such key.
  const Value* find(const std::string& key) const;
};

// Parses `text`. On error returns false and writes "byte N: reason" to *error.
bool parse(std::string_view text, Value* out, std::string* error);

// Reads and parses a file; errors name the file and byte.
bool parse_file(const std::string& path, Value* out, std::string* error);

// Appends `s` as a JSON string literal.
void append_string(std::string& out, std::string_view s);
// Appends a number with enough digits to round-trip; non-finite becomes null.
void append_number(std::string& out, double v, int precision = 10);

}  // namespace pelorus::ipda::json

// JSON input of track-eval (the Autoferry dataset files and the scorer's
// result files), read with nlohmann-json.
//
// A thin layer over nlohmann::json that turns its exceptions into the
// "error names the file and the byte" messages the loaders report. Output is
// written with nlohmann::ordered_json directly (keys in a stable order,
// non-finite numbers as null).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace pelorus::ipda::json {

using Value = nlohmann::json;

// Parses `text`. On error returns false and writes "byte N: reason" to *error.
bool parse(std::string_view text, Value* out, std::string* error);

// Reads and parses a file; errors name the file and byte.
bool parse_file(const std::string& path, Value* out, std::string* error);

// The number at `v`, if `v` is a finite number.
bool finite_number(const Value& v, double* out);

}  // namespace pelorus::ipda::json

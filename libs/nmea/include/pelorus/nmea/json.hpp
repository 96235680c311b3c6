// The JSON value of decoder output: nlohmann-json with insertion-ordered keys.
//
// The decoders emit gpsd-style JSON objects whose key order is the order the
// fields appear in the message, so the value type is nlohmann::ordered_json.
// Integers stay integers, doubles are written in their shortest round-trip
// form (1.0, not 1) and non-finite doubles as null (JSON has no NaN).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace pelorus::nmea {

using Json = nlohmann::ordered_json;

// The member `key` of `j`, or nullptr if `j` is not an object or has no such key.
inline const Json* member(const Json& j, const std::string& key) {
  if (!j.is_object()) return nullptr;
  auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

// One compact line of JSON. Input bytes that are not UTF-8 (a rejected
// sentence keeps its raw input as evidence) become U+FFFD instead of failing.
inline std::string dump_line(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace pelorus::nmea

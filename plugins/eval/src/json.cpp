#include "pelorus/eval/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>

namespace pelorus::eval {

namespace {

const char* type_name(Json::Type t) {
  switch (t) {
    case Json::Type::kNull:
      return "null";
    case Json::Type::kBool:
      return "boolean";
    case Json::Type::kNumber:
      return "number";
    case Json::Type::kString:
      return "string";
    case Json::Type::kArray:
      return "array";
    case Json::Type::kObject:
      return "object";
  }
  return "?";
}

void expect(Json::Type have, Json::Type want) {
  if (have != want)
    throw std::runtime_error(std::string("JSON: expected ") + type_name(want) + ", found " +
                             type_name(have));
}

}  // namespace

double Json::number() const {
  expect(type_, Type::kNumber);
  return d_;
}
bool Json::boolean() const {
  expect(type_, Type::kBool);
  return b_;
}
const std::string& Json::str() const {
  expect(type_, Type::kString);
  return s_;
}
const Json::Array& Json::items() const {
  expect(type_, Type::kArray);
  return a_;
}
const Json::Object& Json::members() const {
  expect(type_, Type::kObject);
  return o_;
}

const Json* Json::find(const std::string& key) const {
  if (type_ != Type::kObject) return nullptr;
  for (const auto& [k, v] : o_)
    if (k == key) return &v;
  return nullptr;
}

double Json::num_or(const std::string& key, double fallback) const {
  const Json* v = find(key);
  return (v && v->is_number()) ? v->d_ : fallback;
}

Json& Json::push(Json v) {
  if (type_ == Type::kNull) type_ = Type::kArray;
  expect(type_, Type::kArray);
  a_.push_back(std::move(v));
  return a_.back();
}

Json& Json::set(const std::string& key, Json v) {
  if (type_ == Type::kNull) type_ = Type::kObject;
  expect(type_, Type::kObject);
  for (auto& [k, old] : o_)
    if (k == key) {
      old = std::move(v);
      return old;
    }
  o_.emplace_back(key, std::move(v));
  return o_.back().second;
}

std::string json_quote(const std::string& s) {
  // Bytes that are not UTF-8 become U+FFFD: the output stays valid JSON.
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void Json::dump_to(std::string& out, int indent, int level) const {
  auto nl = [&](int lv) {
    if (indent < 0) return;
    out += '\n';
    out.append(size_t(indent * lv), ' ');
  };
  switch (type_) {
    case Type::kNull:
      out += "null";
      break;
    case Type::kBool:
      out += b_ ? "true" : "false";
      break;
    case Type::kNumber: {
      if (!std::isfinite(d_)) {
        out += "null";
        break;
      }
      char b[32];
      // Integers print without a fraction; others with enough digits to
      // round-trip but not the noise of %.17g.
      if (d_ == std::floor(d_) && std::fabs(d_) < 1e15)
        std::snprintf(b, sizeof b, "%.0f", d_);
      else
        std::snprintf(b, sizeof b, "%.10g", d_);
      out += b;
      break;
    }
    case Type::kString:
      out += json_quote(s_);
      break;
    case Type::kArray:
      out += '[';
      for (size_t i = 0; i < a_.size(); ++i) {
        if (i) out += ',';
        nl(level + 1);
        a_[i].dump_to(out, indent, level + 1);
      }
      if (!a_.empty()) nl(level);
      out += ']';
      break;
    case Type::kObject:
      out += '{';
      for (size_t i = 0; i < o_.size(); ++i) {
        if (i) out += ',';
        nl(level + 1);
        out += json_quote(o_[i].first);
        out += indent < 0 ? ":" : ": ";
        o_[i].second.dump_to(out, indent, level + 1);
      }
      if (!o_.empty()) nl(level);
      out += '}';
      break;
  }
}

std::string Json::dump(int indent) const {
  std::string out;
  dump_to(out, indent, 0);
  return out;
}

namespace {

// Recordings and campaign files never nest deeply; the bound keeps hostile input
// from exhausting the stack in from_library().
constexpr int kMaxDepth = 64;

Json from_library(const nlohmann::ordered_json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::boolean:
      return Json(v.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return Json(v.get<int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return Json(v.get<uint64_t>());
    case nlohmann::json::value_t::number_float:
      return Json(v.get<double>());
    case nlohmann::json::value_t::string:
      return Json(v.get<std::string>());
    case nlohmann::json::value_t::array: {
      Json a = Json::array();
      for (const auto& x : v) a.push(from_library(x));
      return a;
    }
    case nlohmann::json::value_t::object: {
      Json o = Json::object();
      for (const auto& [k, x] : v.items()) o.set(k, from_library(x));
      return o;
    }
    default:
      return Json();
  }
}

}  // namespace

Json Json::parse(const std::string& text) {
  nlohmann::ordered_json v;
  try {
    v = nlohmann::ordered_json::parse(
        text, [](int depth, nlohmann::ordered_json::parse_event_t, nlohmann::ordered_json&) {
          if (depth > kMaxDepth) throw std::length_error("nesting deeper than 64 levels");
          return true;
        });
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte counts from 1 and names the byte where the library stopped reading.
    throw JsonError(e.what(), e.byte ? e.byte - 1 : 0);
  } catch (const std::length_error& e) {
    throw JsonError(e.what(), 0);
  }
  return from_library(v);
}

}  // namespace pelorus::eval

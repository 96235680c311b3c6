#include "pelorus/ipda/json.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace pelorus::ipda::json {

bool parse(std::string_view text, Value* out, std::string* error) {
  try {
    *out = Value::parse(text);
    return true;
  } catch (const Value::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ...".
    std::string why = e.what();
    const size_t colon = why.find("parse error");
    if (colon != std::string::npos) why = why.substr(colon);
    *error = "byte " + std::to_string(e.byte) + ": " + why;
    return false;
  }
}

bool parse_file(const std::string& path, Value* out, std::string* error) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    *error = path + ": cannot open";
    return false;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  std::string e;
  if (!parse(ss.str(), out, &e)) {
    *error = path + ": " + e;
    return false;
  }
  return true;
}

bool finite_number(const Value& v, double* out) {
  if (!v.is_number()) return false;
  const double x = v.get<double>();
  if (!std::isfinite(x)) return false;
  *out = x;
  return true;
}

}  // namespace pelorus::ipda::json

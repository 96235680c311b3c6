#include "pelorus/ipda/json.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pelorus::ipda::json {
namespace {

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  bool run(Value* out, std::string* error) {
    ws();
    if (!value(out, 0)) {
      *error = "byte " + std::to_string(pos_) + ": " + err_;
      return false;
    }
    ws();
    if (pos_ != t_.size()) {
      *error = "byte " + std::to_string(pos_) + ": trailing characters after the JSON value";
      return false;
    }
    return true;
  }

 private:
  bool fail(const char* why) {
    err_ = why;
    return false;
  }
  void ws() {
    while (pos_ < t_.size() &&
           (t_[pos_] == ' ' || t_[pos_] == '\n' || t_[pos_] == '\r' || t_[pos_] == '\t'))
      ++pos_;
  }
  bool literal(std::string_view word) {
    if (t_.substr(pos_, word.size()) != word) return fail("invalid literal");
    pos_ += word.size();
    return true;
  }
  bool value(Value* v, int depth) {
    if (depth > 256) return fail("nesting deeper than 256");
    if (pos_ >= t_.size()) return fail("unexpected end of input");
    const char c = t_[pos_];
    if (c == '{') return object(v, depth);
    if (c == '[') return array(v, depth);
    if (c == '"') {
      v->type = Value::Type::kString;
      return string(&v->str);
    }
    if (c == 't') {
      v->type = Value::Type::kBool;
      v->b = true;
      return literal("true");
    }
    if (c == 'f') {
      v->type = Value::Type::kBool;
      v->b = false;
      return literal("false");
    }
    if (c == 'n') {
      v->type = Value::Type::kNull;
      return literal("null");
    }
    // Python's json module writes these; accept them as numbers.
    if (c == 'N') {
      v->type = Value::Type::kNumber;
      v->num = std::nan("");
      return literal("NaN");
    }
    return number(v);
  }
  bool number(Value* v) {
    const size_t start = pos_;
    if (pos_ < t_.size() && (t_[pos_] == '-' || t_[pos_] == '+')) ++pos_;
    if (t_.substr(pos_, 8) == "Infinity") {
      pos_ += 8;
      v->type = Value::Type::kNumber;
      v->num = t_[start] == '-' ? -INFINITY : INFINITY;
      return true;
    }
    while (pos_ < t_.size()) {
      const char c = t_[pos_];
      if ((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '-' || c == '+') {
        ++pos_;
      } else {
        break;
      }
    }
    if (pos_ == start) return fail("expected a value");
    const std::string s(t_.substr(start, pos_ - start));
    char* end = nullptr;
    v->num = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size()) {
      pos_ = start;
      return fail("malformed number");
    }
    v->type = Value::Type::kNumber;
    return true;
  }
  bool string(std::string* s) {
    ++pos_;  // opening quote
    while (pos_ < t_.size()) {
      const char c = t_[pos_++];
      if (c == '"') return true;
      if (c != '\\') {
        s->push_back(c);
        continue;
      }
      if (pos_ >= t_.size()) break;
      const char e = t_[pos_++];
      switch (e) {
        case '"':
          s->push_back('"');
          break;
        case '\\':
          s->push_back('\\');
          break;
        case '/':
          s->push_back('/');
          break;
        case 'b':
          s->push_back('\b');
          break;
        case 'f':
          s->push_back('\f');
          break;
        case 'n':
          s->push_back('\n');
          break;
        case 'r':
          s->push_back('\r');
          break;
        case 't':
          s->push_back('\t');
          break;
        case 'u': {
          if (pos_ + 4 > t_.size()) return fail("truncated \\u escape");
          const unsigned cp = static_cast<unsigned>(
              std::strtoul(std::string(t_.substr(pos_, 4)).c_str(), nullptr, 16));
          pos_ += 4;
          if (cp < 0x80) {
            s->push_back(static_cast<char>(cp));
          } else if (cp < 0x800) {
            s->push_back(static_cast<char>(0xC0 | (cp >> 6)));
            s->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
          } else {
            s->push_back(static_cast<char>(0xE0 | (cp >> 12)));
            s->push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
            s->push_back(static_cast<char>(0x80 | (cp & 0x3F)));
          }
          break;
        }
        default:
          return fail("invalid escape");
      }
    }
    return fail("unterminated string");
  }
  bool array(Value* v, int depth) {
    v->type = Value::Type::kArray;
    ++pos_;
    ws();
    if (pos_ < t_.size() && t_[pos_] == ']') {
      ++pos_;
      return true;
    }
    while (true) {
      v->arr.emplace_back();
      ws();
      if (!value(&v->arr.back(), depth + 1)) return false;
      ws();
      if (pos_ >= t_.size()) return fail("unterminated array");
      if (t_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (t_[pos_] == ']') {
        ++pos_;
        return true;
      }
      return fail("expected ',' or ']'");
    }
  }
  bool object(Value* v, int depth) {
    v->type = Value::Type::kObject;
    ++pos_;
    ws();
    if (pos_ < t_.size() && t_[pos_] == '}') {
      ++pos_;
      return true;
    }
    while (true) {
      ws();
      if (pos_ >= t_.size() || t_[pos_] != '"') return fail("expected a key string");
      std::string key;
      if (!string(&key)) return false;
      ws();
      if (pos_ >= t_.size() || t_[pos_] != ':') return fail("expected ':'");
      ++pos_;
      ws();
      Value& slot = v->obj[key];
      if (!value(&slot, depth + 1)) return false;
      ws();
      if (pos_ >= t_.size()) return fail("unterminated object");
      if (t_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (t_[pos_] == '}') {
        ++pos_;
        return true;
      }
      return fail("expected ',' or '}'");
    }
  }

  std::string_view t_;
  size_t pos_ = 0;
  std::string err_;
};

}  // namespace

const Value* Value::find(const std::string& key) const {
  if (type != Type::kObject) return nullptr;
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &it->second;
}

bool parse(std::string_view text, Value* out, std::string* error) {
  *out = Value{};
  Parser p(text);
  return p.run(out, error);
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

void append_string(std::string& out, std::string_view s) {
  out.push_back('"');
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

void append_number(std::string& out, double v, int precision) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  out += buf;
}

}  // namespace pelorus::ipda::json

#include "pelorus/nmea/json.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pelorus::nmea {

Json Json::null() {
  return Json();
}

Json Json::boolean(bool v) {
  Json j;
  j.kind_ = Kind::kBool;
  j.b_ = v;
  return j;
}
Json Json::integer(int64_t v) {
  Json j;
  j.kind_ = Kind::kInt;
  j.i_ = v;
  return j;
}
Json Json::number(double v) {
  Json j;
  j.kind_ = Kind::kDouble;
  j.d_ = v;
  return j;
}
Json Json::string(std::string v) {
  Json j;
  j.kind_ = Kind::kString;
  j.s_ = std::move(v);
  return j;
}
Json Json::object() {
  Json j;
  j.kind_ = Kind::kObject;
  return j;
}
Json Json::array() {
  Json j;
  j.kind_ = Kind::kArray;
  return j;
}

Json& Json::set(std::string_view key, Json value) {
  kind_ = Kind::kObject;
  for (auto& m : members_) {
    if (m.key == key) {
      m.value = std::move(value);
      return m.value;
    }
  }
  members_.push_back(JsonMember{std::string(key), std::move(value)});
  return members_.back().value;
}

const Json* Json::find(std::string_view key) const {
  for (const auto& m : members_) {
    if (m.key == key) return &m.value;
  }
  return nullptr;
}

void Json::push(Json value) {
  kind_ = Kind::kArray;
  items_.push_back(std::move(value));
}

void json_escape(std::string_view s, std::string& out) {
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
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
}

void Json::dump_to(std::string& out) const {
  switch (kind_) {
    case Kind::kNull:
      out += "null";
      break;
    case Kind::kBool:
      out += b_ ? "true" : "false";
      break;
    case Kind::kInt:
      out += std::to_string(i_);
      break;
    case Kind::kDouble: {
      if (!std::isfinite(d_)) {
        out += "null";
        break;
      }
      char buf[32];
      auto res = std::to_chars(buf, buf + sizeof buf, d_);
      std::string_view sv(buf, static_cast<size_t>(res.ptr - buf));
      out += sv;
      // Keep doubles recognisable as such for consumers that care (1.0 not 1).
      if (sv.find_first_of(".eE") == std::string_view::npos) out += ".0";
      break;
    }
    case Kind::kString:
      json_escape(s_, out);
      break;
    case Kind::kObject: {
      out.push_back('{');
      bool first = true;
      for (const auto& m : members_) {
        if (!first) out += ", ";
        first = false;
        json_escape(m.key, out);
        out += ": ";
        m.value.dump_to(out);
      }
      out.push_back('}');
      break;
    }
    case Kind::kArray: {
      out.push_back('[');
      bool first = true;
      for (const auto& v : items_) {
        if (!first) out += ", ";
        first = false;
        v.dump_to(out);
      }
      out.push_back(']');
      break;
    }
  }
}

std::string Json::dump() const {
  std::string out;
  dump_to(out);
  return out;
}

namespace {

class Parser {
 public:
  explicit Parser(std::string_view t) : t_(t) {}

  bool parse(Json& out, std::string& error) {
    if (!value(out, 0)) {
      error = err_ + " at byte " + std::to_string(p_);
      return false;
    }
    ws();
    if (p_ != t_.size()) {
      error = "trailing characters at byte " + std::to_string(p_);
      return false;
    }
    return true;
  }

 private:
  void ws() {
    while (p_ < t_.size() && (t_[p_] == ' ' || t_[p_] == '\t' || t_[p_] == '\n' || t_[p_] == '\r'))
      ++p_;
  }
  bool fail(const char* m) {
    err_ = m;
    return false;
  }
  bool lit(std::string_view w) {
    if (t_.substr(p_, w.size()) != w) return false;
    p_ += w.size();
    return true;
  }
  bool str(std::string& s) {
    if (p_ >= t_.size() || t_[p_] != '"') return fail("expected string");
    ++p_;
    while (p_ < t_.size() && t_[p_] != '"') {
      char c = t_[p_++];
      if (c == '\\') {
        if (p_ >= t_.size()) return fail("bad escape");
        char e = t_[p_++];
        switch (e) {
          case 'n':
            s.push_back('\n');
            break;
          case 't':
            s.push_back('\t');
            break;
          case 'r':
            s.push_back('\r');
            break;
          case 'b':
            s.push_back('\b');
            break;
          case 'f':
            s.push_back('\f');
            break;
          case 'u': {
            if (p_ + 4 > t_.size()) return fail("bad \\u escape");
            unsigned v = 0;
            auto r = std::from_chars(t_.data() + p_, t_.data() + p_ + 4, v, 16);
            if (r.ec != std::errc() || r.ptr != t_.data() + p_ + 4) return fail("bad \\u escape");
            p_ += 4;
            // Only ASCII is needed for our golden files; others become '?'.
            s.push_back(v < 0x80 ? static_cast<char>(v) : '?');
            break;
          }
          default:
            s.push_back(e);
        }
      } else {
        s.push_back(c);
      }
    }
    if (p_ >= t_.size()) return fail("unterminated string");
    ++p_;
    return true;
  }
  bool value(Json& out, int depth) {
    if (depth > 64) return fail("nesting too deep");
    ws();
    if (p_ >= t_.size()) return fail("unexpected end");
    char c = t_[p_];
    if (c == '{') {
      ++p_;
      out = Json::object();
      ws();
      if (p_ < t_.size() && t_[p_] == '}') {
        ++p_;
        return true;
      }
      while (true) {
        ws();
        std::string k;
        if (!str(k)) return false;
        ws();
        if (p_ >= t_.size() || t_[p_] != ':') return fail("expected ':'");
        ++p_;
        Json v;
        if (!value(v, depth + 1)) return false;
        out.set(k, std::move(v));
        ws();
        if (p_ < t_.size() && t_[p_] == ',') {
          ++p_;
          continue;
        }
        if (p_ < t_.size() && t_[p_] == '}') {
          ++p_;
          return true;
        }
        return fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      ++p_;
      out = Json::array();
      ws();
      if (p_ < t_.size() && t_[p_] == ']') {
        ++p_;
        return true;
      }
      while (true) {
        Json v;
        if (!value(v, depth + 1)) return false;
        out.push(std::move(v));
        ws();
        if (p_ < t_.size() && t_[p_] == ',') {
          ++p_;
          continue;
        }
        if (p_ < t_.size() && t_[p_] == ']') {
          ++p_;
          return true;
        }
        return fail("expected ',' or ']'");
      }
    }
    if (c == '"') {
      std::string s;
      if (!str(s)) return false;
      out = Json::string(std::move(s));
      return true;
    }
    if (lit("true")) {
      out = Json::boolean(true);
      return true;
    }
    if (lit("false")) {
      out = Json::boolean(false);
      return true;
    }
    if (lit("null")) {
      out = Json::null();
      return true;
    }
    size_t start = p_;
    bool is_float = false;
    while (p_ < t_.size() && (std::isdigit(static_cast<unsigned char>(t_[p_])) || t_[p_] == '-' ||
                              t_[p_] == '+' || t_[p_] == '.' || t_[p_] == 'e' || t_[p_] == 'E')) {
      if (t_[p_] == '.' || t_[p_] == 'e' || t_[p_] == 'E') is_float = true;
      ++p_;
    }
    if (start == p_) return fail("unexpected character");
    std::string num(t_.substr(start, p_ - start));
    char* end = nullptr;
    if (is_float) {
      double d = std::strtod(num.c_str(), &end);
      if (end != num.c_str() + num.size()) return fail("bad number");
      out = Json::number(d);
    } else {
      long long v = std::strtoll(num.c_str(), &end, 10);
      if (end != num.c_str() + num.size()) return fail("bad number");
      out = Json::integer(v);
    }
    return true;
  }

  std::string_view t_;
  size_t p_ = 0;
  std::string err_;
};

}  // namespace

bool json_parse(std::string_view text, Json& out, std::string& error) {
  Parser p(text);
  return p.parse(out, error);
}

}  // namespace pelorus::nmea

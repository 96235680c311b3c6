#include "names.hpp"

#include <cstdio>

namespace pelorus::dds {
namespace {

bool is_word_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::string describe(char c) {
  char buf[16];
  if (c >= 0x20 && c < 0x7f) {
    std::snprintf(buf, sizeof buf, "'%c'", c);
  } else {
    std::snprintf(buf, sizeof buf, "0x%02x", static_cast<unsigned char>(c));
  }
  return buf;
}

std::string fail(std::string* error, std::string msg) {
  if (error) *error = std::move(msg);
  return {};
}

}  // namespace

std::string dds_topic_name(const std::string& t, std::string* error) {
  const std::string what = "topic '" + t + "'";
  if (t.empty()) return fail(error, "empty topic name");
  if (t.front() == '/') return fail(error, what + " starts with '/'");
  if (t.back() == '/') return fail(error, what + " ends with '/'");
  for (size_t i = 0; i < t.size(); ++i) {
    char c = t[i];
    if (c == '/') {
      if (t[i + 1] == '/')
        return fail(error, what + " has an empty level at byte " + std::to_string(i + 1));
      continue;
    }
    // '-' and '.' are not DDS-spec identifier characters, but Fast DDS (and
    // every DDS we know of) carries them unchanged; graph names use them.
    if (!is_word_char(c) && c != '-' && c != '.') {
      return fail(error, what + " has character " + describe(c) + " at byte " + std::to_string(i) +
                             " (allowed: A-Z a-z 0-9 _ - . and '/' between levels)");
    }
  }
  std::string out = "rt/" + t;
  if (out.size() > kMaxDdsNameLength) {
    return fail(error, what + " is too long for DDS (" + std::to_string(out.size()) +
                           " bytes with the \"rt/\" prefix, at most " +
                           std::to_string(kMaxDdsNameLength) + ")");
  }
  return out;
}

bool is_ros2_compatible(const std::string& t) {
  std::string err;
  if (dds_topic_name(t, &err).empty()) return false;
  bool token_start = true;
  for (size_t i = 0; i < t.size(); ++i) {
    char c = t[i];
    if (c == '/') {
      token_start = true;
      continue;
    }
    if (!is_word_char(c)) return false;
    if (token_start && c >= '0' && c <= '9') return false;
    if (c == '_' && i + 1 < t.size() && t[i + 1] == '_') return false;
    token_start = false;
  }
  return true;
}

std::string dds_type_name(const std::string& t, std::string* error) {
  const std::string what = "type '" + t + "'";
  if (t.empty()) return fail(error, "empty type name");
  size_t slash = t.find('/');
  std::string base = t.substr(0, slash);
  std::string version = slash == std::string::npos ? std::string() : t.substr(slash + 1);
  if (slash != std::string::npos && version.empty())
    return fail(error, what + " has an empty version after '/'");
  std::string out;
  bool seg_start = true;
  for (size_t i = 0; i < base.size(); ++i) {
    char c = base[i];
    if (c == '.') {
      if (seg_start)
        return fail(error, what + " has an empty segment at byte " + std::to_string(i));
      out += "::";
      seg_start = true;
      continue;
    }
    if (!is_word_char(c))
      return fail(error,
                  what + " has character " + describe(c) + " at byte " + std::to_string(i) +
                      " (allowed: A-Z a-z 0-9 _, '.' between segments, '/' before the version)");
    out += c;
    seg_start = false;
  }
  if (seg_start) return fail(error, what + " ends with an empty segment");
  for (size_t i = 0; i < version.size(); ++i) {
    if (!is_word_char(version[i]))
      return fail(error, what + " has character " + describe(version[i]) + " at byte " +
                             std::to_string(slash + 1 + i) + " in its version");
  }
  if (!version.empty()) out += "_" + version;
  if (out.size() > kMaxDdsNameLength)
    return fail(error,
                what + " is too long for DDS (" + std::to_string(out.size()) + " bytes mapped)");
  return out;
}

}  // namespace pelorus::dds

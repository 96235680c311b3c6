#include "pelorus/nmea/sentence.hpp"

#include <charconv>
#include <cstdio>

namespace pelorus::nmea {

const char* reject_reason_name(RejectReason r) {
  switch (r) {
    case RejectReason::kTooLong:
      return "too_long";
    case RejectReason::kBadCharacter:
      return "bad_character";
    case RejectReason::kNoStart:
      return "no_start_delimiter";
    case RejectReason::kBadTagBlock:
      return "bad_tag_block";
    case RejectReason::kTagBlockChecksum:
      return "tag_block_checksum";
    case RejectReason::kMissingChecksum:
      return "missing_checksum";
    case RejectReason::kBadChecksum:
      return "bad_checksum";
    case RejectReason::kBadAddress:
      return "bad_address";
    case RejectReason::kBadField:
      return "bad_field";
    case RejectReason::kMissingField:
      return "missing_field";
    case RejectReason::kAisBadFraming:
      return "ais_bad_framing";
    case RejectReason::kAisBadPayload:
      return "ais_bad_payload";
    case RejectReason::kAisBadFill:
      return "ais_bad_fill";
    case RejectReason::kAisFragmentSequence:
      return "ais_fragment_sequence";
    case RejectReason::kAisIncomplete:
      return "ais_incomplete";
    case RejectReason::kAisTooShort:
      return "ais_too_short";
    case RejectReason::kAisUnsupportedType:
      return "ais_unsupported_type";
  }
  return "unknown";
}

uint8_t nmea_checksum(std::string_view body) {
  uint8_t x = 0;
  for (char c : body) x ^= static_cast<uint8_t>(c);
  return x;
}

std::vector<std::string> split_fields(std::string_view s) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t comma = s.find(',', start);
    if (comma == std::string_view::npos) {
      out.emplace_back(s.substr(start));
      break;
    }
    out.emplace_back(s.substr(start, comma - start));
    start = comma + 1;
  }
  return out;
}

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

ParseResult reject(RejectReason r, std::string detail) {
  ParseResult res;
  res.rejection = Rejection{r, std::move(detail)};
  return res;
}

bool parse_int(std::string_view s, int64_t& v) {
  if (s.empty()) return false;
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Parses the content between the backslashes; `offset` is its byte offset in
// the line for error messages.
std::optional<Rejection> parse_tag_block(std::string_view tb, size_t offset, TagBlock& out) {
  size_t star = tb.rfind('*');
  if (star == std::string_view::npos || star + 3 != tb.size()) {
    return Rejection{RejectReason::kBadTagBlock,
                     "tag block at byte " + std::to_string(offset) + " has no *hh checksum"};
  }
  int h1 = hex_value(tb[star + 1]), h2 = hex_value(tb[star + 2]);
  if (h1 < 0 || h2 < 0) {
    return Rejection{
        RejectReason::kBadTagBlock,
        "tag block checksum at byte " + std::to_string(offset + star + 1) + " is not hex"};
  }
  std::string_view content = tb.substr(0, star);
  uint8_t want = static_cast<uint8_t>(h1 * 16 + h2);
  uint8_t got = nmea_checksum(content);
  if (want != got) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "tag block checksum %02X, computed %02X", want, got);
    return Rejection{RejectReason::kTagBlockChecksum, buf};
  }
  size_t pos = 0;
  for (const std::string& item : split_fields(content)) {
    size_t item_offset = offset + pos;
    pos += item.size() + 1;
    if (item.size() < 2 || item[1] != ':') {
      return Rejection{RejectReason::kBadTagBlock, "tag block item '" + item + "' at byte " +
                                                       std::to_string(item_offset) +
                                                       " is not key:value"};
    }
    std::string_view val(item);
    val.remove_prefix(2);
    int64_t n = 0;
    auto bad_number = [&]() {
      return Rejection{RejectReason::kBadTagBlock, "tag block item '" + item + "' at byte " +
                                                       std::to_string(item_offset) +
                                                       " needs an integer"};
    };
    switch (item[0]) {
      case 'c':
        if (!parse_int(val, n)) return bad_number();
        // Some receivers stamp milliseconds; anything past year 5000 in
        // seconds is taken as ms.
        out.unix_time_s = n > 100000000000LL ? n / 1000 : n;
        break;
      case 's':
        out.station = std::string(val);
        break;
      case 'd':
        out.destination = std::string(val);
        break;
      case 'n':
        if (!parse_int(val, n)) return bad_number();
        out.line_count = n;
        break;
      case 'r':
        if (!parse_int(val, n)) return bad_number();
        out.relative_time = n;
        break;
      case 't':
        out.text = std::string(val);
        break;
      case 'q':
        out.quality = std::string(val);
        break;
      case 'T':
        out.time_text = std::string(val);
        break;
      case 'g':
      case 'G': {
        // g uses '-' separators.
        std::vector<std::string> g;
        size_t s = 0;
        std::string v(val);
        while (true) {
          size_t d = v.find('-', s);
          g.push_back(v.substr(s, d == std::string::npos ? std::string::npos : d - s));
          if (d == std::string::npos) break;
          s = d + 1;
        }
        int64_t a = 0, b = 0, c = 0;
        if (g.size() != 3 || !parse_int(g[0], a) || !parse_int(g[1], b) || !parse_int(g[2], c) ||
            a < 1 || b < 1 || a > b || b > 99) {
          return Rejection{RejectReason::kBadTagBlock, "tag block group '" + item + "' at byte " +
                                                           std::to_string(item_offset) +
                                                           " is not sentence-total-id"};
        }
        out.group = TagBlock::Group{static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)};
        break;
      }
      default:
        // Unknown keys are allowed by NMEA 4.0 (vendor extensions): ignore.
        break;
    }
  }
  return std::nullopt;
}

}  // namespace

ParseResult parse_sentence(std::string_view line, const ParseOptions& opts) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.remove_suffix(1);
  size_t lead = 0;
  while (lead < line.size() && (line[lead] == ' ' || line[lead] == '\t')) ++lead;
  line.remove_prefix(lead);
  if (line.empty() || line[0] == '#') return {};
  if (line.size() > kMaxLineLength) {
    return reject(RejectReason::kTooLong, "line of " + std::to_string(line.size()) +
                                              " bytes exceeds " + std::to_string(kMaxLineLength));
  }
  for (size_t i = 0; i < line.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(line[i]);
    if (c < 0x20 || c > 0x7e) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "byte 0x%02X at offset %zu", c, i + lead);
      return reject(RejectReason::kBadCharacter, buf);
    }
  }
  Sentence s;
  size_t pos = 0;
  if (line[0] == '\\') {
    size_t end = line.find('\\', 1);
    if (end == std::string_view::npos) {
      return reject(RejectReason::kBadTagBlock, "tag block opened at byte 0 is never closed");
    }
    TagBlock tb;
    if (auto r = parse_tag_block(line.substr(1, end - 1), 1 + lead, tb)) {
      ParseResult res;
      res.rejection = std::move(r);
      return res;
    }
    s.tag_block = std::move(tb);
    pos = end + 1;
  }
  if (pos >= line.size() || (line[pos] != '$' && line[pos] != '!')) {
    return reject(RejectReason::kNoStart,
                  "expected '$' or '!' at byte " + std::to_string(pos + lead));
  }
  s.start = line[pos];
  std::string_view rest = line.substr(pos + 1);
  size_t star = rest.find('*');
  std::string_view body = rest;
  if (star != std::string_view::npos) {
    body = rest.substr(0, star);
    if (star + 3 > rest.size()) {
      return reject(RejectReason::kBadChecksum,
                    "checksum at byte " + std::to_string(pos + 1 + star + lead) + " is truncated");
    }
    int h1 = hex_value(rest[star + 1]), h2 = hex_value(rest[star + 2]);
    if (h1 < 0 || h2 < 0) {
      return reject(RejectReason::kBadChecksum,
                    "checksum at byte " + std::to_string(pos + 1 + star + lead) + " is not hex");
    }
    uint8_t want = static_cast<uint8_t>(h1 * 16 + h2);
    uint8_t got = nmea_checksum(body);
    if (want != got) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "checksum %02X, computed %02X", want, got);
      return reject(RejectReason::kBadChecksum, buf);
    }
    s.had_checksum = true;
    std::string_view trailer = rest.substr(star + 3);
    if (!trailer.empty() && trailer[0] == ',') trailer.remove_prefix(1);
    s.trailer = std::string(trailer);
  } else if (opts.require_checksum) {
    return reject(RejectReason::kMissingChecksum, "no *hh checksum");
  }
  size_t comma = body.find(',');
  std::string_view address = body.substr(0, comma);
  bool address_ok = address.size() >= 2 && address.size() <= 10;
  for (char c : address) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) address_ok = false;
  }
  if (!address_ok) {
    return reject(RejectReason::kBadAddress, "address '" + std::string(address) + "' at byte " +
                                                 std::to_string(pos + 1 + lead));
  }
  if (address[0] == 'P') {
    s.talker = "P";
    s.formatter = std::string(address.substr(1));
  } else {
    if (address.size() < 5) {
      return reject(RejectReason::kBadAddress,
                    "address '" + std::string(address) + "' is shorter than talker + formatter");
    }
    s.talker = std::string(address.substr(0, 2));
    s.formatter = std::string(address.substr(2));
  }
  if (comma != std::string_view::npos) s.fields = split_fields(body.substr(comma + 1));
  ParseResult res;
  res.sentence = std::move(s);
  return res;
}

std::string finish_sentence(std::string_view body_with_delimiter) {
  std::string out(body_with_delimiter);
  char buf[8];
  std::snprintf(buf, sizeof buf, "*%02X\r\n",
                nmea_checksum(body_with_delimiter.empty() ? body_with_delimiter
                                                          : body_with_delimiter.substr(1)));
  out += buf;
  return out;
}

}  // namespace pelorus::nmea

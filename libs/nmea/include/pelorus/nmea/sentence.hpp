// NMEA 0183 framing: checksum, address (talker + formatter), fields, NMEA 4.0
// tag blocks.
//
// This is the layer every other part of the library builds on. It turns one
// received line into a Sentence or into a Rejection that says exactly why the
// line is unusable and at which byte, so that the caller can count and report
// bad input instead of dropping it silently. Nothing here allocates more than
// the line itself or can read past it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pelorus::nmea {

// Why a line (or an AIS fragment) was refused. Stable names (see
// reject_reason_name) are used in counters, logs and nmea-decode JSON.
enum class RejectReason {
  kTooLong,              // longer than kMaxLineLength
  kBadCharacter,         // non-printable / non-ASCII byte
  kNoStart,              // no '$' or '!' start delimiter
  kBadTagBlock,          // malformed NMEA 4.0 tag block
  kTagBlockChecksum,     // tag block checksum mismatch
  kMissingChecksum,      // no "*hh" and checksums are required
  kBadChecksum,          // "*hh" present but wrong or not hex
  kBadAddress,           // address field not talker+formatter
  kBadField,             // a field of a known sentence has an invalid value
  kMissingField,         // a known sentence has too few fields
  kAisBadFraming,        // VDM/VDO field count, part numbers or channel wrong
  kAisBadPayload,        // character outside the 6-bit armouring alphabet
  kAisBadFill,           // fill bits not 0..5 or inconsistent
  kAisFragmentSequence,  // fragment without its predecessor, or a part repeated
  kAisIncomplete,        // a multi-part message was abandoned before its last part
  kAisTooShort,          // payload shorter than the message type requires
  kAisUnsupportedType,   // message type 0 or > 27
};

const char* reject_reason_name(RejectReason r);

struct Rejection {
  RejectReason reason;
  std::string detail;  // human-readable: what and where (byte offset / field index)
};

// NMEA 4.0 tag block ("\s:station,c:1418172113*55\" before the sentence).
struct TagBlock {
  std::optional<int64_t> unix_time_s;      // c: receiver time, seconds (ms values are converted)
  std::optional<std::string> station;      // s: source/station id
  std::optional<std::string> destination;  // d:
  std::optional<int64_t> line_count;       // n:
  std::optional<int64_t> relative_time;    // r:
  std::optional<std::string> text;         // t:
  std::optional<std::string> quality;      // q: (non-standard, e.g. ORBCOMM)
  std::optional<std::string> time_text;    // T: (non-standard human-readable time)
  // g: sentence-of-group, e.g. g:1-2-1604 => {1, 2, 1604}.
  struct Group {
    int sentence = 0;
    int size = 0;
    int id = 0;
  };
  std::optional<Group> group;
};

struct Sentence {
  char start = '$';                 // '$' parametric, '!' encapsulation (AIS)
  std::string talker;               // "GP", "AI", ...; "P" for proprietary
  std::string formatter;            // "GGA", "VDM"; for proprietary the manufacturer + type
  std::vector<std::string> fields;  // after the address, checksum removed
  bool had_checksum = false;
  std::optional<TagBlock> tag_block;
  std::string trailer;  // text after "*hh" (e.g. USCG receiver metadata), untouched
};

constexpr size_t kMaxLineLength = 1024;

// XOR of the bytes between the start delimiter and '*'.
uint8_t nmea_checksum(std::string_view body);

struct ParseOptions {
  bool require_checksum = true;
};

// Either a sentence or why not. Never throws.
struct ParseResult {
  std::optional<Sentence> sentence;
  std::optional<Rejection> rejection;
  bool ok() const { return sentence.has_value(); }
};

// Parses one line (trailing CR/LF allowed). An empty or comment line ('#') is
// not an error: it returns neither sentence nor rejection.
ParseResult parse_sentence(std::string_view line, const ParseOptions& opts = {});

// Appends "*hh" to a body that starts with '$' or '!' (the checksum covers the
// characters after the delimiter) and returns the full sentence with CRLF.
std::string finish_sentence(std::string_view body_with_delimiter);

// Splits on ',' (no quoting exists in NMEA).
std::vector<std::string> split_fields(std::string_view s);

}  // namespace pelorus::nmea

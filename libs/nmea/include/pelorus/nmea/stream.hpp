// Line-oriented decoding of a mixed NMEA 0183 / AIS stream.
//
// StreamDecoder is what the input plugin and `pelorus nmea-decode` drive: each
// line becomes zero or more events (a nav sentence, an AIS message, another
// valid sentence we do not interpret, or a rejection with its reason), and the
// decoder keeps per-reason counters so that bad input is always visible.
// LineSplitter cuts a byte stream (TCP, serial) into lines without unbounded
// buffering.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pelorus/nmea/ais.hpp"
#include "pelorus/nmea/json.hpp"
#include "pelorus/nmea/nav.hpp"
#include "pelorus/nmea/sentence.hpp"

namespace pelorus::nmea {

struct DecodedEvent {
  enum class Kind { kNav, kAis, kOther, kRejected };
  Kind kind = Kind::kOther;
  uint64_t line = 0;                   // 1-based line number in the stream
  std::optional<Sentence> sentence;    // kNav, kOther (and kAis: the last fragment)
  std::optional<NavSentence> nav;      // kNav
  std::optional<Json> ais;             // kAis
  std::optional<Rejection> rejection;  // kRejected
  std::string raw;                     // the input line (kRejected)

  // One JSON object, as printed by `pelorus nmea-decode`.
  Json to_json() const;
};

struct StreamStats {
  uint64_t lines = 0;  // non-empty, non-comment lines
  uint64_t nav = 0;
  uint64_t ais = 0;
  uint64_t other = 0;
  uint64_t rejected = 0;
  std::map<std::string, uint64_t> rejected_by_reason;  // reject_reason_name -> count
};

class StreamDecoder {
 public:
  explicit StreamDecoder(ParseOptions opts = {}) : opts_(opts) {}

  std::vector<DecodedEvent> feed_line(std::string_view line);
  // End of input: reports unfinished multi-part AIS messages.
  std::vector<DecodedEvent> finish();

  const StreamStats& stats() const { return stats_; }

 private:
  void reject(std::vector<DecodedEvent>& out, Rejection r, std::string_view raw);

  ParseOptions opts_;
  AisAssembler assembler_;
  StreamStats stats_;
  uint64_t line_no_ = 0;
};

// Splits bytes into lines on LF (CR stripped). A line longer than max_line is
// cut and returned with `overflow` set so the caller can reject it.
class LineSplitter {
 public:
  explicit LineSplitter(size_t max_line = kMaxLineLength + 2) : max_(max_line) {}
  struct Line {
    std::string text;
    bool overflow = false;
  };
  void feed(std::string_view bytes, std::vector<Line>& out);
  // Returns the partial line at end of stream (if any).
  std::optional<Line> finish();

 private:
  size_t max_;
  std::string buf_;
  bool overflowing_ = false;
  bool after_cr_ = false;  // the last byte was a CR (its LF, if any, is part of the same end)
};

}  // namespace pelorus::nmea

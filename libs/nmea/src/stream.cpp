#include "pelorus/nmea/stream.hpp"

namespace pelorus::nmea {

Json DecodedEvent::to_json() const {
  switch (kind) {
    case Kind::kAis:
      return *ais;
    case Kind::kNav:
      return nav_to_json(*sentence, *nav);
    case Kind::kOther: {
      Json j = Json::object();
      j["class"] = "NMEA";
      j["talker"] = sentence->talker;
      j["sentence"] = sentence->formatter;
      Json f = Json::array();
      for (const auto& v : sentence->fields) f.push_back(v);
      j["fields"] = std::move(f);
      return j;
    }
    case Kind::kRejected: {
      Json j = Json::object();
      j["class"] = "ERROR";
      j["line"] = static_cast<int64_t>(line);
      j["reason"] = reject_reason_name(rejection->reason);
      j["detail"] = rejection->detail;
      // Non-printable bytes are escaped by the JSON writer; keep the evidence.
      j["input"] = raw;
      return j;
    }
  }
  return Json::object();
}

void StreamDecoder::reject(std::vector<DecodedEvent>& out, Rejection r, std::string_view raw) {
  ++stats_.rejected;
  ++stats_.rejected_by_reason[reject_reason_name(r.reason)];
  DecodedEvent e;
  e.kind = DecodedEvent::Kind::kRejected;
  e.line = line_no_;
  e.rejection = std::move(r);
  e.raw = std::string(raw.substr(0, 200));
  out.push_back(std::move(e));
}

std::vector<DecodedEvent> StreamDecoder::feed_line(std::string_view line) {
  std::vector<DecodedEvent> out;
  ++line_no_;
  ParseResult pr = parse_sentence(line, opts_);
  if (!pr.sentence && !pr.rejection) return out;  // blank or comment
  ++stats_.lines;
  if (pr.rejection) {
    reject(out, std::move(*pr.rejection), line);
    return out;
  }
  Sentence& s = *pr.sentence;
  AisAssembler::Result ar = assembler_.add(s);
  if (ar.consumed) {
    for (auto& r : ar.rejections) reject(out, std::move(r), line);
    if (ar.message) {
      ++stats_.ais;
      DecodedEvent e;
      e.kind = DecodedEvent::Kind::kAis;
      e.line = line_no_;
      e.ais = std::move(ar.message);
      e.sentence = std::move(s);
      out.push_back(std::move(e));
    }
    return out;
  }
  NavParse np = parse_nav(s);
  if (np.rejection) {
    reject(out, std::move(*np.rejection), line);
    return out;
  }
  DecodedEvent e;
  e.line = line_no_;
  if (np.value) {
    ++stats_.nav;
    e.kind = DecodedEvent::Kind::kNav;
    e.nav = std::move(np.value);
  } else {
    ++stats_.other;
    e.kind = DecodedEvent::Kind::kOther;
  }
  e.sentence = std::move(s);
  out.push_back(std::move(e));
  return out;
}

std::vector<DecodedEvent> StreamDecoder::finish() {
  std::vector<DecodedEvent> out;
  for (auto& r : assembler_.flush()) reject(out, std::move(r), "");
  return out;
}

void LineSplitter::feed(std::string_view bytes, std::vector<Line>& out) {
  for (char c : bytes) {
    // LF, CRLF and CR-only (old Macs, some serial loggers) all end a line; the LF
    // of a CRLF pair does not end a second, empty one.
    if (c == '\n' && after_cr_) {
      after_cr_ = false;
      continue;
    }
    after_cr_ = c == '\r';
    if (c == '\n' || c == '\r') {
      out.push_back(Line{std::move(buf_), overflowing_});
      buf_.clear();
      overflowing_ = false;
      continue;
    }
    if (buf_.size() >= max_) {
      // Keep the head for the error report, drop the rest of the line.
      overflowing_ = true;
      continue;
    }
    buf_.push_back(c);
  }
}

std::optional<LineSplitter::Line> LineSplitter::finish() {
  if (buf_.empty() && !overflowing_) return std::nullopt;
  if (!buf_.empty() && buf_.back() == '\r') buf_.pop_back();
  Line l{std::move(buf_), overflowing_};
  buf_.clear();
  overflowing_ = false;
  return l;
}

}  // namespace pelorus::nmea

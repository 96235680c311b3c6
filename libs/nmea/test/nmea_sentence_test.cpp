// Framing, checksum, tag blocks and malformed-input handling.
#include <gtest/gtest.h>

#include <cmath>

#include "pelorus/nmea/json.hpp"
#include "pelorus/nmea/sentence.hpp"
#include "pelorus/nmea/stream.hpp"

using namespace pelorus::nmea;

TEST(NmeaSentence, ChecksumOfKnownSentence) {
  // From the libais corpus: !AIVDM,...*30.
  EXPECT_EQ(nmea_checksum("AIVDM,1,1,,A,15N1u<PP1FJuvSRHOE6QIwwh0HQ6,0"), 0x30);
  auto out = finish_sentence("$GPHDT,123.4,T");
  EXPECT_EQ(out, "$GPHDT,123.4,T*31\r\n");
  auto back = parse_sentence(out);
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.sentence->formatter, "HDT");
}

TEST(NmeaSentence, AddressFieldsAndTrailer) {
  auto r =
      parse_sentence("!AIVDM,1,1,,A,15N1u<PP1FJuvSRHOE6QIwwh0HQ6,0*30,d-080,S2118,t050056.00\r\n");
  ASSERT_TRUE(r.ok());
  const Sentence& s = *r.sentence;
  EXPECT_EQ(s.start, '!');
  EXPECT_EQ(s.talker, "AI");
  EXPECT_EQ(s.formatter, "VDM");
  ASSERT_EQ(s.fields.size(), 6u);
  EXPECT_EQ(s.fields[3], "A");
  EXPECT_EQ(s.fields[2], "");
  EXPECT_EQ(s.trailer, "d-080,S2118,t050056.00");
  auto p = parse_sentence("$PGRME,15.0,M,45.0,M,25.0,M*1C");
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.sentence->talker, "P");
  EXPECT_EQ(p.sentence->formatter, "GRME");
}

TEST(NmeaSentence, TagBlockFields) {
  auto r = parse_sentence(
      "\\g:1-2-1604,s:rORBCOMM008,c:1418169601,T:2014-12-10 00.00.01*37\\!AIVDM,2,1,6,A,"
      "53@o0E000001Q0CG37U8u<Tp4q@D00000000000018330400000000000000,0*63");
  ASSERT_TRUE(r.ok()) << r.rejection->detail;
  ASSERT_TRUE(r.sentence->tag_block);
  const TagBlock& tb = *r.sentence->tag_block;
  EXPECT_EQ(*tb.station, "rORBCOMM008");
  EXPECT_EQ(*tb.unix_time_s, 1418169601);
  ASSERT_TRUE(tb.group);
  EXPECT_EQ(tb.group->sentence, 1);
  EXPECT_EQ(tb.group->size, 2);
  EXPECT_EQ(tb.group->id, 1604);
}

struct BadCase {
  const char* line;
  RejectReason reason;
};

class NmeaMalformed : public ::testing::TestWithParam<BadCase> {};

TEST_P(NmeaMalformed, RejectedWithReason) {
  auto r = parse_sentence(GetParam().line);
  ASSERT_FALSE(r.ok()) << GetParam().line;
  ASSERT_TRUE(r.rejection);
  EXPECT_EQ(r.rejection->reason, GetParam().reason) << r.rejection->detail;
  EXPECT_FALSE(r.rejection->detail.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NmeaMalformed,
    ::testing::Values(BadCase{"GPHDT,123.4,T*00", RejectReason::kNoStart},
                      BadCase{"$GPHDT,123.4,T*FF", RejectReason::kBadChecksum},
                      BadCase{"$GPHDT,123.4,T*G1", RejectReason::kBadChecksum},
                      BadCase{"$GPHDT,123.4,T*1", RejectReason::kBadChecksum},
                      BadCase{"$GPHDT,123.4,T", RejectReason::kMissingChecksum},
                      BadCase{"$gphdt,123.4,T*11", RejectReason::kBadAddress},
                      BadCase{"$GP,1*0A", RejectReason::kBadAddress},
                      BadCase{"\\s:x*00\\$GPHDT,123.4,T*31", RejectReason::kTagBlockChecksum},
                      BadCase{"\\s:x*00$GPHDT,123.4,T*31", RejectReason::kBadTagBlock},
                      BadCase{"\\sx*0B\\$GPHDT,123.4,T*31", RejectReason::kBadTagBlock},
                      BadCase{"$GPHDT,12\x01.4,T*31", RejectReason::kBadCharacter},
                      BadCase{"$GPHDT,12\xc3\xa9.4,T*31", RejectReason::kBadCharacter}));

TEST(NmeaSentence, TooLongLineRejected) {
  std::string l = "$GPTXT," + std::string(2000, 'A') + "*00";
  auto r = parse_sentence(l);
  ASSERT_TRUE(r.rejection);
  EXPECT_EQ(r.rejection->reason, RejectReason::kTooLong);
}

TEST(NmeaSentence, BlankAndCommentAreNotErrors) {
  EXPECT_FALSE(parse_sentence("").ok());
  EXPECT_FALSE(parse_sentence("").rejection);
  EXPECT_FALSE(parse_sentence("   \r\n").rejection);
  EXPECT_FALSE(parse_sentence("# comment").rejection);
}

TEST(NmeaSentence, OptionalChecksumMode) {
  ParseOptions o;
  o.require_checksum = false;
  auto r = parse_sentence("$GPHDT,123.4,T", o);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.sentence->had_checksum);
}

TEST(NmeaStream, CountsPerReasonAndKeepsLineNumbers) {
  StreamDecoder d;
  d.feed_line("$GPHDT,123.4,T*00");
  d.feed_line("# comment");
  d.feed_line("$GPHDT,123.4,T");
  auto ok = d.feed_line(finish_sentence("$GPHDT,123.4,T"));
  ASSERT_EQ(ok.size(), 1u);
  EXPECT_EQ(ok[0].kind, DecodedEvent::Kind::kNav);
  EXPECT_EQ(ok[0].line, 4u);
  auto bad = d.feed_line("$GPHDT,abc,T*00");
  ASSERT_EQ(bad.size(), 1u);
  EXPECT_EQ(bad[0].kind, DecodedEvent::Kind::kRejected);
  EXPECT_EQ(bad[0].line, 5u);
  const auto& st = d.stats();
  EXPECT_EQ(st.lines, 4u);
  EXPECT_EQ(st.nav, 1u);
  EXPECT_EQ(st.rejected, 3u);
  EXPECT_EQ(st.rejected_by_reason.at("bad_checksum"), 2u);
  EXPECT_EQ(st.rejected_by_reason.at("missing_checksum"), 1u);
  auto j = bad[0].to_json();
  EXPECT_EQ(j.at("reason"), "bad_checksum");
}

// A rejected line keeps its raw bytes as evidence: control characters are
// escaped and bytes that are not UTF-8 replaced, so the line is still JSON.
TEST(NmeaStream, RejectedRawBytesStayValidJson) {
  StreamDecoder d;
  const std::string raw = std::string("$GPHDT,1\t2\"\\") + '\x01' + '\xff' + ",T*00";
  auto r = d.feed_line(raw);
  ASSERT_EQ(r.size(), 1u);
  const std::string line = dump_line(r[0].to_json());
  EXPECT_NE(line.find("\\t2\\\"\\\\\\u0001"), std::string::npos) << line;
  const Json back = Json::parse(line);
  EXPECT_EQ(back.at("input").get<std::string>(),
            raw.substr(0, raw.find('\xff')) + "\xef\xbf\xbd,T*00");
}

// NaN has no JSON form: it is written as null, never as an invalid token.
TEST(NmeaJson, NonFiniteNumbersAreNull) {
  Json j;
  j["a"] = std::nan("");
  j["b"] = 1.0;
  EXPECT_EQ(dump_line(j), R"({"a":null,"b":1.0})");
}

TEST(NmeaStream, InvalidFieldOfKnownSentenceIsRejected) {
  StreamDecoder d;
  auto r = d.feed_line(finish_sentence("$GPHDT,12x.4,T"));
  ASSERT_EQ(r.size(), 1u);
  ASSERT_EQ(r[0].kind, DecodedEvent::Kind::kRejected);
  EXPECT_EQ(r[0].rejection->reason, RejectReason::kBadField);
  EXPECT_NE(r[0].rejection->detail.find("field 1"), std::string::npos) << r[0].rejection->detail;
}

TEST(NmeaLineSplitter, SplitsAndBoundsLines) {
  LineSplitter s(16);
  std::vector<LineSplitter::Line> out;
  s.feed("$A*00\r\n$B", out);
  s.feed("*00\n" + std::string(40, 'x') + "\nrest", out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].text, "$A*00");
  EXPECT_EQ(out[1].text, "$B*00");
  EXPECT_TRUE(out[2].overflow);
  EXPECT_EQ(out[2].text.size(), 16u);
  auto tail = s.finish();
  ASSERT_TRUE(tail);
  EXPECT_EQ(tail->text, "rest");
}

TEST(NmeaLineSplitter, CarriageReturnOnlyEndsLinesToo) {
  LineSplitter s;
  std::vector<LineSplitter::Line> out;
  s.feed("$A*00\r$B*00\r", out);
  s.feed("\n$C*00\r", out);  // a CRLF split across two reads is one line end
  s.feed("\n", out);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].text, "$A*00");
  EXPECT_EQ(out[1].text, "$B*00");
  EXPECT_EQ(out[2].text, "$C*00");
  EXPECT_FALSE(s.finish());
}

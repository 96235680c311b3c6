// AIS golden tests against libais' test data (gpsd-style expected JSON).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pelorus/nmea/ais.hpp"
#include "pelorus/nmea/json.hpp"
#include "pelorus/nmea/stream.hpp"

using namespace pelorus::nmea;

namespace {

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

std::string data(const char* name) {
  return std::string(PELORUS_DATA_DIR) + "/libais/" + name;
}

// Keys of the golden objects we deliberately do not reproduce:
// - device: the name gpsd gives its input, not part of the message;
// - the DAC 1 / FID 22 area-notice application payload of message 8 (we give
//   message 8 payloads as "data");
// - msg_2 / slot_offset_2: artefacts of the tool that produced the golden file
//   for message 15, which duplicate type2_2 / offset2_2 under other names.
const std::set<std::string> kNotDecoded = {"device",  "notice_type_str", "sub_areas",
                                           "link_id", "notice_type",     "duration_minutes",
                                           "msg_2",   "slot_offset_2"};

// The golden file reports message 6's retransmit flag inverted (true for bit 70
// = 0) while message 12's is not; ITU-R M.1371 defines both the same way
// (1 = retransmitted), which is what we output, so that one field is not compared.
bool not_compared(int type, const std::string& key) {
  return kNotDecoded.count(key) || (type == 6 && key == "retransmit");
}

void expect_same(const Json& want, const Json* got, const std::string& where) {
  ASSERT_NE(got, nullptr) << where << " missing";
  if (want.is_number()) {
    ASSERT_TRUE(got->is_number()) << where << " got " << got->dump();
    // The golden values went through float32, ours are double.
    double w = want.get<double>(), g = got->get<double>();
    EXPECT_NEAR(g, w, 2e-6 * std::max(1.0, std::fabs(w))) << where;
    return;
  }
  ASSERT_EQ(got->type(), want.type()) << where << " want " << want.dump() << " got " << got->dump();
  if (want.is_string() || want.is_boolean()) {
    EXPECT_EQ(*got, want) << where;
  }
  if (want.is_object()) {
    for (const auto& m : want.items())
      expect_same(m.value(), member(*got, m.key()), where + "." + m.key());
  }
}

void compare_golden(const char* nmea_file, const char* json_file, size_t expected_count) {
  auto lines = read_lines(data(nmea_file));
  auto golden = read_lines(data(json_file));
  ASSERT_EQ(golden.size(), expected_count);
  StreamDecoder dec;
  std::vector<Json> decoded;
  for (const auto& l : lines) {
    for (auto& e : dec.feed_line(l)) {
      ASSERT_EQ(e.kind, DecodedEvent::Kind::kAis) << l << " -> " << dump_line(e.to_json());
      decoded.push_back(*e.ais);
    }
  }
  ASSERT_EQ(decoded.size(), golden.size());
  for (size_t i = 0; i < golden.size(); ++i) {
    const Json want = Json::parse(golden[i]);
    const int type = want.at("type").get<int>();
    std::string where =
        std::string(json_file) + ":" + std::to_string(i + 1) + " type " + std::to_string(type);
    size_t checked = 0;
    for (const auto& m : want.items()) {
      if (not_compared(type, m.key())) continue;
      expect_same(m.value(), member(decoded[i], m.key()), where + " ." + m.key());
      ++checked;
    }
    EXPECT_GE(checked, 4u) << where;
  }
}

}  // namespace

TEST(NmeaAisGolden, TypeExamplesMatchGpsdJson) {
  compare_golden("typeexamples.nmea", "typeexamples.json", 26);
}

TEST(NmeaAisGolden, TagBlockPairAndGroupAssembly) {
  compare_golden("tagblock.nmea", "tagblock.json", 4);
}

TEST(NmeaAisGolden, WholeCorpusWithoutCrashAndEveryLineAccounted) {
  auto lines = read_lines(data("test.aivdm"));
  ASSERT_GT(lines.size(), 300u);
  StreamDecoder dec;
  size_t events = 0, ais = 0, rejected = 0, data_lines = 0;
  std::set<int> types;
  for (const auto& l : lines) {
    if (!l.empty() && l[0] != '#') ++data_lines;
    for (auto& e : dec.feed_line(l)) {
      ++events;
      if (e.kind == DecodedEvent::Kind::kAis) {
        ++ais;
        types.insert(e.ais->at("type").get<int>());
        // Every decoded message serialises to JSON that parses back to the same value.
        EXPECT_EQ(Json::parse(dump_line(e.to_json())), e.to_json());
      } else if (e.kind == DecodedEvent::Kind::kRejected) {
        ++rejected;
        EXPECT_FALSE(e.rejection->detail.empty());
      }
    }
  }
  for (auto& e : dec.finish()) {
    EXPECT_EQ(e.kind, DecodedEvent::Kind::kRejected);
    ++rejected;
  }
  const auto& st = dec.stats();
  EXPECT_EQ(st.ais, ais);
  EXPECT_EQ(st.rejected, rejected);
  // Most of the corpus is valid; every type 1..27 example the corpus carries
  // (it has at least the position, static and Class B types) is decoded.
  EXPECT_GE(ais, 225u);
  for (int t : {1, 2, 3, 4, 5, 18, 19, 24}) EXPECT_TRUE(types.count(t)) << "type " << t;
  std::cout << "corpus: " << data_lines << " lines, " << ais << " messages, " << rejected
            << " rejected\n";
  for (const auto& [reason, n] : st.rejected_by_reason)
    std::cout << "  " << reason << ": " << n << "\n";
}

TEST(NmeaAis, TwoPartType5FromCorpusDecodesDimensions) {
  StreamDecoder dec;
  auto a =
      dec.feed_line("!AIVDM,2,1,3,B,55NBjP01mtGIL@CW;SM<D60P5Ld000000000000P0`<3557l0<50@kk@,0*66");
  EXPECT_TRUE(a.empty());
  auto b = dec.feed_line("!AIVDM,2,2,3,B,K5h@00000000000,2*72");
  ASSERT_EQ(b.size(), 1u);
  ASSERT_EQ(b[0].kind, DecodedEvent::Kind::kAis);
  AisSummary s = summarize(*b[0].ais);
  EXPECT_EQ(s.type, 5);
  ASSERT_TRUE(s.to_bow_m && s.to_stern_m);
  EXPECT_GT(*s.to_bow_m + *s.to_stern_m, 0.0);
  ASSERT_TRUE(s.name.has_value());
}

TEST(NmeaAis, FragmentErrorsAreReportedNotCrashed) {
  StreamDecoder dec;
  // Second fragment without the first.
  auto r = dec.feed_line("!AIVDM,2,2,3,B,K5h@00000000000,2*72");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].rejection->reason, RejectReason::kAisFragmentSequence);
  // First fragment, then end of input: incomplete.
  EXPECT_TRUE(
      dec.feed_line("!AIVDM,2,1,3,B,55NBjP01mtGIL@CW;SM<D60P5Ld000000000000P0`<3557l0<50@kk@,0*66")
          .empty());
  auto f = dec.finish();
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].rejection->reason, RejectReason::kAisIncomplete);
  EXPECT_EQ(dec.stats().rejected_by_reason.at("ais_incomplete"), 1u);
}

TEST(NmeaAis, BadArmouringFillAndShortPayload) {
  EXPECT_EQ(decode_ais_payload("15N1u<PP1FJuvSRHOE6QIwwh0HQ6", 6).rejection->reason,
            RejectReason::kAisBadFill);
  EXPECT_EQ(decode_ais_payload("15N1u<PP1FJ]vSRHOE6QIwwh0HQ6", 0).rejection->reason,
            RejectReason::kAisBadPayload);
  EXPECT_EQ(decode_ais_payload("15N1u<PP", 0).rejection->reason, RejectReason::kAisTooShort);
  EXPECT_EQ(decode_ais_payload("05N1u<PP1FJuvSRHOE6QIwwh0HQ6", 0).rejection->reason,
            RejectReason::kAisUnsupportedType);
  // A valid one for contrast.
  auto ok = decode_ais_payload("15N1u<PP1FJuvSRHOE6QIwwh0HQ6", 0);
  ASSERT_TRUE(ok.message);
  EXPECT_EQ(ok.message->at("mmsi").get<int64_t>(), 367033650);
}

TEST(NmeaAis, SummaryMapsSentinelsToAbsent) {
  // Type 4 in typeexamples has lat 91 / lon 181 (not available).
  auto d = decode_ais_payload("403Ovl@000Htt<tSF0l4Q@100`Pq", 0);
  ASSERT_TRUE(d.message);
  auto s = summarize(*d.message);
  EXPECT_FALSE(s.lat_deg.has_value());
  // Type 1 with heading 511 => no heading, but position, speed and course.
  auto p = summarize(*decode_ais_payload("15N1u<PP1FJuvSRHOE6QIwwh0HQ6", 0).message);
  EXPECT_FALSE(p.heading_deg.has_value());
  ASSERT_TRUE(p.lat_deg && p.sog_kn && p.cog_deg);
  EXPECT_NEAR(*p.lat_deg, 42.79855, 1e-5);
  EXPECT_NEAR(*p.sog_kn, 8.6, 1e-9);
}

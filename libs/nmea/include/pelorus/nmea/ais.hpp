// AIS (ITU-R M.1371) decoding from !AIVDM / !AIVDO sentences.
//
// Two layers: decode_ais_payload() turns one complete 6-bit armoured payload
// into a gpsd-style JSON object (field names, units and scaling as gpsd's
// "scaled" AIVDM JSON: degrees, knots, tenths converted; "not available"
// sentinels such as heading 511 or lat 91 kept as sent so consumers can tell
// them apart), and AisAssembler handles framing and multi-part assembly of
// VDM/VDO sentences, including NMEA 4.0 tag-block groups.
//
// Position, static, voyage and Class B messages (1-5, 18, 19, 24) are decoded
// completely, which is what obstacle handling needs; the other message types
// are decoded field by field as far as their fixed layout goes (binary
// application payloads of 6, 8, 17, 25, 26 are given as hex "data").
// summarize() reduces any decoded message to what a target table needs.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "pelorus/nmea/json.hpp"
#include "pelorus/nmea/sentence.hpp"

namespace pelorus::nmea {

struct AisDecode {
  std::optional<Json> message;  // object with "class":"AIS", "type", "repeat", "mmsi", ...
  std::optional<Rejection> rejection;
};

// `payload` is the armoured text, `fill_bits` 0..5 the number of pad bits of
// its last character.
AisDecode decode_ais_payload(std::string_view payload, int fill_bits);

// Adds tag-block fields the way the golden gpsd-style output does
// (tagblock_station, tagblock_timestamp, timestamp, tagblock_group, ...).
void add_tag_block_fields(const TagBlock& tb, Json& message);

// Reassembles multi-sentence messages. Fragments are matched on (sequential
// message id, channel, fragment count, talker and formatter); a tag-block group
// id, when present, is added to the key. Keeps at most kMaxPending partial
// messages (oldest dropped and reported as incomplete), so a flood of
// unfinished fragments cannot grow memory.
class AisAssembler {
 public:
  static constexpr size_t kMaxPending = 32;

  struct Result {
    std::optional<Json> message;        // a complete decoded message
    std::vector<Rejection> rejections;  // this fragment, or abandoned ones
    bool consumed = false;              // true if the sentence was a VDM/VDO
  };

  // Accepts any sentence; non-VDM/VDO ones return consumed = false.
  Result add(const Sentence& s);

  // Reports partial messages still pending (e.g. at end of file).
  std::vector<Rejection> flush();

 private:
  struct Pending {
    int total = 0;
    int next = 0;  // next expected fragment number
    std::string payload;
    std::optional<TagBlock> tag_block;
    uint64_t order = 0;
  };
  using Key = std::tuple<std::string, std::string, int, std::string, int>;
  std::map<Key, Pending> pending_;
  uint64_t counter_ = 0;
};

// The parts of any AIS message a target table uses. Sentinel values ("not
// available") are mapped to nullopt here.
struct AisSummary {
  int type = 0;
  uint32_t mmsi = 0;
  std::optional<double> lat_deg, lon_deg;
  std::optional<double> sog_kn;
  std::optional<double> cog_deg;
  std::optional<double> heading_deg;
  std::optional<double> to_bow_m, to_stern_m, to_port_m, to_starboard_m;
  std::optional<std::string> name;
  std::optional<int> nav_status;
  bool is_position = false;  // types 1-3, 9, 18, 19, 27 (and 4/11/21 fixed stations)
};
AisSummary summarize(const Json& message);

// gpsd's 6-bit text alphabet (ITU-R M.1371 Table 47, with gpsd's choice of '-'
// for 31 and '`' for 39 that the golden decodes use).
char sixbit_char(unsigned v);

}  // namespace pelorus::nmea

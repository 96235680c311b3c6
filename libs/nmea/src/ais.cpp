#include "pelorus/nmea/ais.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>

namespace pelorus::nmea {

char sixbit_char(unsigned v) {
  static constexpr char kTable[65] =
      "@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^- !\"#$%&`()*+,-./0123456789:;<=>?";
  return kTable[v & 63u];
}

namespace {

// Payload bits, MSB first. Reads past the end yield zero bits: several message
// types (15, 16, 20, 24, 26 ...) legitimately stop early, and gpsd/libais pad
// them the same way, which the golden decodes rely on.
class Bits {
 public:
  size_t size() const { return bits_.size(); }
  void push(unsigned sixbit) {
    for (int b = 5; b >= 0; --b) bits_.push_back(static_cast<uint8_t>((sixbit >> b) & 1u));
  }
  void trim(size_t n) { bits_.resize(bits_.size() >= n ? bits_.size() - n : 0); }
  uint64_t u(size_t start, size_t len) const {
    uint64_t v = 0;
    for (size_t i = 0; i < len; ++i) {
      size_t k = start + i;
      v = (v << 1) | (k < bits_.size() ? bits_[k] : 0u);
    }
    return v;
  }
  int64_t s(size_t start, size_t len) const {
    uint64_t v = u(start, len);
    if (len > 0 && (v >> (len - 1)) & 1u) return static_cast<int64_t>(v) - (int64_t{1} << len);
    return static_cast<int64_t>(v);
  }
  bool b(size_t start) const { return u(start, 1) != 0; }
  std::string text(size_t start, size_t nchars) const {
    std::string out;
    out.reserve(nchars);
    for (size_t i = 0; i < nchars; ++i)
      out.push_back(sixbit_char(static_cast<unsigned>(u(start + 6 * i, 6))));
    return out;
  }
  // Hex of bits [start, end), the last digit zero-padded like gpsd's "data".
  std::string hex(size_t start, size_t end) const {
    std::string out;
    static const char* kHex = "0123456789abcdef";
    for (size_t i = start; i < end; i += 4) {
      out.push_back(kHex[u(i, 4) & 15u]);
    }
    return out;
  }

 private:
  std::vector<uint8_t> bits_;
};

std::string trim_text(std::string s) {
  // gpsd drops '@' padding and trailing blanks of names.
  size_t at = s.find('@');
  if (at != std::string::npos) s.resize(at);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

const char* nav_status_text(unsigned v) {
  static const char* kText[16] = {"Under way using engine",
                                  "At anchor",
                                  "Not under command",
                                  "Restricted manoeuverability",
                                  "Constrained by her draught",
                                  "Moored",
                                  "Aground",
                                  "Engaged in fishing",
                                  "Under way sailing",
                                  "Reserved for HSC",
                                  "Reserved for WIG",
                                  "Reserved",
                                  "Reserved",
                                  "Reserved",
                                  "Reserved",
                                  "Not defined"};
  return kText[v & 15u];
}

const char* epfd_text(unsigned v) {
  static const char* kText[9] = {"Undefined",
                                 "GPS",
                                 "GLONASS",
                                 "Combined GPS/GLONASS",
                                 "Loran-C",
                                 "Chayka",
                                 "Integrated navigation system",
                                 "Surveyed",
                                 "Galileo"};
  return v < 9 ? kText[v] : "Undefined";
}

std::string ship_type_text(unsigned v) {
  if (v == 0) return "Not available";
  if (v < 20) return "Reserved for future use";
  static const char* kSingle[] = {"Fishing",
                                  "Towing",
                                  "Towing: length exceeds 200m or breadth exceeds 25m",
                                  "Dredging or underwater ops",
                                  "Diving ops",
                                  "Military ops",
                                  "Sailing",
                                  "Pleasure Craft",
                                  "Reserved",
                                  "Reserved"};
  static const char* kSpecial[] = {"Pilot Vessel",
                                   "Search and Rescue vessel",
                                   "Tug",
                                   "Port Tender",
                                   "Anti-pollution equipment",
                                   "Law Enforcement",
                                   "Spare - Local Vessel",
                                   "Spare - Local Vessel",
                                   "Medical Transport",
                                   "Ship according to RR Resolution No. 18"};
  if (v >= 30 && v < 40) return kSingle[v - 30];
  if (v >= 50 && v < 60) return kSpecial[v - 50];
  if (v >= 100) return "Unknown";
  const char* base = nullptr;
  switch (v / 10) {
    case 2:
      base = "Wing in ground (WIG)";
      break;
    case 4:
      base = "High speed craft (HSC)";
      break;
    case 6:
      base = "Passenger";
      break;
    case 7:
      base = "Cargo";
      break;
    case 8:
      base = "Tanker";
      break;
    default:
      base = "Other Type";
      break;
  }
  unsigned d = v % 10;
  std::string s(base);
  if (d == 0) return s + ", all ships of this type";
  if (d <= 4) return s + ", Hazardous category " + std::string(1, static_cast<char>('A' + d - 1));
  if (d <= 8) return s + ", Reserved for future use";
  return s + ", No additional information";
}

const char* station_type_text(unsigned v) {
  static const char* kText[16] = {"All types of mobiles",
                                  "Reserved for future use",
                                  "All types of Class B mobile stations",
                                  "SAR airborne mobile station",
                                  "Aid to Navigation station",
                                  "Class B shipborne mobile station (IEC62287 only)",
                                  "Regional use and inland waterways",
                                  "Regional use and inland waterways",
                                  "Regional use and inland waterways",
                                  "Regional use and inland waterways",
                                  "Reserved for future use",
                                  "Reserved for future use",
                                  "Reserved for future use",
                                  "Reserved for future use",
                                  "Reserved for future use",
                                  "Reserved for future use"};
  return kText[v & 15u];
}

const char* aid_type_text(unsigned v) {
  static const char* kText[32] = {
      "Default, Type of Aid to Navigation not specified",
      "Reference point",
      "RACON (radar transponder marking a navigation hazard)",
      "Fixed structure off shore, such as oil platforms, wind farms, rigs.",
      "Spare, Reserved for future use.",
      "Light, without sectors",
      "Light, with sectors",
      "Leading Light Front",
      "Leading Light Rear",
      "Beacon, Cardinal N",
      "Beacon, Cardinal E",
      "Beacon, Cardinal S",
      "Beacon, Cardinal W",
      "Beacon, Port hand",
      "Beacon, Starboard hand",
      "Beacon, Preferred Channel port hand",
      "Beacon, Preferred Channel starboard hand",
      "Beacon, Isolated danger",
      "Beacon, Safe water",
      "Beacon, Special mark",
      "Cardinal Mark N",
      "Cardinal Mark E",
      "Cardinal Mark S",
      "Cardinal Mark W",
      "Port hand Mark",
      "Starboard hand Mark",
      "Preferred Channel Port hand",
      "Preferred Channel Starboard hand",
      "Isolated danger",
      "Safe Water",
      "Special Mark",
      "Light Vessel / LANBY / Rigs"};
  return kText[v & 31u];
}

class Out {
 public:
  Out(Json& j, const Bits& b) : j_(j), b_(b) {}
  void u(const char* name, size_t start, size_t len) {
    j_[name] = static_cast<int64_t>(b_.u(start, len));
  }
  void s(const char* name, size_t start, size_t len) { j_[name] = b_.s(start, len); }
  void flag(const char* name, size_t start) { j_[name] = b_.b(start); }
  void scaled_u(const char* name, size_t start, size_t len, double div) {
    j_[name] = static_cast<double>(b_.u(start, len)) / div;
  }
  void scaled_s(const char* name, size_t start, size_t len, double div) {
    j_[name] = static_cast<double>(b_.s(start, len)) / div;
  }
  void name(const char* key, size_t start, size_t nchars) {
    j_[key] = trim_text(b_.text(start, nchars));
  }
  void raw_text(const char* key, size_t start, size_t nchars) { j_[key] = b_.text(start, nchars); }
  void str(const char* key, std::string v) { j_[key] = std::move(v); }
  void set(const char* key, Json v) { j_[key] = std::move(v); }
  void integer(const char* key, int64_t v) { j_[key] = v; }
  // A coded field and, under key + "_text", what the code means.
  template <class Text>
  void coded(const char* key, size_t start, size_t len, Text text) {
    unsigned v = static_cast<unsigned>(b_.u(start, len));
    integer(key, v);
    str((std::string(key) + "_text").c_str(), text(v));
  }
  uint64_t get(size_t start, size_t len) const { return b_.u(start, len); }

 private:
  Json& j_;
  const Bits& b_;
};

// Communication state of SOTDMA (19 bits starting at `at`).
void sotdma(Out& o, size_t at) {
  o.u("sync_state", at, 2);
  unsigned timeout = static_cast<unsigned>(o.get(at + 2, 3));
  o.integer("slot_timeout", timeout);
  size_t sub = at + 5;
  switch (timeout) {
    case 0:
      o.u("slot_offset", sub, 14);
      break;
    case 1:
      o.u("utc_hour", sub, 5);
      o.u("utc_min", sub + 5, 7);
      o.u("utc_spare", sub + 12, 2);
      break;
    case 2:
    case 4:
    case 6:
      o.u("slot_number", sub, 14);
      break;
    default:
      o.u("received_stations", sub, 14);
      break;
  }
}

void itdma(Out& o, size_t at) {
  o.u("sync_state", at, 2);
  o.u("slot_increment", at + 2, 13);
  o.u("slots_to_allocate", at + 15, 3);
  o.flag("keep_flag", at + 18);
}

void position_common(Out& o, size_t lon_at, size_t lat_at) {
  o.scaled_s("lon", lon_at, 28, 600000.0);
  o.scaled_s("lat", lat_at, 27, 600000.0);
}

// Speed, accuracy, position and course: one layout in types 1-3, 9, 18, 19.
void motion(Out& o, size_t speed_at) {
  o.scaled_u("speed", speed_at, 10, 10.0);
  o.flag("accuracy", speed_at + 10);
  position_common(o, speed_at + 11, speed_at + 39);
  o.scaled_u("course", speed_at + 66, 12, 10.0);
}

// The communication state of 19 bits at `at`, ITDMA or SOTDMA by a selector.
void comm_state(Out& o, bool itdma_selected, size_t at) {
  if (itdma_selected) {
    itdma(o, at);
  } else {
    sotdma(o, at);
  }
}

// Reference point for the reported position (bow, stern, port, starboard).
void dimensions(Out& o, size_t at) {
  o.u("to_bow", at, 9);
  o.u("to_stern", at + 9, 9);
  o.u("to_port", at + 18, 6);
  o.u("to_starboard", at + 24, 6);
}

void type_1_2_3(Out& o, const Bits& b, int type) {
  o.coded("status", 38, 4, nav_status_text);
  int64_t rot = b.s(42, 8);
  Json turn;
  // ROT_AIS = 4.733 * sqrt(ROT_sensor deg/min); -128 means "no turn information".
  if (rot != -128) {
    double r = static_cast<double>(rot) / 4.733;
    turn = Json(rot < 0 ? -(r * r) : r * r);
  }
  o.set("turn", std::move(turn));
  motion(o, 50);
  o.u("heading", 128, 9);
  o.u("second", 137, 6);
  o.u("maneuver", 143, 2);
  o.u("spare", 145, 3);
  o.flag("raim", 148);
  comm_state(o, type == 3, 149);
}

void type_4_11(Out& o) {
  char ts[48];
  std::snprintf(ts, sizeof ts, "%04u-%02u-%02uT%02u:%02u:%02uZ",
                static_cast<unsigned>(o.get(38, 14)), static_cast<unsigned>(o.get(52, 4)),
                static_cast<unsigned>(o.get(56, 5)), static_cast<unsigned>(o.get(61, 5)),
                static_cast<unsigned>(o.get(66, 6)), static_cast<unsigned>(o.get(72, 6)));
  o.str("timestamp", ts);
  o.flag("accuracy", 78);
  position_common(o, 79, 107);
  o.coded("epfd", 134, 4, epfd_text);
  o.u("transmission_ctl", 138, 1);
  o.u("spare", 139, 9);
  o.flag("raim", 148);
  sotdma(o, 149);
}

void type_5(Out& o) {
  o.u("ais_version", 38, 2);
  o.str("imo", std::to_string(o.get(40, 30)));
  o.name("callsign", 70, 7);
  o.name("shipname", 112, 20);
  o.coded("shiptype", 232, 8, ship_type_text);
  dimensions(o, 240);
  o.coded("epfd", 270, 4, epfd_text);
  char eta[32];
  std::snprintf(eta, sizeof eta, "%02u-%02uT%02u:%02uZ", static_cast<unsigned>(o.get(274, 4)),
                static_cast<unsigned>(o.get(278, 5)), static_cast<unsigned>(o.get(283, 5)),
                static_cast<unsigned>(o.get(288, 6)));
  o.str("eta", eta);
  o.scaled_u("draught", 294, 8, 10.0);
  o.name("destination", 302, 20);
  o.u("dte", 422, 1);
  o.u("spare", 423, 1);
}

// Text and spare bits after `start` up to the end of the message.
void trailing_text(Out& o, const Bits& b, size_t start, const char* key) {
  size_t n = b.size() > start ? (b.size() - start) / 6 : 0;
  o.raw_text(key, start, n);
  size_t rest = b.size() > start ? (b.size() - start) % 6 : 0;
  if (rest) o.u("spare2", start + 6 * n, rest);
}

void binary_data(Out& o, const Bits& b, size_t start) {
  size_t n = b.size() > start ? b.size() - start : 0;
  o.str("data", std::to_string(n) + ":" + b.hex(start, b.size()));
}

void type_6(Out& o, const Bits& b) {
  o.u("seqno", 38, 2);
  o.u("dest_mmsi", 40, 30);
  o.flag("retransmit", 70);
  o.u("spare", 71, 1);
  unsigned dac = static_cast<unsigned>(b.u(72, 10)), fid = static_cast<unsigned>(b.u(82, 6));
  o.integer("dac", dac);
  o.integer("fid", fid);
  if (dac == 1 && fid == 0) {
    // IMO text telegram (IMO Circ. 236 app. 1).
    o.flag("ack_required", 88);
    o.u("msg_seq", 89, 11);
    trailing_text(o, b, 100, "text");
  } else {
    binary_data(o, b, 88);
  }
}

void type_7_13(Out& o, const Bits& b) {
  for (int i = 0; i < 4; ++i) {
    std::string key = "mmsi" + std::to_string(i + 1);
    size_t at = 40 + 32 * static_cast<size_t>(i);
    o.integer(key.c_str(), at + 30 <= b.size() ? static_cast<int64_t>(b.u(at, 30)) : 0);
  }
}

void type_8(Out& o, const Bits& b) {
  o.u("spare", 38, 2);
  o.u("dac", 40, 10);
  o.u("fid", 50, 6);
  binary_data(o, b, 56);
}

void type_9(Out& o) {
  o.u("alt", 38, 12);
  motion(o, 50);
  o.u("second", 128, 6);
  o.u("alt_sensor", 134, 1);
  o.u("spare", 135, 7);
  o.u("dte", 142, 1);
  o.u("spare2", 143, 3);
  o.flag("assigned", 146);
  o.flag("raim", 147);
  comm_state(o, o.get(148, 1) != 0, 149);
}

void type_15(Out& o) {
  o.u("spare", 38, 2);
  o.u("mmsi1", 40, 30);
  o.u("type1_1", 70, 6);
  o.u("offset1_1", 76, 12);
  o.u("spare2", 88, 2);
  o.u("type1_2", 90, 6);
  o.u("offset1_2", 96, 12);
  o.u("spare3", 108, 2);
  o.u("mmsi2", 110, 30);
  o.u("type2_1", 140, 6);
  o.u("offset2_1", 146, 12);
  o.u("spare4", 158, 2);
  // gpsd reports the second interrogation of station 2 too, always zero.
  o.integer("type2_2", 0);
  o.integer("offset2_2", 0);
}

void type_16(Out& o, const Bits& b) {
  o.u("spare", 38, 2);
  o.u("mmsi1", 40, 30);
  o.u("offset1", 70, 12);
  o.u("increment1", 82, 10);
  if (b.size() >= 144) {
    o.u("mmsi2", 92, 30);
    o.u("offset2", 122, 12);
    o.u("increment2", 134, 10);
    if (b.size() > 144) o.u("spare2", 144, b.size() - 144);
  } else {
    o.integer("mmsi2", 0);
    o.integer("offset2", 0);
    o.integer("increment2", 0);
    if (b.size() > 92) o.u("spare2", 92, b.size() - 92);
  }
}

void type_17(Out& o, const Bits& b) {
  o.u("spare", 38, 2);
  o.scaled_s("lon", 40, 18, 600.0);
  o.scaled_s("lat", 58, 17, 600.0);
  o.u("spare2", 75, 5);
  binary_data(o, b, 80);
}

// The first 139 bits of the class B position reports 18 and 19.
void class_b_position(Out& o) {
  o.u("spare", 38, 8);
  motion(o, 46);
  o.u("heading", 124, 9);
  o.u("second", 133, 6);
}

void type_18(Out& o) {
  class_b_position(o);
  o.u("spare2", 139, 2);
  bool cs_unit = o.get(141, 1) != 0;
  o.flag("unit", 141);
  o.flag("display", 142);
  o.flag("dsc", 143);
  o.flag("band", 144);
  o.flag("msg22", 145);
  o.flag("mode", 146);
  o.flag("raim", 147);
  o.flag("cs", 148);
  if (cs_unit) {
    // Carrier-sense units send a fixed fill pattern instead of a comm state.
    o.u("commstate_cs_fill", 149, 19);
  } else {
    comm_state(o, o.get(148, 1) != 0, 149);
  }
}

void type_19(Out& o) {
  class_b_position(o);
  o.u("regional", 139, 4);
  o.name("shipname", 143, 20);
  o.coded("shiptype", 263, 8, ship_type_text);
  dimensions(o, 271);
  o.coded("epfd", 301, 4, epfd_text);
  o.flag("raim", 305);
  o.u("dte", 306, 1);
  o.flag("assigned", 307);
  o.u("spare2", 308, 4);
}

void type_20(Out& o, const Bits& b) {
  o.u("spare", 38, 2);
  for (size_t i = 0; i < 4; ++i) {
    size_t at = 40 + 30 * i;
    if (at + 30 > b.size()) break;
    std::string n = std::to_string(i + 1);
    o.u(("offset" + n).c_str(), at, 12);
    o.u(("number" + n).c_str(), at + 12, 4);
    o.u(("timeout" + n).c_str(), at + 16, 3);
    o.u(("increment" + n).c_str(), at + 19, 11);
  }
}

void type_21(Out& o, const Bits& b) {
  o.coded("aid_type", 38, 5, aid_type_text);
  std::string name = b.text(43, 20);
  if (b.size() > 272) name += b.text(272, (b.size() - 272) / 6);
  o.str("name", trim_text(name));
  o.flag("accuracy", 163);
  position_common(o, 164, 192);
  dimensions(o, 219);
  o.coded("epfd", 249, 4, epfd_text);
  o.u("second", 253, 6);
  o.flag("off_position", 259);
  o.u("regional", 260, 8);
  o.flag("raim", 268);
  o.flag("virtual_aid", 269);
  o.flag("assigned", 270);
  o.u("spare", 271, 1);
}

void type_22(Out& o) {
  o.u("spare", 38, 2);
  o.u("channel_a", 40, 12);
  o.u("channel_b", 52, 12);
  o.u("txrx", 64, 4);
  o.flag("power", 68);
  bool addressed = o.get(139, 1) != 0;
  if (addressed) {
    o.u("dest1", 69, 30);
    o.u("dest2", 101, 30);
  } else {
    o.scaled_s("ne_lon", 69, 18, 600.0);
    o.scaled_s("ne_lat", 87, 17, 600.0);
    o.scaled_s("sw_lon", 104, 18, 600.0);
    o.scaled_s("sw_lat", 122, 17, 600.0);
  }
  o.flag("addressed", 139);
  o.u("band_a", 140, 1);
  o.u("band_b", 141, 1);
  o.u("zonesize", 142, 3);
  o.u("spare2", 145, 23);
}

void type_23(Out& o) {
  o.u("spare", 38, 2);
  o.scaled_s("ne_lon", 40, 18, 600.0);
  o.scaled_s("ne_lat", 58, 17, 600.0);
  o.scaled_s("sw_lon", 75, 18, 600.0);
  o.scaled_s("sw_lat", 93, 17, 600.0);
  o.coded("stationtype", 110, 4, station_type_text);
  o.coded("shiptype", 114, 8, ship_type_text);
  o.u("spare2", 122, 22);
  o.u("txrx", 144, 2);
  o.u("interval", 146, 4);
  o.u("quiet", 150, 4);
  o.u("spare3", 154, 6);
}

void type_24(Out& o, const Bits& b) {
  unsigned part = static_cast<unsigned>(b.u(38, 2));
  o.integer("part_num", part);
  if (part == 0) {
    o.name("shipname", 40, 20);
    return;
  }
  o.coded("shiptype", 40, 8, ship_type_text);
  o.name("vendorid", 48, 3);
  o.u("model", 66, 4);
  o.u("serial", 70, 20);
  o.name("callsign", 90, 7);
  // Auxiliary craft (MMSI 98xxxxxxx) report their mother ship instead of dimensions.
  uint64_t mmsi = b.u(8, 30);
  if (mmsi / 10000000 == 98) {
    o.u("mothership_mmsi", 132, 30);
  } else {
    dimensions(o, 132);
  }
  o.u("spare", 162, 6);
}

// The addressing of the binary messages 25 and 26; returns where their data starts.
size_t binary_header(Out& o, const Bits& b) {
  bool addressed = b.b(38), structured = b.b(39);
  o.flag("addressed", 38);
  o.flag("structured", 39);
  size_t at = 40;
  if (addressed) {
    o.u("dest_mmsi", 40, 30);
    at = 70;
  }
  if (structured) {
    o.u("dac", at, 10);
    o.u("fid", at + 10, 6);
    at += 16;
  }
  return at;
}

void type_25(Out& o, const Bits& b) {
  size_t at = binary_header(o, b);
  binary_data(o, b, at);
}

void type_26(Out& o, const Bits& b) {
  size_t at = binary_header(o, b);
  // The communication state closes the message: 1 selector bit + 19 bits.
  size_t radio = b.size() >= at + 20 ? b.size() - 20 : at;
  o.str("data", std::to_string(radio > at ? radio - at : 0) + ":" + b.hex(at, radio));
  comm_state(o, b.u(radio, 1) != 0, radio + 1);
}

void type_27(Out& o) {
  o.flag("accuracy", 38);
  o.flag("raim", 39);
  o.coded("status", 40, 4, nav_status_text);
  o.scaled_s("lon", 44, 18, 600.0);
  o.scaled_s("lat", 62, 17, 600.0);
  o.u("speed", 79, 6);
  o.u("course", 85, 9);
  // Bit 94 is the position-latency flag (0 = current GNSS fix, < 5 s old);
  // gpsd-style "gnss" is true for a current GNSS position.
  o.set("gnss", Json(o.get(94, 1) == 0));
  o.u("spare", 95, 1);
}

// Bits below which a message cannot be decoded at all. Longer-than-minimum
// variable-length messages are fine; missing trailing bits read as zero.
size_t min_bits(int type) {
  switch (type) {
    case 1:
    case 2:
    case 3:
    case 4:
    case 11:
    case 9:
    case 18:
      return 149;  // all but the communication state
    case 5:
      return 420;  // some transponders drop the spare/DTE bits
    case 6:
      return 88;
    case 7:
    case 13:
      return 72;
    case 8:
      return 56;
    case 10:
      return 70;
    case 12:
      return 72;
    case 14:
      return 40;
    case 15:
      return 88;
    case 16:
      return 92;
    case 17:
      return 80;
    case 19:
      return 308;
    case 20:
      return 70;
    case 21:
      return 269;
    case 22:
      return 145;
    case 23:
      return 160;
    case 24:
      return 160;
    case 25:
      return 40;
    case 26:
      return 60;
    case 27:
      return 95;
  }
  return 38;
}

}  // namespace

AisDecode decode_ais_payload(std::string_view payload, int fill_bits) {
  AisDecode out;
  if (fill_bits < 0 || fill_bits > 5) {
    out.rejection = Rejection{RejectReason::kAisBadFill,
                              "fill bits " + std::to_string(fill_bits) + " not in 0..5"};
    return out;
  }
  if (payload.empty()) {
    out.rejection = Rejection{RejectReason::kAisTooShort, "empty payload"};
    return out;
  }
  Bits b;
  for (size_t i = 0; i < payload.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(payload[i]);
    // Armouring: '0'..'W' and '`'..'w' carry 0..63.
    if (c < '0' || c > 'w' || (c > 'W' && c < '`')) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "character '%c' at payload offset %zu is not 6-bit armoured",
                    c, i);
      out.rejection = Rejection{RejectReason::kAisBadPayload, buf};
      return out;
    }
    unsigned v = c - 48u;
    if (v > 40) v -= 8;
    b.push(v);
  }
  b.trim(static_cast<size_t>(fill_bits));
  int type = static_cast<int>(b.u(0, 6));
  if (type < 1 || type > 27) {
    out.rejection =
        Rejection{RejectReason::kAisUnsupportedType, "message type " + std::to_string(type)};
    return out;
  }
  if (b.size() < min_bits(type)) {
    out.rejection =
        Rejection{RejectReason::kAisTooShort, "type " + std::to_string(type) + " needs " +
                                                  std::to_string(min_bits(type)) + " bits, got " +
                                                  std::to_string(b.size())};
    return out;
  }
  Json j = Json::object();
  j["class"] = "AIS";
  j["type"] = type;
  j["repeat"] = static_cast<int64_t>(b.u(6, 2));
  j["mmsi"] = static_cast<int64_t>(b.u(8, 30));
  j["scaled"] = true;
  Out o(j, b);
  switch (type) {
    case 1:
    case 2:
    case 3:
      type_1_2_3(o, b, type);
      break;
    case 4:
    case 11:
      type_4_11(o);
      break;
    case 5:
      type_5(o);
      break;
    case 6:
      type_6(o, b);
      break;
    case 7:
    case 13:
      type_7_13(o, b);
      break;
    case 8:
      type_8(o, b);
      break;
    case 9:
      type_9(o);
      break;
    case 10:
      o.u("spare", 38, 2);
      o.u("dest_mmsi", 40, 30);
      o.u("spare2", 70, 2);
      break;
    case 12:
      o.u("seqno", 38, 2);
      o.u("dest_mmsi", 40, 30);
      o.flag("retransmit", 70);
      o.u("spare", 71, 1);
      trailing_text(o, b, 72, "text");
      break;
    case 14:
      o.u("spare", 38, 2);
      trailing_text(o, b, 40, "text");
      break;
    case 15:
      type_15(o);
      break;
    case 16:
      type_16(o, b);
      break;
    case 17:
      type_17(o, b);
      break;
    case 18:
      type_18(o);
      break;
    case 19:
      type_19(o);
      break;
    case 20:
      type_20(o, b);
      break;
    case 21:
      type_21(o, b);
      break;
    case 22:
      type_22(o);
      break;
    case 23:
      type_23(o);
      break;
    case 24:
      type_24(o, b);
      break;
    case 25:
      type_25(o, b);
      break;
    case 26:
      type_26(o, b);
      break;
    case 27:
      type_27(o);
      break;
  }
  out.message = std::move(j);
  return out;
}

namespace {

std::string iso_time(int64_t unix_s) {
  std::time_t t = static_cast<std::time_t>(unix_s);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d.000000Z", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec);
  return buf;
}

}  // namespace

void add_tag_block_fields(const TagBlock& tb, Json& m) {
  if (tb.time_text) m["tagblock_T"] = *tb.time_text;
  if (tb.quality) m["tagblock_q"] = *tb.quality;
  if (tb.station) m["tagblock_station"] = *tb.station;
  if (tb.destination) m["tagblock_destination"] = *tb.destination;
  if (tb.line_count) m["tagblock_line_count"] = *tb.line_count;
  if (tb.relative_time) m["tagblock_relative_time"] = *tb.relative_time;
  if (tb.text) m["tagblock_text"] = *tb.text;
  if (tb.group) {
    Json g = Json::object();
    g["sentence"] = tb.group->sentence;
    g["groupsize"] = tb.group->size;
    g["id"] = tb.group->id;
    m["tagblock_group"] = std::move(g);
  }
  if (tb.unix_time_s) {
    std::string iso = iso_time(*tb.unix_time_s);
    m["tagblock_timestamp"] = iso;
    // The receiver time stands in for a message time unless the message
    // carries its own (base station reports 4/11).
    if (!member(m, "timestamp")) m["timestamp"] = iso;
  }
}

AisAssembler::Result AisAssembler::add(const Sentence& s) {
  Result r;
  if (s.start != '!' || (s.formatter != "VDM" && s.formatter != "VDO")) return r;
  r.consumed = true;
  const auto& f = s.fields;
  auto framing = [&](std::string what) {
    r.rejections.push_back(
        Rejection{RejectReason::kAisBadFraming, s.talker + s.formatter + ": " + std::move(what)});
    return r;
  };
  if (f.size() < 6) return framing("has " + std::to_string(f.size()) + " fields, needs 6");
  auto small_int = [](const std::string& v, int lo, int hi, int& out) {
    if (v.size() != 1 || v[0] < '0' || v[0] > '9') return false;
    out = v[0] - '0';
    return out >= lo && out <= hi;
  };
  int total = 0, number = 0, fill = 0;
  if (!small_int(f[0], 1, 9, total)) return framing("fragment count '" + f[0] + "' not 1..9");
  if (!small_int(f[1], 1, total, number))
    return framing("fragment number '" + f[1] + "' not 1.." + std::to_string(total));
  if (f[2].size() > 1 || (f[2].size() == 1 && (f[2][0] < '0' || f[2][0] > '9')))
    return framing("sequential id '" + f[2] + "' not a digit");
  if (f[3].size() > 1) return framing("channel '" + f[3] + "' not a single character");
  if (!small_int(f[5], 0, 5, fill)) {
    r.rejections.push_back(Rejection{
        RejectReason::kAisBadFill, s.talker + s.formatter + ": fill bits '" + f[5] + "' not 0..5"});
    return r;
  }
  if (number < total && fill != 0) {
    // Only the last fragment may carry pad bits; some encoders still do it
    // (harmlessly) with 0 here, anything else would shift every later bit.
    r.rejections.push_back(
        Rejection{RejectReason::kAisBadFill, "fragment " + std::to_string(number) + " of " +
                                                 std::to_string(total) + " has fill bits " + f[5]});
    return r;
  }
  auto finish = [&](const std::string& payload, const std::optional<TagBlock>& tb) {
    AisDecode d = decode_ais_payload(payload, fill);
    if (d.rejection) {
      r.rejections.push_back(*d.rejection);
      return r;
    }
    if (s.formatter == "VDO") (*d.message)["own_ship"] = true;
    if (tb) add_tag_block_fields(*tb, *d.message);
    r.message = std::move(d.message);
    return r;
  };
  if (total == 1) return finish(f[4], s.tag_block);

  int group = s.tag_block && s.tag_block->group ? s.tag_block->group->id : -1;
  Key key{s.talker + s.formatter, f[2], total, f[3], group};
  auto it = pending_.find(key);
  if (number == 1) {
    if (it != pending_.end()) {
      r.rejections.push_back(
          Rejection{RejectReason::kAisIncomplete, "message " + f[2] + " on channel " + f[3] +
                                                      " restarted before fragment " +
                                                      std::to_string(it->second.next)});
      pending_.erase(it);
    }
    if (pending_.size() >= kMaxPending) {
      auto oldest = pending_.begin();
      for (auto p = pending_.begin(); p != pending_.end(); ++p) {
        if (p->second.order < oldest->second.order) oldest = p;
      }
      r.rejections.push_back(
          Rejection{RejectReason::kAisIncomplete, "too many partial messages; dropped the oldest"});
      pending_.erase(oldest);
    }
    Pending p;
    p.total = total;
    p.next = 2;
    p.payload = f[4];
    p.tag_block = s.tag_block;
    p.order = counter_++;
    pending_.emplace(key, std::move(p));
    return r;
  }
  if (it == pending_.end() || it->second.next != number) {
    std::string why = it == pending_.end() ? "no earlier fragments"
                                           : "expected fragment " + std::to_string(it->second.next);
    if (it != pending_.end()) pending_.erase(it);
    r.rejections.push_back(Rejection{RejectReason::kAisFragmentSequence,
                                     "fragment " + std::to_string(number) + " of " +
                                         std::to_string(total) + " (id '" + f[2] + "', channel '" +
                                         f[3] + "'): " + why});
    return r;
  }
  it->second.payload += f[4];
  if (it->second.payload.size() > 1000) {
    pending_.erase(it);
    r.rejections.push_back(
        Rejection{RejectReason::kAisBadFraming, "multi-part payload longer than 1000 characters"});
    return r;
  }
  if (number < total) {
    it->second.next = number + 1;
    return r;
  }
  std::string payload = std::move(it->second.payload);
  std::optional<TagBlock> tb = std::move(it->second.tag_block);
  pending_.erase(it);
  return finish(payload, tb);
}

std::vector<Rejection> AisAssembler::flush() {
  std::vector<Rejection> out;
  for (const auto& [key, p] : pending_) {
    out.push_back(Rejection{RejectReason::kAisIncomplete,
                            "message " + std::get<1>(key) + " on channel " + std::get<3>(key) +
                                " ended after fragment " + std::to_string(p.next - 1) + " of " +
                                std::to_string(p.total)});
  }
  pending_.clear();
  return out;
}

AisSummary summarize(const Json& m) {
  AisSummary s;
  auto num = [&](const char* k) -> std::optional<double> {
    const Json* v = member(m, k);
    if (!v || !v->is_number()) return std::nullopt;
    return v->get<double>();
  };
  s.type = static_cast<int>(num("type").value_or(0));
  s.mmsi = static_cast<uint32_t>(num("mmsi").value_or(0));
  switch (s.type) {
    case 1:
    case 2:
    case 3:
    case 9:
    case 18:
    case 19:
    case 27:
    case 4:
    case 11:
    case 21:
      s.is_position = true;
      break;
    default:
      break;
  }
  if (s.is_position) {
    auto lat = num("lat"), lon = num("lon");
    // 91 / 181 degrees are "not available"; anything else out of range is garbage.
    if (lat && lon && std::fabs(*lat) <= 90.0 && std::fabs(*lon) <= 180.0) {
      s.lat_deg = lat;
      s.lon_deg = lon;
    }
    auto sog = num("speed");
    bool coarse = s.type == 27;  // 1-knot / 1-degree resolution, 63 / 511 = n/a
    if (sog && (coarse ? *sog < 63.0 : *sog < 102.25)) s.sog_kn = sog;
    auto cog = num("course");
    if (cog && (coarse ? *cog < 360.0 : *cog < 359.95)) s.cog_deg = cog;
    auto hdg = num("heading");
    if (hdg && *hdg < 360.0) s.heading_deg = hdg;
    if (auto st = num("status")) s.nav_status = static_cast<int>(*st);
  }
  if (s.type == 5 || s.type == 19 || s.type == 21 || (s.type == 24 && num("part_num") == 1.0)) {
    auto a = num("to_bow"), b = num("to_stern"), c = num("to_port"), d = num("to_starboard");
    // All-zero dimensions mean "not available".
    if (a && b && c && d && (*a + *b + *c + *d) > 0) {
      s.to_bow_m = a;
      s.to_stern_m = b;
      s.to_port_m = c;
      s.to_starboard_m = d;
    }
  }
  const Json* name = member(m, s.type == 21 ? "name" : "shipname");
  if (name && name->is_string() && !name->get_ref<const std::string&>().empty())
    s.name = name->get<std::string>();
  return s;
}

}  // namespace pelorus::nmea

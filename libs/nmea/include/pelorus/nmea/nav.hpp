// Own-ship sentences in (GGA, RMC, GLL, VTG, HDT, THS, ROT, plus HDG/HDM) and
// target/own-ship sentences out (TTM, TLL, OSD).
//
// Values are kept in the units NMEA uses (degrees, knots, degrees/minute) so
// that a round trip is exact to the printed precision; conversion to SI/NED is
// the caller's job (the nmea plugins do it at the edge). Absent fields are
// std::nullopt, never a magic number. Each parser returns a Rejection naming
// the offending field index (0 = first field after the address) when a field
// is present but invalid.
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "pelorus/nmea/json.hpp"
#include "pelorus/nmea/sentence.hpp"

namespace pelorus::nmea {

// UTC time of day as sent (hhmmss.ss).
struct UtcTime {
  int hour = 0;
  int minute = 0;
  double second = 0.0;
  double seconds_of_day() const { return hour * 3600.0 + minute * 60.0 + second; }
};

struct UtcDate {
  int year = 0;  // four digits (yy < 80 => 20yy)
  int month = 0;
  int day = 0;
};

struct Gga {
  std::optional<UtcTime> time;
  std::optional<double> lat_deg;  // + north
  std::optional<double> lon_deg;  // + east
  int quality = 0;                // 0 invalid, 1 GPS, 2 DGPS, 4 RTK fixed, 5 RTK float, 6 DR...
  std::optional<int> satellites;
  std::optional<double> hdop;
  std::optional<double> altitude_m;
  std::optional<double> geoid_separation_m;
  std::optional<double> dgps_age_s;
  std::optional<std::string> dgps_station;
};

struct Rmc {
  std::optional<UtcTime> time;
  bool valid = false;  // status A
  std::optional<double> lat_deg;
  std::optional<double> lon_deg;
  std::optional<double> sog_kn;
  std::optional<double> cog_true_deg;
  std::optional<UtcDate> date;
  std::optional<double> magnetic_variation_deg;  // + east
  std::optional<char> mode;                      // A/D/E/M/S/N (NMEA 2.3+)
};

// Geographic position (GLL), common on multi-talker bridge networks.
struct Gll {
  std::optional<double> lat_deg;
  std::optional<double> lon_deg;
  std::optional<UtcTime> time;
  bool valid = false;  // status A (and mode not N)
  std::optional<char> mode;
};

struct Vtg {
  std::optional<double> cog_true_deg;
  std::optional<double> cog_magnetic_deg;
  std::optional<double> sog_kn;
  std::optional<double> sog_kmh;
  std::optional<char> mode;
};

struct Hdt {
  std::optional<double> heading_true_deg;
};

struct Ths {
  std::optional<double> heading_true_deg;
  char mode = 'V';  // A autonomous, E estimated, M manual, S simulator, V not valid
};

struct Rot {
  std::optional<double> rate_deg_per_min;  // negative = bow turns to port
  bool valid = false;
};

// Magnetic heading with optional deviation/variation (HDG) or plain (HDM).
struct Hdg {
  std::optional<double> heading_magnetic_deg;
  std::optional<double> deviation_deg;  // + east
  std::optional<double> variation_deg;  // + east
};

using NavSentence = std::variant<Gga, Rmc, Gll, Vtg, Hdt, Ths, Rot, Hdg>;

struct NavParse {
  std::optional<NavSentence> value;  // empty and no rejection: not a nav sentence
  std::optional<Rejection> rejection;
};

// Dispatches on the formatter; talker is ignored (GP, GN, HE, II, ...).
NavParse parse_nav(const Sentence& s);

// gpsd-flavoured JSON of a parsed nav sentence ({"class":"GGA", ...}).
Json nav_to_json(const Sentence& s, const NavSentence& n);

// --- Output sentences ---------------------------------------------------

// TTM — tracked target message (relative to own ship).
struct Ttm {
  int target_number = 0;   // 0..99 (NMEA 0183 4.x: 0..999 is allowed by some; we clamp to 99)
  double distance_nm = 0;  // from own ship
  double bearing_deg = 0;  // true
  double speed_kn = 0;
  double course_deg = 0;  // true
  std::optional<double> cpa_nm;
  std::optional<double> tcpa_min;  // negative = CPA in the past
  std::string name;
  char status = 'T';  // L lost, Q query (acquiring), T tracking
  bool reference = false;
  std::optional<UtcTime> time;
  char acquisition = 'A';  // A automatic, M manual, R reported
  std::string talker = "RA";
};

// TLL — target latitude/longitude.
struct Tll {
  int target_number = 0;
  double lat_deg = 0;
  double lon_deg = 0;
  std::string name;
  std::optional<UtcTime> time;
  char status = 'T';
  bool reference = false;
  std::string talker = "RA";
};

// OSD — own ship data.
struct Osd {
  std::optional<double> heading_true_deg;
  bool valid = true;
  std::optional<double> course_true_deg;
  char course_reference = 'P';  // B bottom, M manual, W water, R radar, P positioning
  std::optional<double> speed_kn;
  char speed_reference = 'P';
  std::optional<double> set_deg;
  std::optional<double> drift_kn;
  std::string talker = "RA";
};

// Full sentences including "*hh\r\n".
std::string encode(const Ttm& t);
std::string encode(const Tll& t);
std::string encode(const Osd& o);

// Latitude/longitude helpers in NMEA's ddmm.mmmm / dddmm.mmmm form.
std::optional<double> parse_latlon(std::string_view value, std::string_view hemisphere,
                                   bool is_lat);
std::string format_lat(double lat_deg, int decimals, char& hemisphere);
std::string format_lon(double lon_deg, int decimals, char& hemisphere);
std::string format_time(const UtcTime& t);

}  // namespace pelorus::nmea

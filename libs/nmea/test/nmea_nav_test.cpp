// Own-ship sentence parsing and TTM/TLL/OSD encoding round trips.
#include <gtest/gtest.h>

#include <cmath>

#include "pelorus/nmea/nav.hpp"
#include "pelorus/nmea/sentence.hpp"

using namespace pelorus::nmea;

namespace {

NavSentence nav(const std::string& line) {
  auto p = parse_sentence(line);
  EXPECT_TRUE(p.ok()) << line << ": " << (p.rejection ? p.rejection->detail : "");
  if (!p.ok()) return Hdt{};
  auto n = parse_nav(*p.sentence);
  EXPECT_TRUE(n.value) << line << ": " << (n.rejection ? n.rejection->detail : "not nav");
  return n.value ? *n.value : NavSentence{Hdt{}};
}

std::optional<Rejection> nav_error(const std::string& body) {
  auto p = parse_sentence(finish_sentence(body));
  EXPECT_TRUE(p.ok());
  return parse_nav(*p.sentence).rejection;
}

}  // namespace

TEST(NmeaNav, Gga) {
  auto g = std::get<Gga>(nav("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47"));
  ASSERT_TRUE(g.time && g.lat_deg && g.lon_deg);
  EXPECT_EQ(g.time->hour, 12);
  EXPECT_EQ(g.time->minute, 35);
  EXPECT_DOUBLE_EQ(g.time->second, 19.0);
  EXPECT_NEAR(*g.lat_deg, 48.0 + 7.038 / 60.0, 1e-12);
  EXPECT_NEAR(*g.lon_deg, 11.0 + 31.0 / 60.0, 1e-12);
  EXPECT_EQ(g.quality, 1);
  EXPECT_EQ(*g.satellites, 8);
  EXPECT_DOUBLE_EQ(*g.altitude_m, 545.4);
}

TEST(NmeaNav, RmcSouthWestAndDate) {
  auto m =
      std::get<Rmc>(nav(finish_sentence("$GNRMC,001031.50,A,3751.650,S,14507.360,W,5.5,"
                                        "271.3,130998,011.3,E,A")));
  EXPECT_TRUE(m.valid);
  EXPECT_NEAR(*m.lat_deg, -(37 + 51.65 / 60.0), 1e-12);
  EXPECT_NEAR(*m.lon_deg, -(145 + 7.36 / 60.0), 1e-12);
  EXPECT_DOUBLE_EQ(*m.sog_kn, 5.5);
  EXPECT_DOUBLE_EQ(*m.cog_true_deg, 271.3);
  EXPECT_EQ(m.date->year, 1998);
  EXPECT_EQ(m.date->month, 9);
  EXPECT_EQ(m.date->day, 13);
  EXPECT_DOUBLE_EQ(*m.magnetic_variation_deg, 11.3);
  EXPECT_EQ(*m.mode, 'A');
  auto v = std::get<Rmc>(nav(finish_sentence("$GPRMC,,V,,,,,,,,,,N")));
  EXPECT_FALSE(v.valid);
  EXPECT_FALSE(v.lat_deg);
}

TEST(NmeaNav, Gll) {
  auto g = std::get<Gll>(nav(finish_sentence("$CHGLL,5310.7400,N,00426.4530,W,101530.00,A,A")));
  EXPECT_TRUE(g.valid);
  EXPECT_NEAR(*g.lat_deg, 53 + 10.74 / 60.0, 1e-12);
  EXPECT_NEAR(*g.lon_deg, -(4 + 26.453 / 60.0), 1e-12);
  EXPECT_EQ(g.time->hour, 10);
  auto v = std::get<Gll>(nav(finish_sentence("$CHGLL,5310.7400,N,00426.4530,W,101530.00,V,N")));
  EXPECT_FALSE(v.valid);
}

TEST(NmeaNav, VtgBothForms) {
  auto v = std::get<Vtg>(nav("$GPVTG,054.7,T,034.4,M,005.5,N,010.2,K*48"));
  EXPECT_DOUBLE_EQ(*v.cog_true_deg, 54.7);
  EXPECT_DOUBLE_EQ(*v.sog_kn, 5.5);
  auto o = std::get<Vtg>(nav(finish_sentence("$GPVTG,054.7,034.4,005.5,010.2")));
  EXPECT_DOUBLE_EQ(*o.cog_true_deg, 54.7);
  EXPECT_DOUBLE_EQ(*o.sog_kmh, 10.2);
}

TEST(NmeaNav, HeadingAndRate) {
  EXPECT_DOUBLE_EQ(*std::get<Hdt>(nav(finish_sentence("$HEHDT,274.07,T"))).heading_true_deg,
                   274.07);
  auto t = std::get<Ths>(nav(finish_sentence("$HETHS,12.5,A")));
  EXPECT_DOUBLE_EQ(*t.heading_true_deg, 12.5);
  EXPECT_EQ(t.mode, 'A');
  auto r = std::get<Rot>(nav(finish_sentence("$HEROT,-3.5,A")));
  EXPECT_DOUBLE_EQ(*r.rate_deg_per_min, -3.5);
  EXPECT_TRUE(r.valid);
  auto h = std::get<Hdg>(nav(finish_sentence("$HCHDG,101.1,,,7.1,W")));
  EXPECT_DOUBLE_EQ(*h.heading_magnetic_deg, 101.1);
  EXPECT_DOUBLE_EQ(*h.variation_deg, -7.1);
}

TEST(NmeaNav, InvalidFieldsNamed) {
  auto e = nav_error("$GPGGA,123519,4807.038,X,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason, RejectReason::kBadField);
  EXPECT_NE(e->detail.find("field 2"), std::string::npos) << e->detail;
  e = nav_error("$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,2303");
  ASSERT_TRUE(e);
  EXPECT_NE(e->detail.find("field 9"), std::string::npos) << e->detail;
  e = nav_error("$GPRMC,12:35:19,A,4807.038,N,01131.000,E,022.4,084.4,230394");
  ASSERT_TRUE(e);
  e = nav_error("$HETHS,12.5,Q");
  ASSERT_TRUE(e);
  e = nav_error("$GPGGA,123519,4867.038,N,01131.000,E,1");  // 67 minutes
  ASSERT_TRUE(e);
  e = nav_error("$GPRMC,123519,A");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->reason, RejectReason::kMissingField);
}

TEST(NmeaEncode, TtmRoundTrip) {
  Ttm t;
  t.target_number = 7;
  t.distance_nm = 1.2345;
  t.bearing_deg = -10.0;  // wraps to 350
  t.speed_kn = 12.34;
  t.course_deg = 725.0;  // wraps to 5
  t.cpa_nm = 0.25;
  t.tcpa_min = -3.25;
  t.name = "TRK,7*";  // reserved characters dropped
  t.status = 'T';
  t.time = UtcTime{1, 2, 3.456};
  std::string s = encode(t);
  auto p = parse_sentence(s);
  ASSERT_TRUE(p.ok()) << s;
  EXPECT_EQ(p.sentence->talker, "RA");
  EXPECT_EQ(p.sentence->formatter, "TTM");
  const auto& f = p.sentence->fields;
  ASSERT_EQ(f.size(), 15u) << s;
  EXPECT_EQ(f[0], "07");
  EXPECT_EQ(f[1], "1.234");
  EXPECT_EQ(f[2], "350.0");
  EXPECT_EQ(f[3], "T");
  EXPECT_EQ(f[4], "12.3");
  EXPECT_EQ(f[5], "5.0");
  EXPECT_EQ(f[7], "0.250");
  EXPECT_EQ(f[8], "-3.2");
  EXPECT_EQ(f[9], "N");
  EXPECT_EQ(f[10], "TRK7");
  EXPECT_EQ(f[11], "T");
  EXPECT_EQ(f[13], "010203.46");
  EXPECT_EQ(f[14], "A");
}

TEST(NmeaEncode, TllRoundTripThroughLatLonParser) {
  for (double lat : {63.4305, -33.8568, 0.0, 89.99999}) {
    for (double lon : {10.3951, -151.2153, 179.99999, -0.00001}) {
      Tll t;
      t.target_number = 42;
      t.lat_deg = lat;
      t.lon_deg = lon;
      t.name = "A";
      std::string s = encode(t);
      auto p = parse_sentence(s);
      ASSERT_TRUE(p.ok()) << s;
      const auto& f = p.sentence->fields;
      ASSERT_EQ(f.size(), 9u);
      auto la = parse_latlon(f[1], f[2], true);
      auto lo = parse_latlon(f[3], f[4], false);
      ASSERT_TRUE(la && lo) << s;
      // 4 decimals of minutes = 1.7e-6 deg.
      EXPECT_NEAR(*la, lat, 1e-6) << s;
      EXPECT_NEAR(*lo, lon, 1e-6) << s;
    }
  }
}

TEST(NmeaEncode, OsdRoundTrip) {
  Osd o;
  o.heading_true_deg = 359.99;  // rounds to 360.0 -> printed as 0.0
  o.course_true_deg = 10.04;
  o.speed_kn = 6.0;
  std::string s = encode(o);
  auto p = parse_sentence(s);
  ASSERT_TRUE(p.ok()) << s;
  const auto& f = p.sentence->fields;
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f[0], "0.0");
  EXPECT_EQ(f[1], "A");
  EXPECT_EQ(f[2], "10.0");
  EXPECT_EQ(f[3], "P");
  EXPECT_EQ(f[4], "6.0");
  EXPECT_EQ(f[6], "");
  EXPECT_EQ(f[8], "N");
}

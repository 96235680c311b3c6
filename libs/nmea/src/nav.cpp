#include "pelorus/nmea/nav.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pelorus::nmea {

namespace {

Rejection bad_field(const Sentence& s, size_t index, const char* what) {
  const std::string& v = index < s.fields.size() ? s.fields[index] : std::string();
  return Rejection{
      RejectReason::kBadField,
      s.talker + s.formatter + " field " + std::to_string(index + 1) + " ('" + v + "'): " + what};
}

// Strict decimal number: digits, one optional '.', optional leading sign.
bool to_double(std::string_view v, double& out) {
  if (v.empty()) return false;
  size_t i = 0;
  if (v[0] == '-' || v[0] == '+') i = 1;
  bool digit = false, dot = false;
  for (; i < v.size(); ++i) {
    if (v[i] >= '0' && v[i] <= '9') {
      digit = true;
    } else if (v[i] == '.' && !dot) {
      dot = true;
    } else {
      return false;
    }
  }
  if (!digit) return false;
  std::string tmp(v);
  out = std::strtod(tmp.c_str(), nullptr);
  return std::isfinite(out);
}

class Reader {
 public:
  explicit Reader(const Sentence& s) : s_(s) {}
  const std::string& raw(size_t i) const {
    static const std::string empty;
    return i < s_.fields.size() ? s_.fields[i] : empty;
  }
  // Empty field => nullopt; garbage => error.
  std::optional<double> num(size_t i) {
    const std::string& v = raw(i);
    if (v.empty()) return std::nullopt;
    double d = 0;
    if (!to_double(v, d)) fail(i, "not a number");
    return d;
  }
  std::optional<double> num_range(size_t i, double lo, double hi) {
    auto v = num(i);
    if (v && (*v < lo || *v > hi)) {
      fail(i, "out of range");
      return std::nullopt;
    }
    return v;
  }
  std::optional<int> integer(size_t i) {
    const std::string& v = raw(i);
    if (v.empty()) return std::nullopt;
    int x = 0;
    auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    if (r.ec != std::errc() || r.ptr != v.data() + v.size()) fail(i, "not an integer");
    return x;
  }
  std::optional<UtcTime> time(size_t i) {
    const std::string& v = raw(i);
    if (v.empty()) return std::nullopt;
    double d = 0;
    bool digits = v.size() >= 6;
    for (size_t k = 0; digits && k < 6; ++k) digits = v[k] >= '0' && v[k] <= '9';
    if (!digits || !to_double(v, d)) {
      fail(i, "time is not hhmmss[.ss]");
      return std::nullopt;
    }
    UtcTime t;
    t.hour = (v[0] - '0') * 10 + (v[1] - '0');
    t.minute = (v[2] - '0') * 10 + (v[3] - '0');
    t.second = std::strtod(v.c_str() + 4, nullptr);
    if (t.hour > 23 || t.minute > 59 || t.second >= 61.0) {
      fail(i, "time out of range");
      return std::nullopt;
    }
    return t;
  }
  std::optional<double> latlon(size_t i, bool is_lat) {
    const std::string& v = raw(i);
    const std::string& h = raw(i + 1);
    if (v.empty() && h.empty()) return std::nullopt;
    auto r = parse_latlon(v, h, is_lat);
    if (!r) fail(i, is_lat ? "latitude is not ddmm.mmm,N|S" : "longitude is not dddmm.mmm,E|W");
    return r;
  }
  std::optional<char> ch(size_t i) {
    const std::string& v = raw(i);
    if (v.empty()) return std::nullopt;
    if (v.size() != 1) fail(i, "expected a single character");
    return v[0];
  }
  // A status field: true for 'A' (valid), false for 'V' or empty, anything else an error.
  bool status_valid(size_t i) {
    auto st = ch(i);
    if (st && *st != 'A' && *st != 'V') fail(i, "status is not A or V");
    return st && *st == 'A';
  }
  void require(size_t n) {
    if (s_.fields.size() < n && !error) {
      error = Rejection{RejectReason::kMissingField, s_.talker + s_.formatter + " has " +
                                                         std::to_string(s_.fields.size()) +
                                                         " fields, needs " + std::to_string(n)};
    }
  }
  void fail(size_t i, const char* what) {
    if (!error) error = bad_field(s_, i, what);
  }
  std::optional<Rejection> error;

 private:
  const Sentence& s_;
};

template <class T>
NavParse finish(Reader& r, T value) {
  NavParse p;
  if (r.error) {
    p.rejection = r.error;
  } else {
    p.value = std::move(value);
  }
  return p;
}

double signed_dir(double v, const std::optional<char>& dir, char negative) {
  return dir && *dir == negative ? -v : v;
}

}  // namespace

std::optional<double> parse_latlon(std::string_view value, std::string_view hemisphere,
                                   bool is_lat) {
  double raw = 0;
  if (!to_double(value, raw) || raw < 0 || hemisphere.size() != 1) return std::nullopt;
  double deg = std::floor(raw / 100.0);
  double min = raw - deg * 100.0;
  if (min >= 60.0) return std::nullopt;
  double v = deg + min / 60.0;
  char h = hemisphere[0];
  if (is_lat) {
    if (h != 'N' && h != 'S') return std::nullopt;
    if (v > 90.0) return std::nullopt;
    return h == 'S' ? -v : v;
  }
  if (h != 'E' && h != 'W') return std::nullopt;
  if (v > 180.0) return std::nullopt;
  return h == 'W' ? -v : v;
}

NavParse parse_nav(const Sentence& s) {
  Reader r(s);
  const std::string& f = s.formatter;
  if (s.start != '$') return {};
  if (f == "GGA") {
    r.require(6);
    Gga g;
    g.time = r.time(0);
    g.lat_deg = r.latlon(1, true);
    g.lon_deg = r.latlon(3, false);
    g.quality = r.integer(5).value_or(0);
    g.satellites = r.integer(6);
    g.hdop = r.num(7);
    g.altitude_m = r.num(8);
    g.geoid_separation_m = r.num(10);
    g.dgps_age_s = r.num(12);
    if (!r.raw(13).empty()) g.dgps_station = r.raw(13);
    return finish(r, g);
  }
  if (f == "RMC") {
    r.require(9);
    Rmc m;
    m.time = r.time(0);
    m.valid = r.status_valid(1);
    m.lat_deg = r.latlon(2, true);
    m.lon_deg = r.latlon(4, false);
    m.sog_kn = r.num_range(6, 0, 1e4);
    m.cog_true_deg = r.num_range(7, -360, 360);
    const std::string& d = r.raw(8);
    if (!d.empty()) {
      int v = 0;
      auto res = std::from_chars(d.data(), d.data() + d.size(), v);
      if (d.size() != 6 || res.ec != std::errc() || res.ptr != d.data() + d.size()) {
        r.fail(8, "date is not ddmmyy");
      } else {
        UtcDate date{v % 100, (v / 100) % 100, v / 10000};
        date.year += date.year < 80 ? 2000 : 1900;
        if (date.month < 1 || date.month > 12 || date.day < 1 || date.day > 31) {
          r.fail(8, "date out of range");
        } else {
          m.date = date;
        }
      }
    }
    if (auto mv = r.num(9)) m.magnetic_variation_deg = signed_dir(*mv, r.ch(10), 'W');
    m.mode = r.ch(11);
    if (m.mode == 'N') m.valid = false;  // NMEA 2.3: mode N = data not valid
    return finish(r, m);
  }
  if (f == "GLL") {
    r.require(6);
    Gll g;
    g.lat_deg = r.latlon(0, true);
    g.lon_deg = r.latlon(2, false);
    g.time = r.time(4);
    const bool status_ok = r.status_valid(5);
    g.mode = r.ch(6);
    g.valid = status_ok && g.mode != 'N';
    return finish(r, g);
  }
  if (f == "VTG") {
    Vtg v;
    if (s.fields.size() >= 8 && (s.fields[1] == "T" || s.fields[1].empty())) {
      v.cog_true_deg = r.num_range(0, -360, 360);
      v.cog_magnetic_deg = r.num_range(2, -360, 360);
      v.sog_kn = r.num_range(4, 0, 1e4);
      v.sog_kmh = r.num_range(6, 0, 2e4);
      v.mode = r.ch(8);
    } else {
      // Pre-2.3 form without unit letters: cog T, cog M, sog kn, sog km/h.
      r.require(4);
      v.cog_true_deg = r.num_range(0, -360, 360);
      v.cog_magnetic_deg = r.num_range(1, -360, 360);
      v.sog_kn = r.num_range(2, 0, 1e4);
      v.sog_kmh = r.num_range(3, 0, 2e4);
    }
    return finish(r, v);
  }
  if (f == "HDT") {
    r.require(1);
    Hdt h;
    h.heading_true_deg = r.num_range(0, -360, 360);
    return finish(r, h);
  }
  if (f == "THS") {
    r.require(2);
    Ths t;
    t.heading_true_deg = r.num_range(0, -360, 360);
    auto m = r.ch(1);
    t.mode = m.value_or('V');
    if (t.mode != 'A' && t.mode != 'E' && t.mode != 'M' && t.mode != 'S' && t.mode != 'V')
      r.fail(1, "mode is not A/E/M/S/V");
    return finish(r, t);
  }
  if (f == "ROT") {
    r.require(2);
    Rot t;
    t.rate_deg_per_min = r.num(0);
    t.valid = r.status_valid(1);
    return finish(r, t);
  }
  if (f == "HDG") {
    r.require(1);
    Hdg h;
    h.heading_magnetic_deg = r.num_range(0, -360, 360);
    if (auto d = r.num(1)) h.deviation_deg = signed_dir(*d, r.ch(2), 'W');
    if (auto v = r.num(3)) h.variation_deg = signed_dir(*v, r.ch(4), 'W');
    return finish(r, h);
  }
  if (f == "HDM") {
    r.require(1);
    Hdg h;
    h.heading_magnetic_deg = r.num_range(0, -360, 360);
    return finish(r, h);
  }
  return {};
}

namespace {

void put_opt(Json& j, const char* key, const std::optional<double>& v) {
  if (v) j[key] = *v;
}

std::string time_string(const UtcTime& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02d:%02d:%06.3f", t.hour, t.minute, t.second);
  return buf;
}

}  // namespace

Json nav_to_json(const Sentence& s, const NavSentence& n) {
  Json j = Json::object();
  j["class"] = s.formatter;
  j["talker"] = s.talker;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Gga>) {
          if (v.time) j["time"] = time_string(*v.time);
          put_opt(j, "lat", v.lat_deg);
          put_opt(j, "lon", v.lon_deg);
          j["quality"] = v.quality;
          if (v.satellites) j["satellites"] = *v.satellites;
          put_opt(j, "hdop", v.hdop);
          put_opt(j, "alt", v.altitude_m);
          put_opt(j, "geoid_sep", v.geoid_separation_m);
        } else if constexpr (std::is_same_v<T, Rmc>) {
          if (v.time) j["time"] = time_string(*v.time);
          if (v.date) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", v.date->year, v.date->month,
                          v.date->day);
            j["date"] = buf;
          }
          j["valid"] = v.valid;
          put_opt(j, "lat", v.lat_deg);
          put_opt(j, "lon", v.lon_deg);
          put_opt(j, "speed", v.sog_kn);
          put_opt(j, "course", v.cog_true_deg);
          put_opt(j, "magvar", v.magnetic_variation_deg);
          if (v.mode) j["mode"] = std::string(1, *v.mode);
        } else if constexpr (std::is_same_v<T, Gll>) {
          if (v.time) j["time"] = time_string(*v.time);
          j["valid"] = v.valid;
          put_opt(j, "lat", v.lat_deg);
          put_opt(j, "lon", v.lon_deg);
          if (v.mode) j["mode"] = std::string(1, *v.mode);
        } else if constexpr (std::is_same_v<T, Vtg>) {
          put_opt(j, "course", v.cog_true_deg);
          put_opt(j, "course_magnetic", v.cog_magnetic_deg);
          put_opt(j, "speed", v.sog_kn);
          put_opt(j, "speed_kmh", v.sog_kmh);
          if (v.mode) j["mode"] = std::string(1, *v.mode);
        } else if constexpr (std::is_same_v<T, Hdt>) {
          put_opt(j, "heading", v.heading_true_deg);
        } else if constexpr (std::is_same_v<T, Ths>) {
          put_opt(j, "heading", v.heading_true_deg);
          j["mode"] = std::string(1, v.mode);
        } else if constexpr (std::is_same_v<T, Rot>) {
          put_opt(j, "rot", v.rate_deg_per_min);
          j["valid"] = v.valid;
        } else if constexpr (std::is_same_v<T, Hdg>) {
          put_opt(j, "heading_magnetic", v.heading_magnetic_deg);
          put_opt(j, "deviation", v.deviation_deg);
          put_opt(j, "variation", v.variation_deg);
        }
      },
      n);
  return j;
}

// --- Encoding ---------------------------------------------------------------

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  // "-0.0" reads badly and some plotters reject it.
  std::string s(buf);
  if (s[0] == '-' && std::strtod(s.c_str(), nullptr) == 0.0) s.erase(0, 1);
  return s;
}

double wrap360(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0) d += 360.0;
  // fmod can round up to exactly 360 after printing; keep [0, 360).
  if (d >= 359.95) d = 0.0;
  return d;
}

int clamp_target(int n) {
  return n < 0 ? 0 : (n > 99 ? 99 : n);
}

// Names go into a comma-separated sentence: drop the characters NMEA reserves.
std::string clean_name(const std::string& in) {
  std::string out;
  for (char c : in) {
    if (c == ',' || c == '*' || c == '$' || c == '!' || c == '\\' || c == '^' || c == '~' ||
        static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e)
      continue;
    out.push_back(c);
  }
  return out;
}

std::string talker2(const std::string& t) {
  return t.size() == 2 ? t : std::string("RA");
}

}  // namespace

std::string format_time(const UtcTime& t) {
  char buf[32];
  int cs = static_cast<int>(std::lround(t.second * 100.0));
  int sec = cs / 100, frac = cs % 100;
  std::snprintf(buf, sizeof buf, "%02d%02d%02d.%02d", t.hour, t.minute, sec, frac);
  return buf;
}

namespace {
// ddmm.mmm (deg_digits = 2, latitude) or dddmm.mmm (3, longitude) with the minutes rounded to
// `decimals`, carrying into the degrees at 60'.
std::string format_deg_min(double value_deg, int decimals, int deg_digits, char positive,
                           char negative, char& hemisphere) {
  hemisphere = value_deg < 0 ? negative : positive;
  double a = std::fabs(value_deg);
  int deg = static_cast<int>(a);
  double min = (a - deg) * 60.0;
  double scale = std::pow(10.0, decimals);
  min = std::round(min * scale) / scale;
  if (min >= 60.0) {
    min -= 60.0;
    ++deg;
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%0*d%0*.*f", deg_digits, deg, decimals + 3, decimals, min);
  return buf;
}
}  // namespace

std::string format_lat(double lat_deg, int decimals, char& hemisphere) {
  return format_deg_min(lat_deg, decimals, 2, 'N', 'S', hemisphere);
}

std::string format_lon(double lon_deg, int decimals, char& hemisphere) {
  return format_deg_min(lon_deg, decimals, 3, 'E', 'W', hemisphere);
}

std::string encode(const Ttm& t) {
  std::string b = "$" + talker2(t.talker) + "TTM,";
  char num[8];
  std::snprintf(num, sizeof num, "%02d", clamp_target(t.target_number));
  b += num;
  b += "," + fixed(t.distance_nm, 3);
  b += "," + fixed(wrap360(t.bearing_deg), 1) + ",T";
  b += "," + fixed(t.speed_kn, 1);
  b += "," + fixed(wrap360(t.course_deg), 1) + ",T";
  b += "," + (t.cpa_nm ? fixed(*t.cpa_nm, 3) : std::string());
  b += "," + (t.tcpa_min ? fixed(*t.tcpa_min, 1) : std::string());
  b += ",N";
  b += "," + clean_name(t.name);
  b += ",";
  b.push_back(t.status);
  b += t.reference ? ",R" : ",";
  b += "," + (t.time ? format_time(*t.time) : std::string());
  b += ",";
  b.push_back(t.acquisition);
  return finish_sentence(b);
}

std::string encode(const Tll& t) {
  std::string b = "$" + talker2(t.talker) + "TLL,";
  char num[8];
  std::snprintf(num, sizeof num, "%02d", clamp_target(t.target_number));
  b += num;
  char ns = 'N', ew = 'E';
  std::string lat = format_lat(t.lat_deg, 4, ns);
  std::string lon = format_lon(t.lon_deg, 4, ew);
  b += "," + lat + "," + std::string(1, ns) + "," + lon + "," + std::string(1, ew);
  b += "," + clean_name(t.name);
  b += "," + (t.time ? format_time(*t.time) : std::string());
  b += ",";
  b.push_back(t.status);
  b += t.reference ? ",R" : ",";
  return finish_sentence(b);
}

std::string encode(const Osd& o) {
  std::string b = "$" + talker2(o.talker) + "OSD,";
  b += o.heading_true_deg ? fixed(wrap360(*o.heading_true_deg), 1) : std::string();
  b += o.valid ? ",A" : ",V";
  b += "," + (o.course_true_deg ? fixed(wrap360(*o.course_true_deg), 1) : std::string());
  b += ",";
  b.push_back(o.course_reference);
  b += "," + (o.speed_kn ? fixed(*o.speed_kn, 1) : std::string());
  b += ",";
  b.push_back(o.speed_reference);
  b += "," + (o.set_deg ? fixed(wrap360(*o.set_deg), 1) : std::string());
  b += "," + (o.drift_kn ? fixed(*o.drift_kn, 1) : std::string());
  b += ",N";
  return finish_sentence(b);
}

}  // namespace pelorus::nmea

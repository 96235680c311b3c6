#include "pelorus/radar_simrad/halo.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace pelorus::radar_simrad {
namespace {

uint16_t le16(const uint8_t* p) {
  return uint16_t(p[0] | (p[1] << 8));
}
void put16(uint8_t* p, uint16_t v) {
  p[0] = uint8_t(v);
  p[1] = uint8_t(v >> 8);
}

constexpr uint8_t kInfoMarker[8] = {'N', 'K', 'O', 'E', 0x00, 0x01, 0x90, 0x02};
constexpr uint8_t kSpeedMarker[6] = {0x01, 0xD3, 0x01, 0x00, 0x00, 0x00};

Datagram info_packet(uint8_t sub0, uint8_t sub1, uint16_t counter, uint64_t epoch_ms) {
  Datagram d(kHaloInfoLen, 0);
  std::memcpy(d.data(), kInfoMarker, sizeof kInfoMarker);
  d[8] = uint8_t(counter >> 8);
  d[9] = uint8_t(counter);
  d[36] = sub0, d[37] = sub1, d[38] = 0x01, d[39] = 0x00;
  for (int i = 0; i < 8; ++i) d[40 + i] = uint8_t(epoch_ms >> (8 * i));
  d[51] = 0x02;  // constant 2 in every captured packet
  return d;
}

}  // namespace

const char* doppler_mode_name(DopplerMode m) {
  switch (m) {
    case DopplerMode::kBoth:
      return "both";
    case DopplerMode::kApproaching:
      return "approaching";
    default:
      return "off";
  }
}

DopplerMode doppler_mode_from_code(uint8_t code) {
  return code == 1 ? DopplerMode::kBoth : code == 2 ? DopplerMode::kApproaching : DopplerMode::kOff;
}

const char* doppler_class_name(DopplerClass c) {
  switch (c) {
    case DopplerClass::kApproaching:
      return "approaching";
    case DopplerClass::kReceding:
      return "receding";
    default:
      return "none";
  }
}

std::optional<Reject> decode_halo_info(std::span<const uint8_t> d, HaloNavPacket& out) {
  out = HaloNavPacket{};
  if (d.size() < sizeof kInfoMarker) return Reject::kShortDatagram;
  if (std::memcmp(d.data(), kInfoMarker, sizeof kInfoMarker) != 0) return Reject::kNavMarker;
  if (d.size() != kHaloInfoLen) return Reject::kNavLength;
  const uint8_t* p = d.data();
  out.counter = uint16_t((p[8] << 8) | p[9]);
  for (int i = 0; i < 8; ++i) out.epoch_ms |= uint64_t(p[40 + i]) << (8 * i);
  if (p[36] == 0x12 && p[37] == 0xF1) {
    out.kind = HaloNavPacket::Kind::kHeading;
    out.heading_raw = int16_t(le16(p + 65));
  } else if (p[36] == 0x02 && p[37] == 0xF8) {
    out.kind = HaloNavPacket::Kind::kNavigation;
    out.cog_raw = le16(p + 66);
    out.sog_raw = le16(p + 68);
  }
  return std::nullopt;
}

std::optional<Reject> decode_halo_speed(std::span<const uint8_t> d, HaloNavPacket& out) {
  out = HaloNavPacket{};
  if (d.size() < sizeof kSpeedMarker) return Reject::kShortDatagram;
  if (std::memcmp(d.data(), kSpeedMarker, sizeof kSpeedMarker) != 0) return Reject::kNavMarker;
  if (d.size() != kHaloSpeedLen) return Reject::kNavLength;
  out.kind = HaloNavPacket::Kind::kSpeed;
  out.sog_raw = le16(d.data() + 6);
  out.cog_raw = le16(d.data() + 14);
  return std::nullopt;
}

Datagram encode_halo_heading(double heading_deg, uint16_t counter, uint64_t epoch_ms) {
  Datagram d = info_packet(0x12, 0xF1, counter, epoch_ms);
  double h = std::isfinite(heading_deg) ? std::fmod(heading_deg, 360.0) : 0.0;
  if (h < 0) h += 360.0;
  d[64] = 0xFF;
  put16(d.data() + 65, uint16_t(std::lround(h * 10.0) % 3600));
  return d;
}

Datagram encode_halo_navigation(double cog_deg, double sog_mps, uint16_t counter,
                                uint64_t epoch_ms) {
  Datagram d = info_packet(0x02, 0xF8, counter, epoch_ms);
  double c = std::isfinite(cog_deg) ? std::fmod(cog_deg, 360.0) : 0.0;
  if (c < 0) c += 360.0;
  put16(d.data() + 66, uint16_t(std::lround(c * 63488.0 / 360.0) % 63488));
  const double s = std::isfinite(sog_mps) ? std::clamp(sog_mps, 0.0, 655.0) : 0.0;
  put16(d.data() + 68, uint16_t(std::lround(s * 100.0)));
  return d;
}

Datagram encode_halo_advanced_report(DopplerMode mode, uint16_t speed_cms, uint8_t scan_speed) {
  Datagram d(22, 0);
  d[0] = 0x08;
  d[1] = 0xC4;
  d[4] = scan_speed;
  d[18] = uint8_t(mode);
  put16(d.data() + 19, std::min(speed_cms, kDopplerSpeedMaxCms));
  return d;
}

Datagram encode_halo_name_report(const std::string& name, std::span<const Report::Sector> sectors) {
  Datagram d(74, 0);
  d[0] = 0x06;
  d[1] = 0xC4;
  std::memcpy(d.data() + 6, name.data(), std::min<size_t>(name.size(), 30));
  for (size_t i = 0; i < std::min<size_t>(4, sectors.size()); ++i) {
    uint8_t* z = d.data() + 42 + 5 * i;
    z[0] = sectors[i].enabled ? 1 : 0;
    put16(z + 1, sectors[i].start_ddeg);
    put16(z + 3, sectors[i].end_ddeg);
  }
  return d;
}

Datagram encode_model_report(uint8_t type_code) {
  Datagram d(129, 0);
  d[0] = 0x03;
  d[1] = 0xC4;
  d[2] = type_code;
  return d;
}

const char* halo_mode_name(HaloMode m) {
  switch (m) {
    case HaloMode::kCustom:
      return "custom";
    case HaloMode::kHarbour:
      return "harbour";
    case HaloMode::kOffshore:
      return "offshore";
    case HaloMode::kWeather:
      return "weather";
    case HaloMode::kBird:
      return "bird";
  }
  return "?";
}

std::optional<HaloMode> parse_halo_mode(const std::string& s) {
  for (HaloMode m : {HaloMode::kCustom, HaloMode::kHarbour, HaloMode::kOffshore, HaloMode::kWeather,
                     HaloMode::kBird})
    if (s == halo_mode_name(m)) return m;
  return std::nullopt;
}

Datagram cmd_halo_mode(HaloMode m) {
  return Datagram{0x10, 0xC1, uint8_t(m)};
}

std::vector<Datagram> cmd_halo_sea(bool automatic, int value) {
  if (automatic) {
    const int v = std::clamp(value, -50, 50);
    return {Datagram{0x11, 0xC1, 0x01, 0x00, 0x00, 0x01},
            Datagram{0x11, 0xC1, 0x01, uint8_t(std::max(0, v)), uint8_t(int8_t(v)), 0x04}};
  }
  const uint8_t v = uint8_t(std::clamp(value, 0, 100));
  return {Datagram{0x11, 0xC1, 0x00, 0x00, 0x00, 0x01}, Datagram{0x11, 0xC1, 0x00, v, v, 0x02}};
}

Datagram cmd_doppler(DopplerMode m) {
  return Datagram{0x23, 0xC1, uint8_t(m)};
}

Datagram cmd_doppler_speed(double speed_mps) {
  const double cms = std::isfinite(speed_mps) ? std::clamp(speed_mps * 100.0, 0.0, 1594.0) : 0.0;
  Datagram d{0x24, 0xC1, 0, 0};
  put16(d.data() + 2, uint16_t(std::lround(cms)));
  return d;
}

Datagram cmd_scan_speed(uint8_t level) {
  return Datagram{0x0F, 0xC1, std::min<uint8_t>(level, 1)};
}

Datagram cmd_target_expansion_halo(uint8_t level) {
  return Datagram{0x12, 0xC1, std::min<uint8_t>(level, 2)};
}

std::vector<Datagram> cmd_no_transmit_sector(uint8_t sector, bool enabled, double start_deg,
                                             double end_deg) {
  sector = std::min<uint8_t>(sector, 3);
  const uint8_t en = enabled ? 1 : 0;
  std::vector<Datagram> v{Datagram{0x0D, 0xC1, sector, 0, 0, 0, en}};
  if (enabled) {
    auto ddeg = [](double deg) {
      double a = std::isfinite(deg) ? std::fmod(deg, 360.0) : 0.0;
      if (a < 0) a += 360.0;
      return uint16_t(std::lround(a * 10.0) % 3600);
    };
    Datagram d{0xC0, 0xC1, sector, 0, 0, 0, en, 0, 0, 0, 0};
    put16(d.data() + 7, ddeg(start_deg));
    put16(d.data() + 9, ddeg(end_deg));
    v.push_back(d);
  }
  return v;
}

}  // namespace pelorus::radar_simrad

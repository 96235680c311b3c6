#include "pelorus/radar_simrad/radar_info.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>

namespace pelorus::radar_simrad {
namespace {

using Json = nlohmann::ordered_json;

// Rounds to `digits` significant digits: radar-info reports measured figures
// (periods, headings, durations) to the precision they carry, and the JSON
// writer prints the shortest form of the rounded value.
double sig(double v, int digits = 6) {
  if (!std::isfinite(v)) return v;  // written as null
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return std::strtod(b, nullptr);
}

template <class T>
void merge(std::optional<T>& dst, const std::optional<T>& src) {
  if (src) dst = src;
}

void merge_report(Report& d, const Report& s) {
  merge(d.power, s.power), merge(d.status_raw, s.status_raw), merge(d.range_dm, s.range_dm);
  merge(d.mode, s.mode), merge(d.gain_auto, s.gain_auto), merge(d.gain, s.gain);
  merge(d.sea_auto, s.sea_auto), merge(d.sea, s.sea), merge(d.rain, s.rain);
  merge(d.interference_rejection, s.interference_rejection);
  merge(d.target_expansion, s.target_expansion), merge(d.target_boost, s.target_boost);
  merge(d.radar_type_code, s.radar_type_code), merge(d.operating_hours, s.operating_hours);
  merge(d.firmware_date, s.firmware_date), merge(d.firmware_time, s.firmware_time);
  merge(d.name, s.name), merge(d.serial, s.serial);
  merge(d.bearing_alignment_ddeg, s.bearing_alignment_ddeg);
  merge(d.parking_angle_ddeg, s.parking_angle_ddeg);
  merge(d.antenna_height_mm, s.antenna_height_mm), merge(d.accent_light, s.accent_light);
  merge(d.sea_state, s.sea_state), merge(d.local_ir, s.local_ir), merge(d.scan_speed, s.scan_speed);
  merge(d.noise_rejection, s.noise_rejection), merge(d.target_separation, s.target_separation);
  merge(d.halo_sea, s.halo_sea), merge(d.halo_sea_auto, s.halo_sea_auto);
  merge(d.doppler_mode, s.doppler_mode), merge(d.doppler_speed_cms, s.doppler_speed_cms);
  merge(d.no_transmit, s.no_transmit);
}

void settings_json(Json& j, const Report& r) {
  if (r.power) j["status"] = power_state_name(*r.power);
  if (r.range_dm) j["range_m"] = sig(*r.range_dm / 10.0, 8);
  if (r.mode) j["mode"] = *r.mode;
  if (r.gain) j["gain"] = *r.gain;
  if (r.gain_auto) j["gain_auto"] = *r.gain_auto;
  if (r.sea) j["sea"] = *r.sea;
  if (r.sea_auto) j["sea_auto"] = *r.sea_auto;
  if (r.rain) j["rain"] = *r.rain;
  if (r.halo_sea) j["halo_sea"] = *r.halo_sea;
  if (r.halo_sea_auto) j["halo_sea_auto"] = sig(*r.halo_sea_auto);
  if (r.scan_speed) j["scan_speed"] = *r.scan_speed;
  if (r.doppler_mode) j["doppler"] = doppler_mode_name(doppler_mode_from_code(*r.doppler_mode));
  if (r.doppler_speed_cms) j["doppler_speed_threshold_mps"] = sig(*r.doppler_speed_cms / 100.0);
}

Json sectors_json(const std::array<Report::Sector, 4>& z) {
  Json a = Json::array();
  for (const auto& s : z) {
    a.push_back({{"enabled", s.enabled},
                 {"start_deg", sig(s.start_ddeg / 10.0)},
                 {"end_deg", sig(s.end_ddeg / 10.0)}});
  }
  return a;
}

Json channel_json(const ChannelAddresses& a) {
  return {{"data", a.data.str()}, {"send", a.send.str()}, {"report", a.report.str()}};
}

Json rejects_json(const RejectCounters& r) {
  Json j;
  j["total"] = r.total();
  for (size_t i = 0; i < kRejectCount; ++i) j[reject_name(Reject(i))] = r.n[i];
  return j;
}

}  // namespace

void CaptureGroups::add_to(NavicoStream& s) const {
  for (int c = 0; c < 2; ++c)
    if (data[c].ip || report[c].ip) s.add_channel(Channel(c), {data[c], Endpoint{}, report[c]});
}

RadarInfo analyse_capture(const std::string& path, HeaderVariant variant,
                          const CaptureGroups& groups) {
  RadarInfo info;
  info.file = path;
  CaptureReader reader;
  if (!reader.open_file(path)) {
    info.error = reader.error();
    return info;
  }
  info.read_ok = true;
  info.format = reader.format();
  info.compressed = reader.compressed();
  NavicoStream stream(variant);
  groups.add_to(stream);
  RevolutionTracker revs[2];
  std::vector<uint32_t> rev_spokes;
  uint32_t spokes_this_rev[2] = {0, 0};
  bool counting[2] = {false, false};
  uint8_t samples[kSamplesPerSpoke];
  std::set<uint32_t> ranges;
  std::set<uint16_t> headings;
  double last_range = -1;
  int64_t first_ns = 0, last_ns = 0;
  bool any = false;

  NavicoStream::Handlers h;
  h.on_frame = [&](const UdpDatagram& d, const SpokeFrame& f, Channel ch) {
    (ch == Channel::kA ? info.spokes_a : info.spokes_b) += f.count;
    if (f.count) info.sample_bits = f.sample_bits;
    const int c = int(ch);
    const DopplerMode dm = stream.doppler_mode(ch);
    for (uint32_t i = 0; i < f.count; ++i) {
      const Spoke& s = f.spokes[i];
      const uint64_t complete_before = revs[c].complete();
      if (revs[c].add(s.spoke_index(), d.stamp_ns)) {
        if (revs[c].complete() > complete_before && counting[c])
          rev_spokes.push_back(spokes_this_rev[c]);
        counting[c] = true;
        spokes_this_rev[c] = 0;
      }
      ++spokes_this_rev[c];
      if (dm != DopplerMode::kOff && s.sample_bits == 4) {
        ++info.spokes_with_doppler[c];
        unpack_spoke(s, samples);
        for (uint8_t v : samples) {
          const DopplerClass k = doppler_class(v, dm);
          if (k == DopplerClass::kApproaching) ++info.doppler_approaching[c];
          if (k == DopplerClass::kReceding) ++info.doppler_receding[c];
        }
      }
      const uint32_t r = uint32_t(std::floor(s.range_m + 1e-6));
      ranges.insert(r);
      if (s.range_m != last_range) {
        if (last_range >= 0) ++info.range_changes;
        last_range = s.range_m;
      }
      if (!info.heading_raw) {
        info.heading_raw = s.heading_raw;
        info.heading_valid = s.heading_valid;
        info.heading_true = s.heading_true;
      }
      headings.insert(s.heading_raw);
    }
  };
  h.on_report = [&](const UdpDatagram&, const Report& r, Channel ch) {
    ++info.report_types[r.label()];
    merge_report(info.last, r);
    merge_report(info.last_by_channel[int(ch)], r);
    ++info.reports_by_channel[int(ch)];
  };
  h.on_nav = [&](const UdpDatagram&, const HaloNavPacket& n) {
    if (n.kind == HaloNavPacket::Kind::kHeading) info.last_heading_packet = n;
    if (n.kind == HaloNavPacket::Kind::kNavigation) info.last_navigation_packet = n;
    if (n.kind == HaloNavPacket::Kind::kSpeed) info.last_speed_packet = n;
  };
  h.on_beacon = [&](const UdpDatagram&, const Beacon& b) {
    ++info.beacons;
    info.beacon = b;
  };
  stream.set_handlers(h);

  UdpDatagram d;
  while (reader.next(d)) {
    if (!any) first_ns = d.stamp_ns, any = true;
    last_ns = d.stamp_ns;
    stream.feed(d);
  }
  if (!reader.error().empty()) {
    // A broken tail still leaves what was decoded before it; report both.
    info.error = "capture damaged: " + reader.error();
  }
  info.link_type = reader.link_type();
  info.capture = reader.stats();
  info.duration_s = any ? double(last_ns - first_ns) * 1e-9 : 0.0;
  info.stream = stream.counters();
  info.radar_type = stream.radar_type();
  info.header_variant = stream.header_variant_seen();
  const int main_ch = info.spokes_b > info.spokes_a ? 1 : 0;
  info.revolutions_complete = revs[main_ch].complete();
  info.rotation_period_s = revs[main_ch].period_s();
  info.rotation_period_mean_s = revs[main_ch].mean_wrap_interval_s();
  info.revolution_starts = revs[main_ch].wraps();
  info.range_settings_m.assign(ranges.begin(), ranges.end());
  info.heading_distinct = uint32_t(headings.size());
  for (int c = 0; c < 2; ++c) {
    info.revolutions_by_channel[c] = revs[c].complete();
    info.period_by_channel[c] = revs[c].period_s();
  }
  if (!rev_spokes.empty()) {
    std::sort(rev_spokes.begin(), rev_spokes.end());
    info.spokes_per_revolution_measured = rev_spokes[rev_spokes.size() / 2];
  }
  info.halo_evidence = stream.halo_evidence();

  if (info.stream.spokes == 0 && info.stream.reports_decoded == 0 && info.beacons == 0) {
    info.supported = false;
    if (info.error.empty()) info.error = "no Navico radar traffic in the capture";
    if (info.stream.foreign_spoke_frames > 0)
      info.error = std::to_string(info.stream.foreign_spoke_frames) +
                   " spoke frames on groups no beacon in the capture announces (first: " +
                   info.stream.first_foreign_group.str() +
                   "; a HALO captured after its beacon?): give the groups with "
                   "--data-a/--report-a/--data-b/--report-b (radar-info) or "
                   "data_group_a/report_group_a/... (pcap_replay)";
  } else {
    info.supported = true;
  }
  return info;
}

int radar_info_exit_code(const RadarInfo& info) {
  if (!info.read_ok) return 2;
  return info.supported ? 0 : 3;
}

std::string radar_info_json(const RadarInfo& info) {
  Json j;
  j["file"] = info.file;
  j["supported"] = info.supported;
  j["error"] = info.error.empty() ? Json(nullptr) : Json(info.error);
  j["radar_type"] = radar_type_name(info.radar_type);
  j["header_variant"] = info.header_variant == HeaderVariant::kAuto
                            ? std::string("none")
                            : header_variant_name(info.header_variant);

  Json& cap = j["capture"];
  cap["format"] = info.format;
  cap["gzip"] = info.compressed;
  cap["link_type"] = info.link_type;
  cap["packets"] = info.capture.packets;
  cap["udp_datagrams"] = info.capture.udp_datagrams;
  cap["ip_fragments"] = info.capture.fragments;
  cap["reassembled"] = info.capture.reassembled;
  cap["reassembly_dropped"] = info.capture.reassembly_dropped;
  cap["truncated"] = info.capture.truncated;
  cap["non_ipv4"] = info.capture.non_ipv4;
  cap["non_udp"] = info.capture.non_udp;
  cap["duration_s"] = sig(info.duration_s, 5);

  const StreamCounters& c = info.stream;
  j["datagrams"] = {{"spoke", c.spoke_datagrams},     {"report", c.report_datagrams},
                    {"command", c.command_datagrams}, {"beacon", c.beacon_datagrams},
                    {"other_navico", c.other_navico}, {"other", c.other}};

  j["spokes"] = c.spokes;
  j["spokes_by_channel"] = {{"A", info.spokes_a}, {"B", info.spokes_b}};
  j["spokes_per_revolution"] = kSpokesPerRev;
  j["spokes_per_revolution_measured"] = info.spokes_per_revolution_measured;
  j["sample_bits"] = info.sample_bits;
  j["samples_per_spoke"] = kSamplesPerSpoke;
  j["revolutions_complete"] = info.revolutions_complete;
  j["rotation_period_s"] = sig(info.rotation_period_s, 4);
  j["rotation_period_mean_s"] = sig(info.rotation_period_mean_s, 4);
  j["revolution_starts"] = info.revolution_starts;
  j["range_settings_m"] = Json::array();
  for (uint32_t r : info.range_settings_m) j["range_settings_m"].push_back(r);
  j["range_changes"] = info.range_changes;

  Json& hd = j["heading"];
  if (info.heading_raw) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%04X", *info.heading_raw);
    hd["raw"] = b;
    hd["valid"] = info.heading_valid;
    hd["true_heading"] = info.heading_true;
    hd["deg"] = info.heading_valid ? Json(sig((*info.heading_raw & 0x0FFF) * 360.0 / 4096.0, 5))
                                   : Json(nullptr);
    hd["distinct_values"] = info.heading_distinct;
  } else {
    hd["raw"] = nullptr;
    hd["valid"] = false;
  }

  Json& ch = j["channels"];
  for (int k = 0; k < 2; ++k) {
    Json& o = ch[k == 0 ? "A" : "B"];
    o["spokes"] = k == 0 ? info.spokes_a : info.spokes_b;
    o["revolutions_complete"] = info.revolutions_by_channel[k];
    o["rotation_period_s"] = sig(info.period_by_channel[k], 4);
    o["reports"] = info.reports_by_channel[k];
    settings_json(o, info.last_by_channel[k]);
  }

  if (info.radar_type == RadarType::kHalo) {
    Json& halo = j["halo"];
    halo["evidence"] = info.halo_evidence;
    Json& dop = halo["doppler"];
    for (int k = 0; k < 2; ++k) {
      Json& o = dop[k == 0 ? "A" : "B"];
      const Report& rc = info.last_by_channel[k];
      o["mode"] =
          rc.doppler_mode ? doppler_mode_name(doppler_mode_from_code(*rc.doppler_mode)) : "unknown";
      o["speed_threshold_mps"] =
          rc.doppler_speed_cms ? Json(sig(*rc.doppler_speed_cms / 100.0)) : Json(nullptr);
      o["spokes_with_doppler"] = info.spokes_with_doppler[k];
      o["approaching_samples"] = info.doppler_approaching[k];
      o["receding_samples"] = info.doppler_receding[k];
    }
    if (info.last.no_transmit) halo["no_transmit_sectors"] = sectors_json(*info.last.no_transmit);
    Json& nav = halo["nav_packets"];
    nav["heading"] = info.stream.halo_heading;
    nav["navigation"] = info.stream.halo_navigation;
    nav["speed"] = info.stream.halo_speed;
    if (info.last_heading_packet) {
      nav["last_heading_raw"] = uint16_t(info.last_heading_packet->heading_raw);
      nav["last_epoch_ms"] = info.last_heading_packet->epoch_ms;
    }
    if (info.last_navigation_packet) {
      nav["last_cog_deg"] = sig(info.last_navigation_packet->cog_deg(), 5);
      nav["last_sog_mps"] = sig(info.last_navigation_packet->sog_mps(), 5);
    }
  }

  Json& rep = j["reports"];
  rep["types"] = Json::object();
  for (auto& [k, v] : info.report_types) rep["types"][k] = v;
  const Report& r = info.last;
  // The settings every channel reports, then what only the radar as a whole reports.
  settings_json(rep, r);
  if (r.interference_rejection) rep["interference_rejection"] = *r.interference_rejection;
  if (r.target_expansion) rep["target_expansion"] = *r.target_expansion;
  if (r.target_boost) rep["target_boost"] = *r.target_boost;
  if (r.radar_type_code) rep["radar_type_code"] = *r.radar_type_code;
  if (r.operating_hours) rep["operating_hours"] = *r.operating_hours;
  if (r.firmware_date) rep["firmware_date"] = *r.firmware_date;
  if (r.firmware_time) rep["firmware_time"] = *r.firmware_time;
  if (r.bearing_alignment_ddeg)
    rep["bearing_alignment_deg"] = sig(*r.bearing_alignment_ddeg / 10.0);
  if (r.antenna_height_mm) rep["antenna_height_m"] = sig(*r.antenna_height_mm / 1000.0);
  if (r.sea_state) rep["sea_state"] = *r.sea_state;
  if (r.name) rep["name"] = *r.name;
  if (r.serial) rep["serial"] = *r.serial;

  Json& bc = j["beacons"];
  bc["count"] = info.beacons;
  if (info.beacon) {
    bc["serial"] = info.beacon->serial;
    bc["radar"] = info.beacon->radar.str();
    bc["length"] = info.beacon->length;
    bc["A"] = channel_json(info.beacon->a);
    if (info.beacon->b) bc["B"] = channel_json(*info.beacon->b);
  }

  j["rejected"] = {{"datagrams", rejects_json(c.rejected_datagrams)},
                   {"spokes", rejects_json(c.rejected_spokes)}};
  // Capture files carry names and strings from the radar: bytes that are not
  // UTF-8 are replaced rather than making the report fail.
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace pelorus::radar_simrad

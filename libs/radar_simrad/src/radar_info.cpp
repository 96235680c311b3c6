#include "pelorus/radar_simrad/radar_info.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace pelorus::radar_simrad {
namespace {

class Json {
 public:
  void open(const char* k = nullptr) { key(k), s_ += '{', first_ = true; }
  void close() { s_ += '}', first_ = false; }
  void open_array(const char* k) { key(k), s_ += '[', first_ = true; }
  void close_array() { s_ += ']', first_ = false; }
  void str(const char* k, const std::string& v) { key(k), quote(v); }
  void num(const char* k, double v, int prec = 6) {
    key(k);
    if (!std::isfinite(v)) {
      s_ += "null";
      return;
    }
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    s_ += b;
  }
  void integer(const char* k, uint64_t v) { key(k), s_ += std::to_string(v); }
  void boolean(const char* k, bool v) { key(k), s_ += v ? "true" : "false"; }
  void null(const char* k) { key(k), s_ += "null"; }
  const std::string& text() const { return s_; }

 private:
  void key(const char* k) {
    if (!first_) s_ += ',';
    first_ = false;
    if (k) quote(k), s_ += ':';
  }
  void quote(const std::string& v) {
    s_ += '"';
    for (unsigned char c : v) {
      if (c == '"' || c == '\\')
        s_ += '\\', s_ += char(c);
      else if (c < 0x20) {
        char b[8];
        std::snprintf(b, sizeof b, "\\u%04x", c);
        s_ += b;
      } else
        s_ += char(c);
    }
    s_ += '"';
  }
  std::string s_;
  bool first_ = true;
};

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
  if (r.power) j.str("status", power_state_name(*r.power));
  if (r.range_dm) j.num("range_m", *r.range_dm / 10.0, 8);
  if (r.mode) j.integer("mode", *r.mode);
  if (r.gain) j.integer("gain", *r.gain);
  if (r.gain_auto) j.boolean("gain_auto", *r.gain_auto);
  if (r.sea) j.integer("sea", *r.sea);
  if (r.sea_auto) j.integer("sea_auto", *r.sea_auto);
  if (r.rain) j.integer("rain", *r.rain);
  if (r.halo_sea) j.integer("halo_sea", *r.halo_sea);
  if (r.halo_sea_auto) j.num("halo_sea_auto", *r.halo_sea_auto);
  if (r.scan_speed) j.integer("scan_speed", *r.scan_speed);
  if (r.doppler_mode) j.str("doppler", doppler_mode_name(doppler_mode_from_code(*r.doppler_mode)));
  if (r.doppler_speed_cms) j.num("doppler_speed_threshold_mps", *r.doppler_speed_cms / 100.0);
}

void sectors_json(Json& j, const char* k, const std::array<Report::Sector, 4>& z) {
  j.open_array(k);
  for (const auto& s : z) {
    j.open(nullptr);
    j.boolean("enabled", s.enabled);
    j.num("start_deg", s.start_ddeg / 10.0);
    j.num("end_deg", s.end_ddeg / 10.0);
    j.close();
  }
  j.close_array();
}

void channel_json(Json& j, const char* k, const ChannelAddresses& a) {
  j.open(k);
  j.str("data", a.data.str());
  j.str("send", a.send.str());
  j.str("report", a.report.str());
  j.close();
}

void rejects_json(Json& j, const char* k, const RejectCounters& r) {
  j.open(k);
  j.integer("total", r.total());
  for (size_t i = 0; i < kRejectCount; ++i) j.integer(reject_name(Reject(i)), r.n[i]);
  j.close();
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
  j.open();
  j.str("file", info.file);
  j.boolean("supported", info.supported);
  if (!info.error.empty())
    j.str("error", info.error);
  else
    j.null("error");
  j.str("radar_type", radar_type_name(info.radar_type));
  j.str("header_variant", info.header_variant == HeaderVariant::kAuto
                              ? std::string("none")
                              : header_variant_name(info.header_variant));

  j.open("capture");
  j.str("format", info.format);
  j.boolean("gzip", info.compressed);
  j.integer("link_type", info.link_type);
  j.integer("packets", info.capture.packets);
  j.integer("udp_datagrams", info.capture.udp_datagrams);
  j.integer("ip_fragments", info.capture.fragments);
  j.integer("reassembled", info.capture.reassembled);
  j.integer("reassembly_dropped", info.capture.reassembly_dropped);
  j.integer("truncated", info.capture.truncated);
  j.integer("non_ipv4", info.capture.non_ipv4);
  j.integer("non_udp", info.capture.non_udp);
  j.num("duration_s", info.duration_s, 5);
  j.close();

  const StreamCounters& c = info.stream;
  j.open("datagrams");
  j.integer("spoke", c.spoke_datagrams);
  j.integer("report", c.report_datagrams);
  j.integer("command", c.command_datagrams);
  j.integer("beacon", c.beacon_datagrams);
  j.integer("other_navico", c.other_navico);
  j.integer("other", c.other);
  j.close();

  j.integer("spokes", c.spokes);
  j.open("spokes_by_channel");
  j.integer("A", info.spokes_a);
  j.integer("B", info.spokes_b);
  j.close();
  j.integer("spokes_per_revolution", kSpokesPerRev);
  j.integer("spokes_per_revolution_measured", info.spokes_per_revolution_measured);
  j.integer("sample_bits", info.sample_bits);
  j.integer("samples_per_spoke", kSamplesPerSpoke);
  j.integer("revolutions_complete", info.revolutions_complete);
  j.num("rotation_period_s", info.rotation_period_s, 4);
  j.num("rotation_period_mean_s", info.rotation_period_mean_s, 4);
  j.integer("revolution_starts", info.revolution_starts);
  j.open_array("range_settings_m");
  for (uint32_t r : info.range_settings_m) j.integer(nullptr, r);
  j.close_array();
  j.integer("range_changes", info.range_changes);

  j.open("heading");
  if (info.heading_raw) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%04X", *info.heading_raw);
    j.str("raw", b);
    j.boolean("valid", info.heading_valid);
    j.boolean("true_heading", info.heading_true);
    if (info.heading_valid)
      j.num("deg", (*info.heading_raw & 0x0FFF) * 360.0 / 4096.0, 5);
    else
      j.null("deg");
    j.integer("distinct_values", info.heading_distinct);
  } else {
    j.null("raw");
    j.boolean("valid", false);
  }
  j.close();

  j.open("channels");
  for (int k = 0; k < 2; ++k) {
    j.open(k == 0 ? "A" : "B");
    j.integer("spokes", k == 0 ? info.spokes_a : info.spokes_b);
    j.integer("revolutions_complete", info.revolutions_by_channel[k]);
    j.num("rotation_period_s", info.period_by_channel[k], 4);
    j.integer("reports", info.reports_by_channel[k]);
    settings_json(j, info.last_by_channel[k]);
    j.close();
  }
  j.close();

  if (info.radar_type == RadarType::kHalo) {
    j.open("halo");
    j.str("evidence", info.halo_evidence);
    j.open("doppler");
    for (int k = 0; k < 2; ++k) {
      j.open(k == 0 ? "A" : "B");
      const Report& rc = info.last_by_channel[k];
      j.str("mode", rc.doppler_mode ? doppler_mode_name(doppler_mode_from_code(*rc.doppler_mode))
                                    : "unknown");
      if (rc.doppler_speed_cms)
        j.num("speed_threshold_mps", *rc.doppler_speed_cms / 100.0);
      else
        j.null("speed_threshold_mps");
      j.integer("spokes_with_doppler", info.spokes_with_doppler[k]);
      j.integer("approaching_samples", info.doppler_approaching[k]);
      j.integer("receding_samples", info.doppler_receding[k]);
      j.close();
    }
    j.close();
    if (info.last.no_transmit) sectors_json(j, "no_transmit_sectors", *info.last.no_transmit);
    j.open("nav_packets");
    j.integer("heading", info.stream.halo_heading);
    j.integer("navigation", info.stream.halo_navigation);
    j.integer("speed", info.stream.halo_speed);
    if (info.last_heading_packet) {
      j.integer("last_heading_raw", uint16_t(info.last_heading_packet->heading_raw));
      j.integer("last_epoch_ms", info.last_heading_packet->epoch_ms);
    }
    if (info.last_navigation_packet) {
      j.num("last_cog_deg", info.last_navigation_packet->cog_deg(), 5);
      j.num("last_sog_mps", info.last_navigation_packet->sog_mps(), 5);
    }
    j.close();
    j.close();
  }

  j.open("reports");
  j.open("types");
  for (auto& [k, v] : info.report_types) j.integer(k.c_str(), v);
  j.close();
  const Report& r = info.last;
  // The settings every channel reports, then what only the radar as a whole reports.
  settings_json(j, r);
  if (r.interference_rejection) j.integer("interference_rejection", *r.interference_rejection);
  if (r.target_expansion) j.integer("target_expansion", *r.target_expansion);
  if (r.target_boost) j.integer("target_boost", *r.target_boost);
  if (r.radar_type_code) j.integer("radar_type_code", *r.radar_type_code);
  if (r.operating_hours) j.integer("operating_hours", *r.operating_hours);
  if (r.firmware_date) j.str("firmware_date", *r.firmware_date);
  if (r.firmware_time) j.str("firmware_time", *r.firmware_time);
  if (r.bearing_alignment_ddeg) j.num("bearing_alignment_deg", *r.bearing_alignment_ddeg / 10.0);
  if (r.antenna_height_mm) j.num("antenna_height_m", *r.antenna_height_mm / 1000.0);
  if (r.sea_state) j.integer("sea_state", *r.sea_state);
  if (r.name) j.str("name", *r.name);
  if (r.serial) j.str("serial", *r.serial);
  j.close();

  j.open("beacons");
  j.integer("count", info.beacons);
  if (info.beacon) {
    j.str("serial", info.beacon->serial);
    j.str("radar", info.beacon->radar.str());
    j.integer("length", info.beacon->length);
    channel_json(j, "A", info.beacon->a);
    if (info.beacon->b) channel_json(j, "B", *info.beacon->b);
  }
  j.close();

  j.open("rejected");
  rejects_json(j, "datagrams", c.rejected_datagrams);
  rejects_json(j, "spokes", c.rejected_spokes);
  j.close();
  j.close();
  return j.text();
}

}  // namespace pelorus::radar_simrad

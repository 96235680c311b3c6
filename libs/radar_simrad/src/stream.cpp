#include "pelorus/radar_simrad/stream.hpp"

#include <algorithm>

namespace pelorus::radar_simrad {

RevolutionTracker::RevolutionTracker(uint32_t spokes_per_rev, double min_coverage)
    : n_(std::max<uint32_t>(1, spokes_per_rev)), min_cov_(min_coverage), seen_(n_, 0) {}

bool RevolutionTracker::add(uint32_t idx, int64_t stamp_ns) {
  idx %= n_;
  bool wrapped = false;
  if (have_prev_ && idx + n_ / 2 < prev_) {
    if (started_at_wrap_ && seen_count_ >= uint32_t(min_cov_ * n_)) {
      ++complete_;
      periods_.push_back(double(stamp_ns - start_ns_) * 1e-9);
    }
    if (wraps_++ == 0) first_wrap_ns_ = stamp_ns;
    last_wrap_ns_ = stamp_ns;
    std::fill(seen_.begin(), seen_.end(), 0);
    seen_count_ = 0;
    started_at_wrap_ = true;
    start_ns_ = stamp_ns;
    ++revolution_;
    wrapped = true;
  }
  if (!seen_[idx]) {
    seen_[idx] = 1;
    ++seen_count_;
  }
  have_prev_ = true;
  prev_ = idx;
  return wrapped;
}

double RevolutionTracker::mean_wrap_interval_s() const {
  return wraps_ < 2 ? 0.0 : double(last_wrap_ns_ - first_wrap_ns_) * 1e-9 / double(wraps_ - 1);
}

double RevolutionTracker::period_s() const {
  if (periods_.empty()) return 0.0;
  std::vector<double> p = periods_;
  std::sort(p.begin(), p.end());
  const size_t m = p.size() / 2;
  return p.size() % 2 ? p[m] : 0.5 * (p[m - 1] + p[m]);
}

NavicoStream::NavicoStream(HeaderVariant variant) : variant_(variant) {
  for (Channel ch : {Channel::kA, Channel::kB}) {
    const ChannelAddresses a = default_addresses(RadarType::k4G, ch);
    groups_.push_back({a.data, Role::kSpoke, ch});
    groups_.push_back({a.report, Role::kReport, ch});
    groups_.push_back({a.send, Role::kCommand, ch});
  }
  groups_.push_back({kBeaconGen3, Role::kBeacon, Channel::kA});
  groups_.push_back({kBeaconBR24, Role::kBeacon, Channel::kA});
  groups_.push_back({kHaloInfoGroup, Role::kNav, Channel::kA});
  groups_.push_back({make_endpoint(236, 6, 7, 20, 6690), Role::kNav, Channel::kA});
  groups_.push_back({make_endpoint(236, 6, 7, 15, 6005), Role::kNav, Channel::kB});
}

Role NavicoStream::classify(uint32_t ip, uint16_t port, Channel* ch) const {
  for (const Group& g : groups_) {
    if (g.ep.ip == ip && g.ep.port == port) {
      if (ch) *ch = g.ch;
      return g.role;
    }
  }
  return Role::kOther;
}

void NavicoStream::add_channel(Channel ch, const ChannelAddresses& a) {
  // Newest first: an explicit configuration wins over the well-known defaults.
  groups_.insert(
      groups_.begin(),
      {{a.data, Role::kSpoke, ch}, {a.report, Role::kReport, ch}, {a.send, Role::kCommand, ch}});
}

void NavicoStream::learn(const Beacon& b) {
  auto add = [&](const Endpoint& e, Role r, Channel ch) {
    if (e.ip == 0 || e.port == 0) return;
    Channel existing;
    if (classify(e.ip, e.port, &existing) == Role::kOther) groups_.push_back({e, r, ch});
  };
  add(b.a.data, Role::kSpoke, Channel::kA);
  add(b.a.report, Role::kReport, Channel::kA);
  add(b.a.send, Role::kCommand, Channel::kA);
  if (b.b) {
    add(b.b->data, Role::kSpoke, Channel::kB);
    add(b.b->report, Role::kReport, Channel::kB);
    add(b.b->send, Role::kCommand, Channel::kB);
  }
}

void NavicoStream::mark_halo(const std::string& why) {
  if (halo_evidence_++ == 0) halo_reason_ = why;
}

void NavicoStream::count_nav(const HaloNavPacket& nav) {
  switch (nav.kind) {
    case HaloNavPacket::Kind::kHeading:
      ++c_.halo_heading;
      break;
    case HaloNavPacket::Kind::kNavigation:
      ++c_.halo_navigation;
      break;
    case HaloNavPacket::Kind::kSpeed:
      ++c_.halo_speed;
      break;
    default:
      break;
  }
}

RadarType NavicoStream::radar_type() const {
  if (halo_evidence_ > 0) return RadarType::kHalo;
  if (type_code_ >= 0) {
    RadarType t = radar_type_from_code(uint8_t(type_code_));
    if (t != RadarType::kUnknown) return t;
  }
  if (beacon_seen_) return beacon_dual_ ? RadarType::k4G : RadarType::k3G;
  if (variant_seen_ == HeaderVariant::kBR24) return RadarType::kBR24;
  if (variant_seen_ == HeaderVariant::kGen3Plus) return RadarType::k4G;
  return RadarType::kUnknown;
}

void NavicoStream::feed(const UdpDatagram& d) {
  Channel ch = Channel::kA;
  const Role role = classify(d.dst_ip, d.dst_port, &ch);
  auto reject = [&](Reject r, Role ro) {
    c_.rejected_datagrams.add(r);
    if (h_.on_reject) h_.on_reject(d, r, ro);
  };
  switch (role) {
    case Role::kSpoke: {
      ++c_.spoke_datagrams;
      if (auto r = decode_spoke_frame(d.payload, variant_, frame_, c_.rejected_spokes)) {
        reject(*r, role);
        return;
      }
      variant_seen_ = frame_.variant;
      c_.spokes += frame_.count;
      if (h_.on_frame) h_.on_frame(d, frame_, ch);
      return;
    }
    case Role::kReport: {
      ++c_.report_datagrams;
      Report rep;
      if (auto r = decode_report(d.payload, rep)) {
        reject(*r, role);
        return;
      }
      if (rep.decoded) ++c_.reports_decoded;
      if (rep.radar_type_code) {
        type_code_ = *rep.radar_type_code;
        if (*rep.radar_type_code == 0x00) mark_halo("report 03C4 radar type 0x00");
      }
      if (rep.name && rep.name->rfind("Halo", 0) == 0) mark_halo("report 06C4 name \"Halo\"");
      if (rep.doppler_mode) doppler_[int(ch)] = doppler_mode_from_code(*rep.doppler_mode);
      if (rep.doppler_speed_cms) doppler_speed_[int(ch)] = *rep.doppler_speed_cms;
      if (h_.on_report) h_.on_report(d, rep, ch);
      return;
    }
    case Role::kCommand: {
      ++c_.command_datagrams;
      if (h_.on_command) h_.on_command(d, decode_command(d.payload));
      return;
    }
    case Role::kBeacon: {
      ++c_.beacon_datagrams;
      // 01 B1 is a locator query from an MFD, and BR24's locator uses other short ids: only
      // 01 B2 is a beacon; anything else on the locator group is neither an error nor decoded.
      if (d.payload.size() >= 2 && d.payload[1] != 0xB2) return;
      Beacon b;
      if (auto r = decode_beacon(d.payload, b)) {
        reject(*r, role);
        return;
      }
      beacon_seen_ = true;
      beacon_dual_ = b.b.has_value();
      if (b.serial_looks_halo()) mark_halo("beacon serial " + b.serial);
      learn(b);
      if (h_.on_beacon) h_.on_beacon(d, b);
      return;
    }
    case Role::kNav: {
      ++c_.nav_datagrams;
      HaloNavPacket nav;
      const bool info = d.dst_ip == kHaloInfoGroup.ip && d.dst_port == kHaloInfoGroup.port;
      if (auto r = info ? decode_halo_info(d.payload, nav) : decode_halo_speed(d.payload, nav)) {
        // An MFD also sends 2-byte `02 D2` requests to the speed groups: not a packet we know,
        // not malformed either.
        if (!info && d.payload.size() == 2) return;
        reject(*r, role);
        return;
      }
      count_nav(nav);
      if (h_.on_nav) h_.on_nav(d, nav);
      return;
    }
    case Role::kOther:
      break;
  }
  // Navico uses 236.6.0.0/16. Traffic there that is not on a BR24/3G/4G group is either the
  // unexplained 03 D4 chatter of 4G radars, or a HALO talking on its beacon-announced groups.
  if ((d.dst_ip >> 16) != 0xEC06) {
    ++c_.other;
    return;
  }
  ++c_.other_navico;
  const auto& p = d.payload;
  if (p.size() > kFrameHeaderLen && p[0] == 0x01 &&
      (p.size() - kFrameHeaderLen) % kSpokeLineLen == 0 && p[kFrameHeaderLen] == kSpokeHeaderLen) {
    if (c_.foreign_spoke_frames++ == 0) c_.first_foreign_group = Endpoint{d.dst_ip, d.dst_port};
    reject(Reject::kUnsupportedRadar, Role::kSpoke);
    return;
  }
  // HALO speed packets go to beacon-announced groups whose role is not known: by content.
  if (p.size() == kHaloSpeedLen && p[0] == 0x01 && p[1] == 0xD3) {
    HaloNavPacket nav;
    if (!decode_halo_speed(p, nav)) {
      ++c_.nav_datagrams;
      count_nav(nav);
      if (h_.on_nav) h_.on_nav(d, nav);
    }
    return;
  }
  if (p.size() >= 2 && p[1] == 0xC4) {
    Report rep;
    if (!decode_report(p, rep)) {
      if (rep.radar_type_code && *rep.radar_type_code == 0x00)
        mark_halo("report 03C4 radar type 0x00 on " + Endpoint{d.dst_ip, d.dst_port}.str());
      if (rep.name && rep.name->rfind("Halo", 0) == 0)
        mark_halo("report 06C4 name \"Halo\" on " + Endpoint{d.dst_ip, d.dst_port}.str());
    }
  }
}

}  // namespace pelorus::radar_simrad

// org.pelorus.radar_simrad.driver: the hardware driver for a Navico BR24/3G/4G on the network.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <numbers>

#include "common.hpp"
#include "pelorus/radar_simrad/stream.hpp"

namespace pelorus::radar_simrad {
namespace {

// Fills a RadarStatus from everything the stream has decoded so far.
struct StatusState {
  pel_radar_status_t msg{};
  bool changed = false;
  void apply(const Report& r) {
    if (r.power) {
      uint32_t ps = 0;
      switch (*r.power) {
        case PowerState::kOff:
          ps = 1;
          break;
        case PowerState::kStandby:
          ps = 2;
          break;
        case PowerState::kTransmit:
          ps = 3;
          break;
        case PowerState::kWarmingUp:
          ps = 4;
          break;
        default:
          ps = 0;
      }
      changed |= ps != msg.power_state;
      msg.power_state = ps;
    }
    if (r.range_dm) msg.range_m = *r.range_dm / 10.0, changed = true;
    if (r.gain) msg.gain = (r.gain_auto && *r.gain_auto) ? -1 : int32_t(*r.gain), changed = true;
    if (r.sea) msg.sea_clutter = (r.sea_auto && *r.sea_auto) ? -1 : int32_t(*r.sea);
    if (r.rain) msg.rain_clutter = *r.rain;
    if (r.interference_rejection) msg.interference_rejection = *r.interference_rejection;
    if (r.serial) std::snprintf(msg.serial, sizeof msg.serial, "%s", r.serial->c_str());
  }
};

int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

class DriverNode : public Node {
 public:
  static PluginSpec spec() {
    return PluginSpec("org.pelorus.radar_simrad.driver", PEL_KIND_HARDWARE_DRIVER)
        .name("Navico BR24/3G/4G/HALO radar driver")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Joins the radar's multicast groups (per radar type and A/B channel, or from the 01B2 "
            "locator beacon), decodes spokes and reports, sends keep-alive and configured "
            "controls. Poll it with rate_hz >= 50.")
        .input<pel_nav_state_t>("nav", 0, "own ship heading/COG/SOG for send_halo_nav")
        .output<pel_radar_spokes_t>("spokes", "one message per received spoke frame (32 spokes)")
        .output<pel_radar_status_t>("status", "power, range, gain, ... from the reports; 1 Hz")
        .param_string("interface", "", "NIC to use: IPv4 address or name (e.g. eth0, lo); '' = any")
        .param_string("radar_type", "4G",
                      "BR24, 3G, 4G or HALO (selects the default groups; a HALO needs discover "
                      "or data_group/report_group/command_group)")
        .param_string("channel", "A", "A or B (4G / HALO dual range)")
        .param_bool("discover", false,
                    "query the locator (01 B1) and take groups from the 01B2 beacon")
        .param_string("header_variant", "auto", "spoke header layout: auto, br24 or 4g")
        .param_string("data_group", "", "override spoke group ip:port")
        .param_string("report_group", "", "override report group ip:port")
        .param_string("command_group", "", "override command group ip:port")
        .param_bool("transmit", false,
                    "switch the radar to transmit on activate (standby on deactivate)")
        .param_bool("keep_alive", true, "send the 1 s keep-alive (A0 C1 ...) while active")
        .param_double("keep_alive_period_s", 1.0, 0.1, 10.0, "s", "keep-alive period")
        .param_double("range_m", 0.0, 0.0, 72704.0, "m", "range to command on activate; 0 = leave")
        .param_int("gain", -2, -2, 100, "gain % on activate; -1 = auto, -2 = leave")
        .param_int("sea", -2, -2, 100, "sea clutter % on activate; -1 = auto, -2 = leave")
        .param_int("rain", -1, -1, 100, "rain clutter % on activate; -1 = leave")
        .param_int("interference_rejection", -1, -1, 3, "0..3 on activate; -1 = leave")
        .param_string("halo_mode", "",
                      "HALO mode on activate: custom, harbour, offshore, weather, bird; '' = leave")
        .param_string("doppler", "", "HALO Doppler on activate: off, both, approaching; '' = leave")
        .param_double("doppler_speed_mps", -1.0, -1.0, 15.94, "m/s",
                      "HALO Doppler speed threshold on activate; -1 = leave")
        .param_int("scan_speed", -1, -1, 1,
                   "HALO scan speed on activate: 0 normal, 1 fast; -1 = leave")
        .param_string("no_transmit_sectors", "",
                      "HALO no-transmit sectors on activate, 'start:end,...' in deg from the bow "
                      "(up to 4); 'none' switches all off; '' = leave")
        .param_bool("send_halo_nav", false,
                    "HALO without a Navico MFD: send the heading (every 100 ms) and navigation "
                    "(every 250 ms) packets to 239.238.55.73:7527 from the `nav` input, which the "
                    "radar needs for Doppler")
        .param_int("max_datagrams_per_step", 4000, 1, 1000000, "receive budget per step")
        .param_bool("wall_clock_stamps", false,
                    "stamp spokes with the wall clock instead of the graph clock");
  }
  using Node::Node;

  void configure() override {
    ifc_ = resolve_interface(param_string("interface"));
    const std::string t = param_string("radar_type");
    if (t == "BR24")
      type_ = RadarType::kBR24;
    else if (t == "3G")
      type_ = RadarType::k3G;
    else if (t == "4G")
      type_ = RadarType::k4G;
    else if (t == "HALO")
      type_ = RadarType::kHalo;
    else
      throw ConfigError("parameter 'radar_type': '" + t + "' is not BR24, 3G, 4G or HALO");
    const std::string ch = param_string("channel");
    if (ch != "A" && ch != "B")
      throw ConfigError("parameter 'channel': '" + ch + "' is not A or B");
    channel_ = ch == "A" ? Channel::kA : Channel::kB;
    if (channel_ == Channel::kB && type_ != RadarType::k4G && type_ != RadarType::kHalo)
      throw ConfigError("parameter 'channel': only the 4G and the HALO have a B channel");
    addr_ = default_addresses(type_, channel_);
    if (!param_string("data_group").empty())
      addr_.data = parse_endpoint(param_string("data_group"), "data_group");
    if (!param_string("report_group").empty())
      addr_.report = parse_endpoint(param_string("report_group"), "report_group");
    if (!param_string("command_group").empty())
      addr_.send = parse_endpoint(param_string("command_group"), "command_group");
    discover_ = param_bool("discover");
    // A HALO's groups differ per unit (its beacon announces them): no defaults to fall back on.
    if (type_ == RadarType::kHalo && !discover_ &&
        (param_string("data_group").empty() || param_string("report_group").empty() ||
         param_string("command_group").empty()))
      throw ConfigError(
          "parameter 'radar_type': HALO needs discover: true or data_group, report_group and "
          "command_group");
    parse_halo_controls();
    send_nav_ = param_bool("send_halo_nav");
    if (send_nav_ && type_ != RadarType::kHalo)
      throw ConfigError("parameter 'send_halo_nav': HALO only (radar_type)");
    variant_ = parse_variant(param_string("header_variant"), "header_variant");
    transmit_ = param_bool("transmit");
    keep_alive_ = param_bool("keep_alive");
    ka_period_ns_ = int64_t(param_double("keep_alive_period_s") * 1e9);
    budget_ = int(param_int("max_datagrams_per_step"));
    wall_ = param_bool("wall_clock_stamps");
    stream_ = std::make_unique<NavicoStream>(variant_);
  }

  void activate() override {
    sender_.open_sender(ifc_);
    if (discover_) {
      beacon_.open_receiver(kBeaconGen3, ifc_);
      send(cmd_beacon_query(), kBeaconGen3);
    } else {
      join(addr_);
    }
    NavicoStream::Handlers h;
    h.on_frame = [this](const UdpDatagram& d, const SpokeFrame& f, Channel ch) {
      ++ok_;
      builder_.clear();
      for (uint32_t i = 0; i < f.count; ++i) {
        if (revs_.add(f.spokes[i].spoke_index(), d.stamp_ns)) ++revolution_;
        builder_.add(f.spokes[i], d.stamp_ns, stream_->doppler_mode(ch),
                     stream_->doppler_speed_cms(ch));
      }
      if (!builder_.empty())
        publish(0, builder_.message(d.stamp_ns, stream_->radar_type(), revolution_));
    };
    h.on_report = [this](const UdpDatagram&, const Report& r, Channel) {
      ++ok_;
      status_.apply(r);
    };
    h.on_beacon = [this](const UdpDatagram&, const Beacon& b) { on_beacon(b); };
    h.on_reject = [this](const UdpDatagram& d, Reject r, Role) {
      if (reject_logs_++ < 20)
        log_warn("rejected datagram of " + std::to_string(d.payload.size()) + " bytes from " +
                 Endpoint{d.src_ip, d.src_port}.str() + ": " + reject_name(r));
    };
    stream_->set_handlers(h);
    if (!discover_) send_controls();
    log_info(std::string("listening on ") + (ifc_.text.empty() ? "any interface" : ifc_.text) +
             (discover_ ? " (waiting for a beacon)"
                        : ", spokes " + addr_.data.str() + ", reports " + addr_.report.str()));
  }

  void on_input(uint32_t, const void* msg) override {
    nav_ = *static_cast<const pel_nav_state_t*>(msg);
    have_nav_ = true;
  }

  void step(int64_t now) override {
    const int64_t t = wall_ ? wall_ns() : now;
    if (send_nav_ && joined_ && have_nav_) send_halo_nav(t);
    if (discover_ && !joined_ && t - last_query_ns_ > 2'000'000'000) {
      send(cmd_beacon_query(), kBeaconGen3);
      last_query_ns_ = t;
    }
    poll(beacon_, t);
    poll(reports_, t);
    poll(data_, t);
    if (joined_ && keep_alive_ && t - last_ka_ns_ >= ka_period_ns_) {
      for (auto& d : cmd_keep_alive(ka_count_++)) send(d, addr_.send);
      last_ka_ns_ = t;
    }
    if (t - last_status_ns_ >= 1'000'000'000 || status_.changed) {
      auto m = status_.msg;
      m.header.struct_size = sizeof m;
      m.header.stamp_ns = t;
      m.radar_type = uint32_t(stream_->radar_type());
      const auto& c = stream_->counters();
      m.datagrams_ok =
          uint32_t(c.spoke_datagrams + c.report_datagrams - c.rejected_datagrams.total());
      m.datagrams_rejected = uint32_t(c.rejected_datagrams.total());
      publish(1, m);
      status_.changed = false;
      last_status_ns_ = t;
    }
    if (stream_->is_halo() && !halo_logged_) {
      halo_logged_ = true;
      log_info("Navico HALO radar (" + stream_->halo_evidence() + ")");
    }
  }

  void deactivate() override {
    if (transmit_ && joined_)
      for (auto& d : cmd_transmit(false)) send(d, addr_.send);
    data_.close();
    reports_.close();
    beacon_.close();
    sender_.close();
  }

 private:
  void join(const ChannelAddresses& a) {
    addr_ = a;
    stream_->add_channel(channel_, a);
    data_.open_receiver(a.data, ifc_);
    reports_.open_receiver(a.report, ifc_);
    joined_ = true;
  }
  void on_beacon(const Beacon& b) {
    if (joined_ || !discover_) return;
    if (channel_ == Channel::kB && !b.b) {
      log_error("beacon from " + b.serial + " has no B channel");
      return;
    }
    log_info("radar " + b.serial + " at " + b.radar.str() + " found by beacon");
    join(channel_ == Channel::kA ? b.a : *b.b);
    send_controls();
  }
  void parse_halo_controls() {
    halo_cmds_.clear();
    const bool halo = type_ == RadarType::kHalo;
    auto need_halo = [&](const char* p) {
      if (!halo) throw ConfigError(std::string("parameter '") + p + "': HALO only (radar_type)");
    };
    if (const std::string m = param_string("halo_mode"); !m.empty()) {
      need_halo("halo_mode");
      auto mode = parse_halo_mode(m);
      if (!mode)
        throw ConfigError("parameter 'halo_mode': '" + m +
                          "' is not custom, harbour, offshore, weather or bird");
      halo_cmds_.push_back(cmd_halo_mode(*mode));
    }
    if (const std::string d = param_string("doppler"); !d.empty()) {
      need_halo("doppler");
      if (d != "off" && d != "both" && d != "approaching")
        throw ConfigError("parameter 'doppler': '" + d + "' is not off, both or approaching");
      halo_cmds_.push_back(cmd_doppler(d == "both"          ? DopplerMode::kBoth
                                       : d == "approaching" ? DopplerMode::kApproaching
                                                            : DopplerMode::kOff));
    }
    if (const double v = param_double("doppler_speed_mps"); v >= 0) {
      need_halo("doppler_speed_mps");
      halo_cmds_.push_back(cmd_doppler_speed(v));
    }
    if (const int v = int(param_int("scan_speed")); v >= 0) {
      need_halo("scan_speed");
      halo_cmds_.push_back(cmd_scan_speed(uint8_t(v)));
    }
    if (const std::string z = param_string("no_transmit_sectors"); !z.empty()) {
      need_halo("no_transmit_sectors");
      std::vector<std::pair<double, double>> sectors;
      if (z != "none") {
        size_t pos = 0;
        while (pos <= z.size()) {
          const size_t end = std::min(z.find(',', pos), z.size());
          const std::string item = z.substr(pos, end - pos);
          const size_t colon = item.find(':');
          char* e1 = nullptr;
          char* e2 = nullptr;
          const double a = colon == std::string::npos ? NAN : std::strtod(item.c_str(), &e1);
          const double b =
              colon == std::string::npos ? NAN : std::strtod(item.c_str() + colon + 1, &e2);
          if (!std::isfinite(a) || !std::isfinite(b) || e1 != item.c_str() + colon || *e2 != 0)
            throw ConfigError("parameter 'no_transmit_sectors': '" + item +
                              "' is not START_DEG:END_DEG");
          sectors.emplace_back(a, b);
          pos = end + 1;
        }
        if (sectors.size() > 4)
          throw ConfigError("parameter 'no_transmit_sectors': at most 4 sectors");
      }
      for (uint8_t i = 0; i < 4; ++i) {
        const bool on = i < sectors.size();
        for (auto& d :
             cmd_no_transmit_sector(i, on, on ? sectors[i].first : 0, on ? sectors[i].second : 0))
          halo_cmds_.push_back(d);
      }
    }
  }
  void send_controls() {
    if (transmit_)
      for (auto& d : cmd_transmit(true)) send(d, addr_.send);
    for (const auto& d : halo_cmds_) send(d, addr_.send);
    if (param_double("range_m") > 0) send(cmd_range(param_double("range_m")), addr_.send);
    const int g = int(param_int("gain")), s = int(param_int("sea")), r = int(param_int("rain"));
    const int ir = int(param_int("interference_rejection"));
    if (g >= -1) send(cmd_gain(g == -1, std::max(g, 0)), addr_.send);
    if (s >= -1) {
      if (type_ == RadarType::kHalo)
        for (auto& d : cmd_halo_sea(s == -1, s == -1 ? 0 : s)) send(d, addr_.send);
      else
        send(cmd_sea(s == -1, std::max(s, 0)), addr_.send);
    }
    if (r >= 0) send(cmd_rain(r), addr_.send);
    if (ir >= 0) send(cmd_interference_rejection(uint8_t(ir)), addr_.send);
  }
  // What an MFD sends a HALO (radar_pi does the same when it hears no MFD). The packets carry
  // the stamp in ms since 1970: the wall clock with wall_clock_stamps, else graph time.
  void send_halo_nav(int64_t t) {
    constexpr double kDeg = 180.0 / std::numbers::pi;
    const uint64_t epoch_ms = uint64_t(std::max<int64_t>(0, t / 1'000'000));
    if ((nav_.valid & PEL_NAV_VALID_HEADING) && t - last_heading_ns_ >= 100'000'000) {
      send(encode_halo_heading(nav_.heading_rad * kDeg, nav_counter_++, epoch_ms), kHaloInfoGroup);
      last_heading_ns_ = t;
    }
    if ((nav_.valid & PEL_NAV_VALID_VELOCITY) && t - last_navigation_ns_ >= 250'000'000) {
      send(encode_halo_navigation(nav_.course_rad * kDeg, nav_.speed_mps, nav_counter_++, epoch_ms),
           kHaloInfoGroup);
      last_navigation_ns_ = t;
    }
  }
  void send(const Datagram& d, const Endpoint& to) {
    if (!sender_.send(to, d.data(), d.size()) && send_errors_++ < 5)
      log_warn("sending " + std::to_string(d.size()) + " bytes to " + to.str() + " failed");
  }
  void poll(UdpSocket& s, int64_t t) {
    if (!s.is_open()) return;
    for (int i = 0; i < budget_; ++i) {
      uint32_t src = 0;
      const long n = s.receive(buf_.data(), buf_.size(), &src);
      if (n < 0) break;
      UdpDatagram d;
      d.stamp_ns = t;
      d.src_ip = src;
      d.dst_ip = s.group().ip;
      d.dst_port = s.group().port;
      d.payload = std::span<const uint8_t>(buf_.data(), size_t(n));
      // The group this socket joined decides the role, exactly as for a capture.
      stream_->feed(d);
    }
  }

  Interface ifc_;
  RadarType type_ = RadarType::k4G;
  Channel channel_ = Channel::kA;
  ChannelAddresses addr_;
  bool discover_ = false, transmit_ = false, keep_alive_ = true, wall_ = false;
  HeaderVariant variant_ = HeaderVariant::kAuto;
  int64_t ka_period_ns_ = 1'000'000'000;
  int budget_ = 4000;
  std::unique_ptr<NavicoStream> stream_;
  UdpSocket data_, reports_, beacon_, sender_;
  bool joined_ = false, halo_logged_ = false;
  std::vector<Datagram> halo_cmds_;
  bool send_nav_ = false, have_nav_ = false;
  pel_nav_state_t nav_{};
  uint16_t nav_counter_ = 0;
  int64_t last_heading_ns_ = INT64_MIN / 2, last_navigation_ns_ = INT64_MIN / 2;
  int64_t last_ka_ns_ = INT64_MIN / 2, last_status_ns_ = INT64_MIN / 2,
          last_query_ns_ = INT64_MIN / 2;
  uint32_t ka_count_ = 0;
  uint32_t revolution_ = 0;
  RevolutionTracker revs_;
  SpokesBuilder builder_;
  StatusState status_;
  uint64_t reject_logs_ = 0, send_errors_ = 0, ok_ = 0;
  std::vector<uint8_t> buf_ = std::vector<uint8_t>(65536);
};

}  // namespace
PEL_REGISTER_NODE(DriverNode);
}  // namespace pelorus::radar_simrad

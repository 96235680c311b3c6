// org.pelorus.radar_simrad.pcap_replay: a capture file played back through the driver's decoder.
#include "common.hpp"
#include "pelorus/radar_simrad/capture.hpp"
#include "pelorus/radar_simrad/radar_info.hpp"
#include "pelorus/radar_simrad/stream.hpp"

namespace pelorus::radar_simrad {
namespace {

struct ReplayParams {
  std::string file;
  double speed = 1.0;
  std::string channel = "any";
  std::string header_variant = "auto";
  std::string data_group_a, report_group_a, data_group_b, report_group_b;
  bool loop = false;
  bool stop_at_end = true;
};

class ReplayNode : public Node {
 public:
  static constexpr Output<pel_radar_spokes_t> spokes{"spokes", "one message per spoke frame"};
  static constexpr Output<pel_radar_status_t> status{"status",
                                                     "from the recorded reports, on change"};
  static constexpr Output<pel_radar_spokes_t> spokes_b{"spokes_b",
                                                       "channel B frames when channel is 'split'"};

  static PluginSpec spec() {
    using P = ReplayParams;
    return PluginSpec("org.pelorus.radar_simrad.pcap_replay", PEL_KIND_HARDWARE_DRIVER)
        .name("Navico radar pcap replay")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Reads a .pcap/.pcapng(.gz) of a BR24/3G/4G/HALO radar and publishes its spokes and "
            "status at the recorded pace times `speed` (graph time). Requests a stop at the end.")
        .output(spokes)
        .output(status)
        .output(spokes_b)
        .path("file", &P::file, true, "capture to play")
        .param("speed", &P::speed, 0.001, 1e6, "", "playback speed; 1 = as recorded")
        .choice("channel", &P::channel, {"A", "B", "any", "split"},
                "A, B, any (both on `spokes`) or split (A on `spokes`, B on `spokes_b`: "
                "dual range as two streams)")
        // Not a choice: parse_variant also takes the spellings BR24, 4G, gen3 and halo.
        .param("header_variant", &P::header_variant, "spoke header layout: auto, br24 or 4g")
        .param("data_group_a", &P::data_group_a,
               "extra spoke group ip:port of channel A ('' = none)")
        .param("report_group_a", &P::report_group_a, "extra report group ip:port of channel A")
        .param("data_group_b", &P::data_group_b, "extra spoke group ip:port of channel B")
        .param("report_group_b", &P::report_group_b, "extra report group ip:port of channel B")
        .param("loop", &P::loop, "start over at the end instead of stopping")
        .param("stop_at_end", &P::stop_at_end, "request_stop when the capture is exhausted");
  }
  using Node::Node;

  void configure() override {
    const ReplayParams p = params<ReplayParams>();
    file_ = p.file;
    speed_ = p.speed;
    channel_ = p.channel == "A" ? 0 : p.channel == "B" ? 1 : -1;
    split_ = p.channel == "split";
    variant_ = parse_variant(p.header_variant, "header_variant");
    // Groups no beacon in the capture announces (a HALO capture that starts after the beacon).
    const std::string* data[2] = {&p.data_group_a, &p.data_group_b};
    const std::string* report[2] = {&p.report_group_a, &p.report_group_b};
    for (int c = 0; c < 2; ++c) {
      const std::string sfx = c == 0 ? "_a" : "_b";
      if (!data[c]->empty()) groups_.data[c] = parse_endpoint(*data[c], "data_group" + sfx);
      if (!report[c]->empty()) groups_.report[c] = parse_endpoint(*report[c], "report_group" + sfx);
    }
    loop_ = p.loop;
    stop_at_end_ = p.stop_at_end;
    // Refuse unusable captures up front, with radar-info's diagnosis.
    RadarInfo info = analyse_capture(file_, variant_, groups_);
    if (!info.read_ok) throw ConfigError("parameter 'file': " + info.error);
    if (!info.supported) throw ConfigError("parameter 'file': " + file_ + ": " + info.error);
    if (info.stream.spokes == 0) log_warn(file_ + " holds no spokes (reports only)");
    log_info(file_ + ": " + radar_type_name(info.radar_type) + ", " +
             std::to_string(info.stream.spokes) + " spokes (A " + std::to_string(info.spokes_a) +
             ", B " + std::to_string(info.spokes_b) + "), " + std::to_string(info.duration_s) +
             " s");
  }

  void activate() override { open(); }

  void step(int64_t now) override {
    if (done_) return;
    if (!started_) {
      t0_graph_ = now;
      started_ = true;
    }
    while (true) {
      if (!have_pending_) {
        if (!reader_.next(pending_)) {
          if (!reader_.error().empty()) log_error(file_ + ": " + reader_.error());
          if (loop_) {
            offset_ns_ = graph_time(last_cap_ns_) - t0_graph_ + 1;
            open();
            continue;
          }
          done_ = true;
          log_info("end of capture " + file_);
          if (stop_at_end_) request_stop("end of capture " + file_);
          return;
        }
        have_pending_ = true;
        if (!have_first_) {
          t0_cap_ = pending_.stamp_ns;
          have_first_ = true;
        }
      }
      const int64_t t = graph_time(pending_.stamp_ns);
      if (t > now) return;
      last_cap_ns_ = pending_.stamp_ns;
      UdpDatagram d = pending_;
      d.stamp_ns = t;
      have_pending_ = false;
      stream_->feed(d);
    }
  }

 private:
  int64_t graph_time(int64_t cap_ns) const {
    return t0_graph_ + offset_ns_ + int64_t(double(cap_ns - t0_cap_) / speed_);
  }
  void open() {
    if (!reader_.open_file(file_)) throw Error(reader_.error());
    have_pending_ = false;
    have_first_ = false;
    stream_ = std::make_unique<NavicoStream>(variant_);
    groups_.add_to(*stream_);
    NavicoStream::Handlers h;
    h.on_frame = [this](const UdpDatagram& d, const SpokeFrame& f, Channel ch) {
      if (channel_ >= 0 && int(ch) != channel_) return;
      // Each channel is its own antenna sweep at its own range: separate revolution counts.
      const int c = int(ch);
      builder_.clear();
      for (uint32_t i = 0; i < f.count; ++i) {
        if (revs_[c].add(f.spokes[i].spoke_index(), d.stamp_ns)) ++revolution_[c];
        builder_.add(f.spokes[i], d.stamp_ns, stream_->doppler_mode(ch),
                     stream_->doppler_speed_cms(ch));
      }
      if (!builder_.empty())
        publish(split_ && ch == Channel::kB ? spokes_b : spokes,
                builder_.message(d.stamp_ns, stream_->radar_type(), revolution_[c]));
    };
    h.on_report = [this](const UdpDatagram& d, const Report& r, Channel ch) {
      // With one channel selected (or split), status follows that channel (A for split).
      if ((split_ || channel_ >= 0) && int(ch) != (channel_ == 1 ? 1 : 0)) return;
      bool changed = false;
      if (r.power) {
        const uint32_t ps = *r.power == PowerState::kOff         ? 1
                            : *r.power == PowerState::kStandby   ? 2
                            : *r.power == PowerState::kTransmit  ? 3
                            : *r.power == PowerState::kWarmingUp ? 4
                                                                 : 0;
        changed |= ps != status_.power_state;
        status_.power_state = ps;
      }
      if (r.range_dm)
        changed |= status_.range_m != *r.range_dm / 10.0, status_.range_m = *r.range_dm / 10.0;
      if (r.gain) status_.gain = (r.gain_auto && *r.gain_auto) ? -1 : int32_t(*r.gain);
      if (r.sea) status_.sea_clutter = (r.sea_auto && *r.sea_auto) ? -1 : int32_t(*r.sea);
      if (r.rain) status_.rain_clutter = *r.rain;
      if (r.interference_rejection) status_.interference_rejection = *r.interference_rejection;
      if (!changed) return;
      auto m = status_;
      m.header.struct_size = sizeof m;
      m.header.stamp_ns = d.stamp_ns;
      m.radar_type = uint32_t(stream_->radar_type());
      m.datagrams_rejected = uint32_t(stream_->counters().rejected_datagrams.total());
      publish(status, m);
    };
    h.on_reject = [this](const UdpDatagram& d, Reject r, Role) {
      if (reject_logs_++ < 20)
        log_warn(file_ + ": rejected datagram of " + std::to_string(d.payload.size()) +
                 " bytes to " + Endpoint{d.dst_ip, d.dst_port}.str() + ": " + reject_name(r));
    };
    stream_->set_handlers(h);
  }

  std::string file_;
  double speed_ = 1.0;
  int channel_ = -1;
  HeaderVariant variant_ = HeaderVariant::kAuto;
  CaptureGroups groups_;
  bool loop_ = false, stop_at_end_ = true, done_ = false, started_ = false;
  bool have_pending_ = false, have_first_ = false;
  CaptureReader reader_;
  UdpDatagram pending_;
  int64_t t0_graph_ = 0, t0_cap_ = 0, offset_ns_ = 0, last_cap_ns_ = 0;
  std::unique_ptr<NavicoStream> stream_;
  RevolutionTracker revs_[2];
  uint32_t revolution_[2] = {0, 0};
  bool split_ = false;
  SpokesBuilder builder_;
  pel_radar_status_t status_{};
  uint64_t reject_logs_ = 0;
};

}  // namespace
PEL_REGISTER_NODE(ReplayNode);
}  // namespace pelorus::radar_simrad

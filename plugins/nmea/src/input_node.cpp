// org.pelorus.nmea.input — NMEA 0183 / AIS receiver node.
#include <memory>
#include <pelorus/sdk/plugin.hpp>
#include <sstream>

#include "sources.hpp"
#include "state.hpp"

namespace pelorus::nmea_plugin {

using namespace pelorus::nmea;

// What the node does with the lines; the source itself is configured by SourceConfig.
struct Options {
  double origin_lat_deg = 0.0;
  double origin_lon_deg = 0.0;
  bool stop_at_end = true;
  bool require_checksum = true;
  bool use_magnetic_heading = false;
  double magnetic_variation_deg = 0.0;
  double nav_max_age_s = 5.0;
  double ais_max_age_s = 360.0;
  bool ais_fix_time_from_second = false;
  int64_t log_rejections = 20;
};

class NmeaInput : public Node {
 public:
  static constexpr Output<pel_nav_state_t> nav{"nav",
                                               "own ship, NED of (origin_lat_deg, origin_lon_deg)"};
  static constexpr Output<pel_ais_targets_t> ais{"ais",
                                                 "AIS targets with a position, ordered by MMSI"};
  static PluginSpec spec() {
    using S = SourceConfig;
    using O = Options;
    return PluginSpec("org.pelorus.nmea.input", PEL_KIND_HARDWARE_DRIVER)
        .name("NMEA 0183 / AIS input")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Receives NMEA 0183 (GGA, RMC, VTG, HDT, THS, ROT, HDG/HDM) and AIS (!AIVDM) over "
            "UDP, TCP, serial, a log file or a pcap capture; publishes own-ship NavState in the "
            "NED frame of the origin and the AIS target table. Run it periodically (rate_hz).")
        .output(nav)
        .output(ais)
        .required("origin_lat_deg", &O::origin_lat_deg, -90, 90, "deg",
                  "graph origin latitude (WGS-84)")
        .required("origin_lon_deg", &O::origin_lon_deg, -180, 180, "deg",
                  "graph origin longitude (WGS-84)")
        .choice("source", &S::kind, {"udp", "tcp", "serial", "file", "pcap"},
                "udp | tcp | serial | file | pcap")
        .param("host", &S::host, "udp: local bind address; tcp: server to connect to")
        .param("port", &S::port, 0, 65535, "",
               "udp: local port; tcp: server port; pcap: UDP destination port (0 = any)")
        .param("multicast_group", &S::multicast_group, "udp: join this IPv4 multicast group")
        .param("interface", &S::interface_addr,
               "udp multicast: local interface address (empty = any)")
        .param("device", &S::device, "serial: device path, e.g. /dev/ttyUSB0")
        .param("baud", &S::baud, 4800, 115200, "", "serial: 4800 (NMEA) or 38400 (AIS) ...")
        .path("path", &S::path, false, "file or pcap: the recording to replay")
        .param("tcp_init", &S::tcp_init,
               "tcp: text sent after connecting, e.g. ?WATCH={\"enable\":true,\"nmea\":true} "
               "for gpsd")
        .param("reconnect_s", &S::reconnect_s, 0.1, 3600, "s", "tcp: retry interval")
        .choice("replay", &S::replay, {"timestamps", "rate", "all"},
                "file/pcap pacing: timestamps (recorded time x speed), rate (lines_per_s), "
                "all (as fast as possible)")
        .param("speed", &S::speed, 0.001, 1e6, "", "replay speed factor for replay=timestamps")
        .param("lines_per_s", &S::lines_per_s, 0.001, 1e7, "1/s", "replay=rate line rate")
        .param("loop", &S::loop, "file/pcap: start over at the end")
        .param("stop_at_end", &O::stop_at_end,
               "file/pcap: ask the host to stop after the last line")
        .param("require_checksum", &O::require_checksum, "reject sentences without *hh")
        .param("use_magnetic_heading", &O::use_magnetic_heading,
               "use HDG/HDM (+variation) when no HDT/THS heading is fresh")
        .param("magnetic_variation_deg", &O::magnetic_variation_deg, -180, 180, "deg",
               "variation (east +) when neither HDG nor RMC gives one")
        .param("nav_max_age_s", &O::nav_max_age_s, 0.01, 3600, "s",
               "a nav component older than this loses its valid bit")
        .param("ais_max_age_s", &O::ais_max_age_s, 1, 86400, "s",
               "drop AIS targets not heard for this")
        .param("ais_fix_time_from_second", &O::ais_fix_time_from_second,
               "wall clock only: date AIS positions by their UTC-second field instead of "
               "the arrival time")
        .param("log_rejections", &O::log_rejections, 0, 1000000, "",
               "log the first N rejected lines at warn level (all are counted)");
  }
  using Node::Node;

  void configure() override {
    SourceConfig c = params<SourceConfig>();
    const Options o = params<Options>();
    if (!c.tcp_init.empty() && c.tcp_init.back() != '\n') c.tcp_init += "\n";
    if (c.kind == "udp" && c.host.empty()) c.host = "0.0.0.0";
    try {
      source_ = make_source(c);
    } catch (const std::exception& e) {
      throw ConfigError(node_name() + ": " + e.what());
    }
    stop_at_end_ = o.stop_at_end;
    ParseOptions po;
    po.require_checksum = o.require_checksum;
    decoder_ = std::make_unique<StreamDecoder>(po);
    LocalFrame frame(o.origin_lat_deg, o.origin_lon_deg);
    NavOptions no;
    no.use_magnetic_heading = o.use_magnetic_heading;
    no.magnetic_variation_deg = o.magnetic_variation_deg;
    no.max_age_s = o.nav_max_age_s;
    own_ = std::make_unique<OwnShip>(frame, no);
    AisOptions ao;
    ao.max_age_s = o.ais_max_age_s;
    ao.fix_time_from_second = o.ais_fix_time_from_second;
    ais_ = std::make_unique<AisTable>(frame, ao);
    log_rejections_ = o.log_rejections;
  }

  void activate() override {
    try {
      source_->open();
    } catch (const std::exception& e) {
      throw Error(node_name() + ": " + e.what(), PEL_ERR_RUNTIME);
    }
    log_info("listening on " + source_->describe());
  }

  void step(int64_t now_ns) override {
    lines_.clear();
    source_->poll(now_ns, lines_);
    bool nav_changed = false, ais_changed = false;
    for (const auto& l : lines_) {
      std::vector<DecodedEvent> events;
      if (l.overflow) {
        // The splitter kept only the head; let the parser reject it as too long.
        events = decoder_->feed_line(l.text + std::string(kMaxLineLength, ' '));
      } else {
        events = decoder_->feed_line(l.text);
      }
      for (auto& e : events) handle(e, now_ns, nav_changed, ais_changed);
    }
    if (source_->finished() && !finished_) {
      finished_ = true;
      for (auto& e : decoder_->finish()) handle(e, now_ns, nav_changed, ais_changed);
    }
    if (nav_changed) {
      pel_nav_state_t m = own_->state(now_ns);
      publish(nav, m);
    }
    if (ais_changed) {
      targets_ = ais_->snapshot(now_ns);
      auto m = make_message<pel_ais_targets_t>(now_ns);
      m.targets = make_span(targets_);
      publish(ais, m);
    }
    if (finished_ && stop_at_end_ && !stop_requested_) {
      stop_requested_ = true;
      log_info(summary());
      request_stop("end of " + source_->describe());
    }
  }

  void deactivate() override {
    if (!stop_requested_) log_info(summary());
    source_->close();
  }

 private:
  void handle(DecodedEvent& e, int64_t now, bool& nav_changed, bool& ais_changed) {
    switch (e.kind) {
      case DecodedEvent::Kind::kNav:
        nav_changed |= own_->update(*e.nav, now);
        break;
      case DecodedEvent::Kind::kAis:
        ais_changed |= ais_->update(*e.ais, now);
        break;
      case DecodedEvent::Kind::kOther:
        break;
      case DecodedEvent::Kind::kRejected:
        if (logged_ < log_rejections_) {
          ++logged_;
          log_warn("line " + std::to_string(e.line) + " rejected (" +
                   reject_reason_name(e.rejection->reason) + "): " + e.rejection->detail +
                   (logged_ == log_rejections_ ? " [further rejections only counted]" : ""));
        }
        break;
    }
  }

  std::string summary() const {
    const auto& st = decoder_->stats();
    std::ostringstream o;
    o << source_->describe() << ": " << st.lines << " lines, " << st.nav << " nav, " << st.ais
      << " AIS, " << st.other << " other, " << st.rejected << " rejected";
    for (const auto& [reason, n] : st.rejected_by_reason) o << " " << reason << "=" << n;
    o << "; " << ais_->size() << " AIS targets";
    return o.str();
  }

  std::unique_ptr<Source> source_;
  std::unique_ptr<StreamDecoder> decoder_;
  std::unique_ptr<OwnShip> own_;
  std::unique_ptr<AisTable> ais_;
  std::vector<SourceLine> lines_;
  std::vector<pel_ais_target_t> targets_;
  bool stop_at_end_ = true, finished_ = false, stop_requested_ = false;
  int64_t log_rejections_ = 20, logged_ = 0;
};

PEL_REGISTER_NODE(NmeaInput);

}  // namespace pelorus::nmea_plugin

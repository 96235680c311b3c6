// org.pelorus.signalk.output — own ship, radar tracks, AIS targets and SB-MPC status as
// Signal K deltas to a server's WebSocket stream.
#include <pelorus/sdk/plugin.hpp>
#include <regex>

#include "common.hpp"
#include "delta.hpp"

namespace pelorus::signalk {

struct OutputConfig : Connection {
  OutputConfig() { url = "ws://localhost:3000/signalk/v1/stream?subscribe=none"; }
  double origin_lat_deg = 0.0, origin_lon_deg = 0.0;
  std::string source_label = "pelorus";
  std::string target_namespace = "pelorus";
  bool send_own_ship = true;
  bool include_preliminary = false;
  double min_existence = 0.0;
  double flush_s = 2.0;
};

class SignalkOutput : public Node {
 public:
  static constexpr Input<pel_nav_state_t> nav{"nav", 0, "own ship (NED of the origin)"};
  static constexpr Input<pel_tracks_t> tracks{"tracks", 0, "tracker output (NED of the origin)"};
  static constexpr Input<pel_ais_targets_t> ais{"ais", 0, "AIS targets (WGS-84)"};
  static constexpr Input<pel_colav_command_t> colav{"colav", 0, "SB-MPC command"};

  static PluginSpec spec() {
    PluginSpec s("org.pelorus.signalk.output", PEL_KIND_HARDWARE_DRIVER);
    s.name("Signal K output")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Sends Signal K delta messages over the WebSocket stream API on every input "
            "message: own ship (vessels.self navigation.*), every radar track as a vessel "
            "vessels.urn:mrn:signalk:uuid:... (position, COG/SOG, CPA/TCPA, pelorus.track.*), "
            "AIS targets in their MMSI contexts and SB-MPC status (vessels.self "
            "pelorus.colav.*). Never blocks the graph: a bounded queue (drop-oldest, counted) "
            "and reconnects with backoff.")
        .input(nav, &SignalkOutput::on_nav)
        .input(tracks, &SignalkOutput::on_tracks)
        .input(ais, &SignalkOutput::on_ais)
        .input(colav, &SignalkOutput::on_colav)
        .required("origin_lat_deg", &OutputConfig::origin_lat_deg, -90, 90, "deg",
                  "graph origin latitude (WGS-84)")
        .required("origin_lon_deg", &OutputConfig::origin_lon_deg, -180, 180, "deg",
                  "graph origin longitude (WGS-84)");
    connection_params<OutputConfig>(s)
        .param("source_label", &OutputConfig::source_label,
               "the updates' $source (letters, digits, '-', '_', '.')")
        .param("target_namespace", &OutputConfig::target_namespace,
               "hashed into the track uuids: give each system writing to one server its own")
        .param("send_own_ship", &OutputConfig::send_own_ship, "send the nav input as vessels.self")
        .param("include_preliminary", &OutputConfig::include_preliminary,
               "also send preliminary (not confirmed) tracks")
        .param("min_existence", &OutputConfig::min_existence, 0.0, 1.0, "",
               "skip tracks below this existence")
        .param("flush_s", &OutputConfig::flush_s, 0, 60, "s",
               "at the end of the run, wait up to this long for the queue to drain");
    return s;
  }
  using Node::Node;

  void configure() override {
    const OutputConfig c = params<OutputConfig>();
    opts_.frame = nmea::LocalFrame(c.origin_lat_deg, c.origin_lon_deg);
    opts_.source_label = c.source_label;
    static const std::regex label("^[A-Za-z0-9_.-]+$");
    if (!std::regex_match(opts_.source_label, label))
      throw ConfigError(node_name() + ": source_label '" + opts_.source_label +
                        "' must be letters, digits, '-', '_' or '.' (a Signal K sourceRef)");
    opts_.uuid_namespace = fnv1a32(c.target_namespace);
    send_own_ = c.send_own_ship;
    preliminary_ = c.include_preliminary;
    min_existence_ = c.min_existence;
    flush_s_ = c.flush_s;
    try {
      client_ = std::make_unique<StreamClient>(connection_options(c, node_name(), false));
    } catch (const std::exception& e) {
      throw ConfigError(node_name() + ": " + e.what());
    }
  }

  void activate() override {
    client_->start();
    log_info("sending Signal K deltas to " + client_->url());
  }

  void on_nav(const pel_nav_state_t& m) {
    before_input();
    nav_ = m;
    have_nav_ = true;
    if (send_own_) {
      if (auto d = encode_own_ship(nav_, nav_.header.stamp_ns, opts_)) push(*d);
    }
    forward_log(*this, *client_);
  }
  void on_tracks(const pel_tracks_t& m) {
    before_input();
    for (const pel_track_t& tr : Span<pel_track_t>(m.tracks)) {
      if (tr.status == PEL_TRACK_PRELIMINARY && !preliminary_) continue;
      if (tr.status != PEL_TRACK_TERMINATED && tr.existence < min_existence_) continue;
      auto d = encode_track(tr, have_nav_ ? &nav_ : nullptr, m.header.stamp_ns, opts_);
      if (d)
        push(*d);
      else
        ++skipped_;
    }
    forward_log(*this, *client_);
  }
  void on_ais(const pel_ais_targets_t& m) {
    before_input();
    for (const pel_ais_target_t& a : Span<pel_ais_target_t>(m.targets)) {
      auto d = encode_ais(a, m.header.stamp_ns, opts_);
      if (d)
        push(*d);
      else
        ++skipped_;
    }
    forward_log(*this, *client_);
  }
  void on_colav(const pel_colav_command_t& m) {
    before_input();
    push(encode_colav(m, m.header.stamp_ns, opts_));
    forward_log(*this, *client_);
  }

  void step(int64_t) override { forward_log(*this, *client_); }

  void deactivate() override {
    client_->stop(flush_s_);
    forward_log(*this, *client_);
    const ClientStats s = client_->stats();
    std::string line = client_->url() + ": " + stats_line(s);
    if (skipped_)
      line += "; " + std::to_string(skipped_) + " targets with a non-finite state skipped";
    if (s.dropped || s.sent < s.queued)
      log_warn(line);
    else
      log_info(line);
  }

 private:
  static constexpr int64_t kYear2001Ns = 978307200LL * 1000000000LL;
  // A wall clock counts from the epoch; a simulated one from the start of the run.
  void before_input() { opts_.timestamps = now_ns() > kYear2001Ns; }
  void push(const json& d) {
    client_->send(d.dump(-1, ' ', false, json::error_handler_t::replace));
  }
  EncodeOptions opts_;
  std::unique_ptr<StreamClient> client_;
  pel_nav_state_t nav_{};
  bool have_nav_ = false, send_own_ = true, preliminary_ = false;
  double min_existence_ = 0, flush_s_ = 2;
  uint64_t skipped_ = 0;
};

PEL_REGISTER_NODE(SignalkOutput);

}  // namespace pelorus::signalk

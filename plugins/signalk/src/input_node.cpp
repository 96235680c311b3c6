// org.pelorus.signalk.input — own-ship navigation from a Signal K server, an alternative to
// the NMEA input: the same NavState on the same port name (nav).
#include <pelorus/sdk/plugin.hpp>

#include "common.hpp"
#include "delta.hpp"
#include "pelorus/marine/angles.hpp"

namespace pelorus::signalk {

struct InputConfig : Connection {
  InputConfig() { url = "ws://localhost:3000/signalk/v1/stream?subscribe=self"; }
  double origin_lat_deg = 0.0, origin_lon_deg = 0.0;
  double nav_max_age_s = 5.0;
  int64_t log_rejections = 20;
};

class SignalkInput : public Node {
 public:
  static constexpr Output<pel_nav_state_t> nav{"nav",
                                               "own ship, NED of (origin_lat_deg, origin_lon_deg)"};

  static PluginSpec spec() {
    PluginSpec s("org.pelorus.signalk.input", PEL_KIND_HARDWARE_DRIVER);
    s.name("Signal K navigation input")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Subscribes to the own vessel on a Signal K server's WebSocket stream and publishes "
            "NavState (navigation.position, courseOverGroundTrue, speedOverGround, headingTrue, "
            "rateOfTurn) in the NED frame of the origin, like org.pelorus.nmea.input. Run it "
            "periodically (rate_hz); publishes when something new arrived.")
        .output(nav)
        .required("origin_lat_deg", &InputConfig::origin_lat_deg, -90, 90, "deg",
                  "graph origin latitude (WGS-84)")
        .required("origin_lon_deg", &InputConfig::origin_lon_deg, -180, 180, "deg",
                  "graph origin longitude (WGS-84)");
    connection_params<InputConfig>(s)
        .param("nav_max_age_s", &InputConfig::nav_max_age_s, 0.01, 3600, "s",
               "a nav component older than this loses its valid bit")
        .param("log_rejections", &InputConfig::log_rejections, 0, 1000000, "",
               "log the first N malformed messages / rejected values (all are counted)");
    return s;
  }
  using Node::Node;

  void configure() override {
    const InputConfig c = params<InputConfig>();
    frame_ = nmea::LocalFrame(c.origin_lat_deg, c.origin_lon_deg);
    max_age_ns_ = static_cast<int64_t>(c.nav_max_age_s * 1e9);
    log_rejections_ = c.log_rejections;
    try {
      client_ = std::make_unique<StreamClient>(connection_options(c, node_name(), true));
    } catch (const std::exception& e) {
      throw ConfigError(node_name() + ": " + e.what());
    }
  }

  void activate() override {
    client_->start();
    log_info("reading own-ship navigation from " + client_->url());
  }

  void step(int64_t now) override {
    bool changed = false;
    for (const std::string& text : client_->take_received()) {
      Decoded d = decode(text, self_);
      switch (d.kind) {
        case Decoded::Kind::kHello:
          if (!d.self.empty()) self_ = d.self;
          break;
        case Decoded::Kind::kMalformed:
          ++malformed_;
          reject(client_->url() + ": message ignored: " + d.error);
          break;
        case Decoded::Kind::kDelta:
          ++deltas_;
          if (d.rejected_values) {
            rejected_values_ += d.rejected_values;
            reject(client_->url() + ": " + std::to_string(d.rejected_values) +
                   " navigation value(s) of the wrong type, non-finite or out of range ignored");
          }
          changed |= apply(d.nav, now);
          break;
        case Decoded::Kind::kOther:
          break;
      }
    }
    forward_log(*this, *client_);
    // Also publish when a component just went stale, so consumers see the valid bit drop.
    const uint32_t valid = state(now).valid;
    if (changed || valid != last_valid_) {
      last_valid_ = valid;
      if (valid) publish(nav, state(now));
    }
  }

  void deactivate() override {
    client_->stop(0);
    forward_log(*this, *client_);
    log_info(client_->url() + ": " + stats_line(client_->stats()) + "; " + std::to_string(deltas_) +
             " own-ship deltas, " + std::to_string(malformed_) + " malformed messages, " +
             std::to_string(rejected_values_) + " rejected values");
  }

 private:
  bool apply(const NavUpdate& u, int64_t now) {
    bool c = false;
    if (u.lat_deg && u.lon_deg) {
      lat_ = *u.lat_deg, lon_ = *u.lon_deg, pos_ns_ = now, c = true;
    }
    if (u.cog_rad) cog_ = *u.cog_rad, cog_ns_ = now, c = true;
    if (u.sog_mps) sog_ = *u.sog_mps, sog_ns_ = now, c = true;
    if (u.heading_rad) heading_ = *u.heading_rad, heading_ns_ = now, c = true;
    if (u.rot_radps) rot_ = *u.rot_radps, rot_ns_ = now, c = true;
    return c;
  }
  bool fresh(int64_t t, int64_t now) const { return t != kNever && now - t <= max_age_ns_; }

  pel_nav_state_t state(int64_t now) const {
    pel_nav_state_t m{};
    m.header.struct_size = sizeof m;
    m.header.stamp_ns = now;
    if (fresh(pos_ns_, now)) {
      m.valid |= PEL_NAV_VALID_POSITION | PEL_NAV_VALID_LATLON;
      frame_.to_ned(lat_, lon_, m.north_m, m.east_m);
      m.lat_rad = lat_ * nmea::LocalFrame::kDeg;
      m.lon_rad = lon_ * nmea::LocalFrame::kDeg;
    }
    const bool heading = fresh(heading_ns_, now);
    if (heading) {
      m.valid |= PEL_NAV_VALID_HEADING;
      m.heading_rad = marine::wrap_to_pi(heading_);
    }
    if (fresh(cog_ns_, now) && fresh(sog_ns_, now)) {
      m.valid |= PEL_NAV_VALID_VELOCITY;
      m.speed_mps = sog_;
      m.course_rad = marine::wrap_to_pi(cog_);
      // Body-fixed velocity over ground from SOG/COG and heading (crab angle), as the NMEA
      // input does; without a heading the bow is assumed along the course.
      const double crab = heading ? marine::wrap_to_pi(m.course_rad - m.heading_rad) : 0.0;
      m.surge_mps = m.speed_mps * std::cos(crab);
      m.sway_mps = m.speed_mps * std::sin(crab);
    }
    if (fresh(rot_ns_, now)) m.yaw_rate_radps = rot_;
    return m;
  }

  void reject(const std::string& what) {
    if (logged_ >= log_rejections_) return;
    ++logged_;
    log_warn(what + (logged_ == log_rejections_ ? " [further ones only counted]" : ""));
  }

  static constexpr int64_t kNever = INT64_MIN;
  nmea::LocalFrame frame_;
  std::unique_ptr<StreamClient> client_;
  std::string self_;
  int64_t max_age_ns_ = 5000000000;
  double lat_ = 0, lon_ = 0, cog_ = 0, sog_ = 0, heading_ = 0, rot_ = 0;
  int64_t pos_ns_ = kNever, cog_ns_ = kNever, sog_ns_ = kNever, heading_ns_ = kNever,
          rot_ns_ = kNever;
  uint32_t last_valid_ = 0;
  uint64_t deltas_ = 0, malformed_ = 0, rejected_values_ = 0;
  int64_t log_rejections_ = 20, logged_ = 0;
};

PEL_REGISTER_NODE(SignalkInput);

}  // namespace pelorus::signalk

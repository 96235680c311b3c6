// org.pelorus.los_guidance: waypoint following with pelorus::marine's
// lookahead LOS law, as a graph node.
//
// The mission comes either from a scenario file (the own ship's waypoints and
// per-leg speeds, so the simulator and guidance always agree on the mission)
// or from an inline `waypoints` list. nav is cached in on_input; each step
// (periodic, or triggered by nav) publishes the GuidanceReference for the
// latest position. Until the first nav message nothing is published.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstring>
#include <optional>
#include <pelorus/sdk/kinds.hpp>

#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::los_guidance {

namespace {

// Parses the `waypoints` parameter: a YAML list of {north, east, speed}
// (metres in the local NED frame, m/s on the leg ending at the waypoint).
std::vector<marine::Waypoint> parse_waypoints(const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("parameter 'waypoints': malformed YAML: " + e.msg);
  }
  if (!root.IsSequence())
    throw ConfigError("parameter 'waypoints' must be a list of {north, east, speed}");
  std::vector<marine::Waypoint> out;
  for (size_t i = 0; i < root.size(); ++i) {
    const YAML::Node w = root[i];
    const std::string at = "parameter 'waypoints'[" + std::to_string(i) + "]";
    if (!w.IsMap()) throw ConfigError(at + " must be a mapping {north, east, speed}");
    for (auto it = w.begin(); it != w.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (k != "north" && k != "east" && k != "speed")
        throw ConfigError(at + ": unknown key '" + k + "' (allowed: north, east, speed)");
    }
    auto num = [&](const char* key) {
      const YAML::Node n = w[key];
      if (!n) throw ConfigError(at + ": missing '" + key + "'");
      double v = 0.0;
      try {
        v = n.as<double>();
      } catch (const YAML::Exception&) {
        throw ConfigError(at + "." + key + " must be a number, got '" + n.Scalar() + "'");
      }
      if (!std::isfinite(v)) throw ConfigError(at + "." + key + " must be finite");
      return v;
    };
    marine::Waypoint wp{num("north"), num("east"), num("speed")};
    if (wp.speed < 0.0) throw ConfigError(at + ".speed must not be negative");
    out.push_back(wp);
  }
  if (out.size() < 2) throw ConfigError("parameter 'waypoints' needs at least 2 waypoints");
  return out;
}

}  // namespace

struct Params {
  std::string scenario;                  // empty: none
  std::optional<std::string> waypoints;  // YAML list
  double lookahead_m = 145.0;
  double switch_radius_m = 20.0;
  bool switch_on_pass = true;
  double max_speed_mps = 0.0;
};

class LosGuidanceNode : public Guidance {
 public:
  static PluginSpec spec() {
    return base_spec("org.pelorus.los_guidance")
        .name("LOS guidance")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Lookahead line-of-sight waypoint following (desired course and speed per leg)")
        .describe("nav", "own-ship position")
        .describe("guidance", "chi_d, u_d, cross-track error, active leg")
        .path("scenario", &Params::scenario, false,
              "take the own ship's waypoints and speeds from this scenario")
        .yaml("waypoints", &Params::waypoints, false,
              "list of {north, east, speed} [m, m, m/s] if no scenario")
        .param("lookahead_m", &Params::lookahead_m, 1.0, 1e5, "m", "LOS lookahead distance Delta")
        .param("switch_radius_m", &Params::switch_radius_m, 0.0, 1e5, "m",
               "waypoint acceptance (switching) radius")
        .param("switch_on_pass", &Params::switch_on_pass,
               "also switch once past the waypoint along the track")
        .param("max_speed_mps", &Params::max_speed_mps, 0.0, 1e3, "m/s",
               "clamp the mission speeds to this (0 = no clamp), e.g. the vessel's top speed");
  }
  using Guidance::Guidance;

  void configure() override {
    const Params p = params<Params>();
    const std::string& scen = p.scenario;
    const bool have_wps =
        p.waypoints && !p.waypoints->empty() && *p.waypoints != "~" && *p.waypoints != "null";
    if (scen.empty() == !have_wps)
      throw ConfigError("give exactly one of 'scenario' and 'waypoints'");
    std::vector<marine::Waypoint> wps;
    if (!scen.empty()) {
      scenario::Scenario s;
      try {
        s = scenario::load_scenario(scen);
      } catch (const scenario::ScenarioError& e) {
        throw ConfigError(e.what());
      }
      if (const double vmax = p.max_speed_mps; vmax > 0.0 && scenario::clamp_own_speeds(s, vmax))
        log_warn(s.warnings.back());
      for (const auto& w : s.own_mission) wps.push_back({w.north_m, w.east_m, w.speed_mps});
    } else {
      wps = parse_waypoints(*p.waypoints);
      if (const double vmax = p.max_speed_mps; vmax > 0.0) {
        bool clamped = false;
        for (auto& w : wps)
          if (w.speed > vmax) {
            w.speed = vmax;
            clamped = true;
          }
        if (clamped) log_warn("mission speeds clamped to max_speed_mps");
      }
    }
    marine::LosParams lp;
    lp.lookahead_m = p.lookahead_m;
    lp.acceptance_radius_m = p.switch_radius_m;
    lp.switch_on_pass = p.switch_on_pass;
    try {
      los_.emplace(std::move(wps), lp);
    } catch (const std::exception& e) {
      throw ConfigError(std::string("invalid mission: ") + e.what());
    }
  }

  void on_nav(const pel_nav_state_t& message) override {
    // A sender built with an older, shorter NavState: read only what it sent.
    pel_nav_state_t n{};
    std::memcpy(&n, &message, std::min<size_t>(sizeof n, message.header.struct_size));
    if (!(n.valid & PEL_NAV_VALID_POSITION) || !std::isfinite(n.north_m) ||
        !std::isfinite(n.east_m))
      return;  // no usable position: keep the previous one
    nav_ = n;
  }

  void step(int64_t now_ns) override {
    if (!nav_) return;
    const marine::Reference r = los_->update(nav_->north_m, nav_->east_m);
    auto m = make_message<pel_guidance_reference_t>(now_ns);
    m.course_rad = r.course;
    m.speed_mps = r.speed;
    m.cross_track_m = r.cross_track;
    m.along_track_m = r.along_track;
    m.leg = r.leg;
    m.finished = r.finished ? 1u : 0u;
    if (r.finished && !reported_finish_) {
      reported_finish_ = true;
      log_info("last waypoint reached");
    }
    publish(out::guidance, m);
  }

 private:
  std::optional<marine::LosGuidance> los_;
  std::optional<pel_nav_state_t> nav_;
  bool reported_finish_ = false;
};

PEL_REGISTER_NODE(LosGuidanceNode);

}  // namespace pelorus::los_guidance

PEL_PLUGIN_LIBRARY();

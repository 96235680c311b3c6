// org.pelorus.autopilot_pd: the PD course / feedback-linearising speed autopilot
// of pelorus::marine as a graph node. Computes on every NavState (configure it
// with `trigger: nav`) from the latest GuidanceReference and, if connected and
// fresh, the ColavCommand of SB-MPC.
#include <cmath>
#include <memory>
#include <pelorus/sdk/plugin.hpp>
#include <string>

#include "autopilot_pd_core.hpp"
#include "pelorus/marine/angles.hpp"

namespace pelorus::autopilot_pd {
namespace {

enum Port : uint32_t { kNav = 0, kGuidance = 1, kColav = 2 };

class AutopilotPdNode : public Node {
 public:
  static PluginSpec spec() {
    return PluginSpec("org.pelorus.autopilot_pd", PEL_KIND_CONTROLLER)
        .name("PD course autopilot")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "PD heading control with yaw-rate damping, crab-angle compensation and a turn-rate "
            "limit, plus feedback-linearising speed control, on the 3-DOF vessel model of "
            "pelorus::marine (the same code SB-MPC predicts with). chi_c = chi_d + chi_m, "
            "u_c = u_d * u_m.")
        .input<pel_nav_state_t>("nav", PEL_PORT_REQUIRED,
                                "own-ship state; each message triggers one command")
        .input<pel_guidance_reference_t>("guidance", PEL_PORT_REQUIRED,
                                         "chi_d, u_d from LOS guidance (latest kept)")
        .input<pel_colav_command_t>("colav", 0,
                                    "optional SB-MPC modification (offsets or references)")
        .output<pel_actuator_command_t>("actuator", "saturated body forces tau = (X, Y, N)")
        .param_path("vessel", true, "vessel parameter YAML (configs/vessels/*.yaml)")
        .param_double("kp_u", -1.0, -1.0, 100.0, "1/s",
                      "speed loop gain; -1 = value of the vessel file")
        .param_double("ki_u", -1.0, -1.0, 100.0, "1/s^2",
                      "speed integral gain (anti-windup); -1 = vessel file")
        .param_double("kp_psi", -1.0, -1.0, 1000.0, "1/s^2", "heading loop gain; -1 = vessel file")
        .param_double("kd_psi", -1.0, -1.0, 100.0, "s",
                      "yaw-rate damping time constant; -1 = vessel file")
        .param_double("ki_psi", -1.0, -1.0, 100.0, "1/s^3",
                      "heading integral gain (anti-windup); -1 = vessel file")
        .param_double("yaw_rate_max_deg_s", -1.0, -1.0, 180.0, "deg/s",
                      "turn-rate limit of the heading loop, 0 = none; -1 = vessel file")
        .param_int("crab_compensation", -1, -1, 1,
                   "course-to-heading crab-angle compensation: 1 on, 0 off, -1 = vessel file")
        .param_double("crab_filter_time_s", -1.0, -1.0, 1000.0, "s",
                      "low-pass time constant of the crab angle; -1 = vessel file")
        .param_double("colav_timeout_s", 15.0, 0.0, 3600.0, "s",
                      "ignore a ColavCommand older than this (0 = never)")
        .param_double("guidance_timeout_s", 5.0, 0.0, 3600.0, "s",
                      "older guidance: hold course, zero speed (0 = never)");
  }

  using Node::Node;

  void configure() override {
    CoreConfig cfg;
    const std::string path = param_string("vessel");
    if (path.empty()) throw ConfigError("parameter 'vessel' is empty");
    try {
      cfg.vessel = marine::load_vessel_params(path);
    } catch (const marine::ParamError& e) {
      throw ConfigError(std::string("parameter 'vessel': ") + e.what());
    }
    marine::AutopilotGains& g = cfg.vessel.autopilot;
    override_gain("kp_u", g.kp_u);
    override_gain("ki_u", g.ki_u);
    override_gain("kp_psi", g.kp_psi);
    override_gain("kd_psi", g.kd_psi);
    override_gain("ki_psi", g.ki_psi);
    override_gain("crab_filter_time_s", g.crab_filter_time_s);
    double rmax = -1.0;
    override_gain("yaw_rate_max_deg_s", rmax);
    if (rmax >= 0.0) g.yaw_rate_max_radps = marine::deg2rad(rmax);
    const int64_t crab = param_int("crab_compensation");
    if (crab >= 0) g.crab_compensation = crab == 1;
    cfg.colav_timeout_s = param_double("colav_timeout_s");
    cfg.guidance_timeout_s = param_double("guidance_timeout_s");
    try {
      marine::validate_vessel_params(cfg.vessel, path);
    } catch (const marine::ParamError& e) {
      throw ConfigError(e.what());
    }
    core_ = std::make_unique<AutopilotPdCore>(cfg);
    log_info("vessel '" + cfg.vessel.name + "' from " + path + ": kp_u " + num(g.kp_u) +
             ", kp_psi " + num(g.kp_psi) + ", kd_psi " + num(g.kd_psi) + ", ki_u " + num(g.ki_u) +
             ", ki_psi " + num(g.ki_psi));
  }

  void on_input(uint32_t port, const void* msg) override {
    std::string why;
    switch (port) {
      case kNav:
        nav_ = *static_cast<const pel_nav_state_t*>(msg);
        fresh_nav_ = true;
        return;
      case kGuidance:
        why = core_->on_guidance(*static_cast<const pel_guidance_reference_t*>(msg));
        break;
      case kColav:
        why = core_->on_colav(*static_cast<const pel_colav_command_t*>(msg));
        break;
      default:
        throw Error("input on unknown port " + std::to_string(port));
    }
    if (!why.empty()) warn_limited(why);
  }

  void step(int64_t) override {
    if (!fresh_nav_) return;  // only react to new navigation data
    fresh_nav_ = false;
    std::string why;
    const auto out = core_->on_nav(nav_, &why);
    if (!out) {
      // The first nav of a run usually arrives before the first guidance (same
      // tick, scheduling order): expected, so only noted; later gaps are warnings.
      if (!published_ && !core_->has_guidance()) {
        if (!startup_noted_) log_info(why + " (waiting)");
        startup_noted_ = true;
        return;
      }
      warn_limited(why);
      return;
    }
    publish(0, out->command);
    published_ = true;
  }

 private:
  void override_gain(const char* name, double& gain) const {
    const double v = param_double(name);
    if (v == -1.0) return;
    if (v < 0.0)
      throw ConfigError(std::string("parameter '") + name + "' = " + num(v) +
                        ": must be >= 0 (or -1 for the vessel file's value)");
    gain = v;
  }
  // A broken input stream must be visible but not flood the log at 10 Hz.
  void warn_limited(const std::string& why) {
    ++warnings_;
    if (warnings_ <= 5 || (warnings_ & (warnings_ - 1)) == 0)
      log_warn(why + " (occurrence " + std::to_string(warnings_) + ")");
  }
  static std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }

  std::unique_ptr<AutopilotPdCore> core_;
  pel_nav_state_t nav_{};
  bool fresh_nav_ = false;
  bool published_ = false;
  bool startup_noted_ = false;
  uint64_t warnings_ = 0;
};

PEL_REGISTER_NODE(AutopilotPdNode);

}  // namespace
}  // namespace pelorus::autopilot_pd

PEL_PLUGIN_LIBRARY();

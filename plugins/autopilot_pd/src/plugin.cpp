// org.pelorus.autopilot_pd: the PD course / feedback-linearising speed autopilot
// of pelorus::marine as a graph node. Computes on every NavState (configure it
// with `trigger: nav`) from the latest GuidanceReference and, if connected and
// fresh, the ColavCommand of SB-MPC.
#include <cmath>
#include <memory>
#include <optional>
#include <pelorus/sdk/kinds.hpp>
#include <string>

#include "autopilot_pd_core.hpp"
#include "pelorus/marine/angles.hpp"

namespace pelorus::autopilot_pd {
namespace {

// The vessel file gives every gain; a gain set here replaces the file's value.
struct Params {
  std::string vessel;
  std::optional<double> kp_u, ki_u, kp_psi, kd_psi, ki_psi;
  std::optional<double> yaw_rate_max_deg_s;
  std::optional<bool> crab_compensation;
  std::optional<double> crab_filter_time_s;
  double colav_timeout_s = 15.0;
  double guidance_timeout_s = 5.0;
};

class AutopilotPdNode : public Controller {
 public:
  static PluginSpec spec() {
    return base_spec("org.pelorus.autopilot_pd")
        .name("PD course autopilot")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "PD heading control with yaw-rate damping, crab-angle compensation and a turn-rate "
            "limit, plus feedback-linearising speed control, on the 3-DOF vessel model of "
            "pelorus::marine (the same code SB-MPC predicts with). chi_c = chi_d + chi_m, "
            "u_c = u_d * u_m.")
        .describe("nav", "own-ship state; each message triggers one command")
        .describe("guidance", "chi_d, u_d from LOS guidance (latest kept)")
        .describe("colav", "optional SB-MPC modification (offsets or references)")
        .describe("actuator", "saturated body forces tau = (X, Y, N)")
        .path("vessel", &Params::vessel, true, "vessel parameter YAML (configs/vessels/*.yaml)")
        .param("kp_u", &Params::kp_u, 0.0, 100.0, "1/s",
               "speed loop gain; absent = value of the vessel file")
        .param("ki_u", &Params::ki_u, 0.0, 100.0, "1/s^2",
               "speed integral gain (anti-windup); absent = vessel file")
        .param("kp_psi", &Params::kp_psi, 0.0, 1000.0, "1/s^2",
               "heading loop gain; absent = vessel file")
        .param("kd_psi", &Params::kd_psi, 0.0, 100.0, "s",
               "yaw-rate damping time constant; absent = vessel file")
        .param("ki_psi", &Params::ki_psi, 0.0, 100.0, "1/s^3",
               "heading integral gain (anti-windup); absent = vessel file")
        .param("yaw_rate_max_deg_s", &Params::yaw_rate_max_deg_s, 0.0, 180.0, "deg/s",
               "turn-rate limit of the heading loop, 0 = none; absent = vessel file")
        .param("crab_compensation", &Params::crab_compensation,
               "course-to-heading crab-angle compensation; absent = vessel file")
        .param("crab_filter_time_s", &Params::crab_filter_time_s, 0.0, 1000.0, "s",
               "low-pass time constant of the crab angle; absent = vessel file")
        .param("colav_timeout_s", &Params::colav_timeout_s, 0.0, 3600.0, "s",
               "ignore a ColavCommand older than this (0 = never)")
        .param("guidance_timeout_s", &Params::guidance_timeout_s, 0.0, 3600.0, "s",
               "older guidance: hold course, zero speed (0 = never)");
  }

  using Controller::Controller;

  void configure() override {
    const Params p = params<Params>();
    CoreConfig cfg;
    if (p.vessel.empty()) throw ConfigError("parameter 'vessel' is empty");
    try {
      cfg.vessel = marine::load_vessel_params(p.vessel);
    } catch (const marine::ParamError& e) {
      throw ConfigError(std::string("parameter 'vessel': ") + e.what());
    }
    marine::AutopilotGains& g = cfg.vessel.autopilot;
    g.kp_u = p.kp_u.value_or(g.kp_u);
    g.ki_u = p.ki_u.value_or(g.ki_u);
    g.kp_psi = p.kp_psi.value_or(g.kp_psi);
    g.kd_psi = p.kd_psi.value_or(g.kd_psi);
    g.ki_psi = p.ki_psi.value_or(g.ki_psi);
    g.crab_filter_time_s = p.crab_filter_time_s.value_or(g.crab_filter_time_s);
    if (p.yaw_rate_max_deg_s) g.yaw_rate_max_radps = marine::deg2rad(*p.yaw_rate_max_deg_s);
    g.crab_compensation = p.crab_compensation.value_or(g.crab_compensation);
    cfg.colav_timeout_s = p.colav_timeout_s;
    cfg.guidance_timeout_s = p.guidance_timeout_s;
    try {
      marine::validate_vessel_params(cfg.vessel, p.vessel);
    } catch (const marine::ParamError& e) {
      throw ConfigError(e.what());
    }
    core_ = std::make_unique<AutopilotPdCore>(cfg);
    log_info("vessel '" + cfg.vessel.name + "' from " + p.vessel + ": kp_u " + num(g.kp_u) +
             ", kp_psi " + num(g.kp_psi) + ", kd_psi " + num(g.kd_psi) + ", ki_u " + num(g.ki_u) +
             ", ki_psi " + num(g.ki_psi));
  }

  void on_nav(const pel_nav_state_t& n) override {
    nav_ = n;
    fresh_nav_ = true;
  }
  void on_guidance(const pel_guidance_reference_t& g) override { warn_if(core_->on_guidance(g)); }
  void on_colav(const pel_colav_command_t& c) override { warn_if(core_->on_colav(c)); }

  void step(int64_t) override {
    if (!fresh_nav_) return;  // only react to new navigation data
    fresh_nav_ = false;
    std::string why;
    const auto res = core_->on_nav(nav_, &why);
    if (!res) {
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
    publish(out::actuator, res->command);
    published_ = true;
  }

 private:
  void warn_if(const std::string& why) {
    if (!why.empty()) warn_limited(why);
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

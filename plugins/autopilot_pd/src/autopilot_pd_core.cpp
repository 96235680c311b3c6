// autopilot_pd core (see autopilot_pd_core.hpp).
#include "autopilot_pd_core.hpp"

#include <algorithm>
#include <cmath>

#include "pelorus/marine/angles.hpp"

namespace pelorus::autopilot_pd {
namespace {

double age_s(int64_t now_ns, int64_t stamp_ns) {
  return double(now_ns - stamp_ns) * 1e-9;
}

}  // namespace

AutopilotPdCore::AutopilotPdCore(const CoreConfig& cfg)
    : cfg_(cfg), autopilot_(marine::VesselModel(cfg.vessel), cfg.vessel.autopilot) {}

std::string AutopilotPdCore::on_guidance(const pel_guidance_reference_t& g) {
  if (!std::isfinite(g.course_rad) || !std::isfinite(g.speed_mps))
    return "guidance with non-finite course/speed ignored";
  if (g.speed_mps < 0.0) return "guidance with negative speed ignored";
  guidance_ = g;
  return {};
}

std::string AutopilotPdCore::on_colav(const pel_colav_command_t& c) {
  if (c.mode == PEL_COLAV_OFFSETS) {
    if (!std::isfinite(c.course_offset_rad) || !std::isfinite(c.speed_factor))
      return "COLAV command with non-finite offsets ignored";
    if (c.speed_factor < 0.0) return "COLAV command with negative speed factor ignored";
  } else if (c.mode == PEL_COLAV_REFERENCES) {
    if (!std::isfinite(c.course_ref_rad) || !std::isfinite(c.speed_ref_mps))
      return "COLAV command with non-finite references ignored";
    if (c.speed_ref_mps < 0.0) return "COLAV command with negative speed reference ignored";
  } else {
    return "COLAV command with unknown mode " + std::to_string(c.mode) + " ignored";
  }
  colav_ = c;
  return {};
}

std::optional<CoreOutput> AutopilotPdCore::on_nav(const pel_nav_state_t& nav, std::string* why) {
  auto fail = [&](const char* m) {
    if (why) *why = m;
    return std::nullopt;
  };
  constexpr uint32_t kNeed = PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
  if ((nav.valid & kNeed) != kNeed) return fail("nav without valid heading/velocity");
  if (!std::isfinite(nav.heading_rad) || !std::isfinite(nav.surge_mps) ||
      !std::isfinite(nav.sway_mps) || !std::isfinite(nav.yaw_rate_radps))
    return fail("nav with non-finite heading/velocity");
  if (!guidance_) return fail("no guidance reference received yet");

  const int64_t now = nav.header.stamp_ns;
  double dt = 0.0;
  if (have_nav_) dt = std::clamp(double(now - last_nav_ns_) * 1e-9, 0.0, cfg_.max_dt_s);
  have_nav_ = true;
  last_nav_ns_ = now;

  CoreOutput out;
  double chi = guidance_->course_rad, u = guidance_->speed_mps;
  if (cfg_.guidance_timeout_s > 0.0 &&
      age_s(now, guidance_->header.stamp_ns) > cfg_.guidance_timeout_s) {
    // Stale guidance: keep the course sailed when it went stale, stop making way.
    chi = held_course_;
    u = 0.0;
  } else {
    held_course_ = chi;
  }
  if (colav_ &&
      !(cfg_.colav_timeout_s > 0.0 && age_s(now, colav_->header.stamp_ns) > cfg_.colav_timeout_s)) {
    if (colav_->mode == PEL_COLAV_REFERENCES) {
      chi = colav_->course_ref_rad;
      u = colav_->speed_ref_mps;
    } else {
      chi += colav_->course_offset_rad;
      u *= colav_->speed_factor;
    }
    out.colav_applied = true;
  }
  out.course_cmd = marine::wrap_to_pi(chi);
  out.speed_cmd = u;

  marine::VesselState s;
  s.north = nav.north_m;
  s.east = nav.east_m;
  s.heading = marine::wrap_to_pi(nav.heading_rad);
  s.u = nav.surge_mps;
  s.v = nav.sway_mps;
  s.r = nav.yaw_rate_radps;
  const marine::Tau tau = autopilot_.compute(s, out.course_cmd, out.speed_cmd, dt);

  out.command.header.struct_size = sizeof(pel_actuator_command_t);
  out.command.header.stamp_ns = now;
  out.command.surge_force_n = tau.surge_n;
  out.command.sway_force_n = tau.sway_n;
  out.command.yaw_moment_nm = tau.yaw_nm;
  out.command.rudder_rad = 0.0;  // force-level model: no rudder angle
  return out;
}

}  // namespace pelorus::autopilot_pd

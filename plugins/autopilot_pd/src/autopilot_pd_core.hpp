// Framework-free core of the autopilot_pd plugin: caches the latest guidance and
// collision-avoidance commands, combines them (chi_c = chi_d + chi_m,
// u_c = u_d u_m, or COLAV references), validates inputs and runs the one
// pelorus::marine::Autopilot on each navigation update. Kept apart from the
// Node so it can be unit-tested without a host.
#pragma once

#include <pelorus/abi/messages.h>

#include <cstdint>
#include <optional>
#include <string>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/vessel_params.hpp"

namespace pelorus::autopilot_pd {

struct CoreConfig {
  marine::VesselParams vessel;  ///< includes the autopilot gains to use
  /// [s] a COLAV command older than this is ignored (guidance alone); 0 = never.
  double colav_timeout_s = 15.0;
  /// [s] guidance older than this: hold the last course, command zero speed; 0 = never.
  double guidance_timeout_s = 5.0;
  /// [s] integrator step clamp when nav messages are far apart (restart, dropouts).
  double max_dt_s = 1.0;
};

/// What the core decided for one nav update.
struct CoreOutput {
  pel_actuator_command_t command{};
  double course_cmd = 0.0;  ///< chi_c used [rad]
  double speed_cmd = 0.0;   ///< u_c used [m/s]
  bool colav_applied = false;
};

class AutopilotPdCore {
 public:
  explicit AutopilotPdCore(const CoreConfig& cfg);

  /// Returns a non-empty reason if the message was rejected (NaN, bad factor...).
  std::string on_guidance(const pel_guidance_reference_t& g);
  std::string on_colav(const pel_colav_command_t& c);

  /// Computes the actuator command for this nav sample. Returns std::nullopt with
  /// `why` set when no command can be computed (no guidance yet, invalid nav).
  std::optional<CoreOutput> on_nav(const pel_nav_state_t& nav, std::string* why);

  bool has_guidance() const { return guidance_.has_value(); }
  const marine::Autopilot& autopilot() const { return autopilot_; }
  const CoreConfig& config() const { return cfg_; }

 private:
  CoreConfig cfg_;
  marine::Autopilot autopilot_;
  std::optional<pel_guidance_reference_t> guidance_;
  std::optional<pel_colav_command_t> colav_;
  int64_t last_nav_ns_ = 0;
  bool have_nav_ = false;
  double held_course_ = 0.0;
};

}  // namespace pelorus::autopilot_pd

// Parameters of a 3-DOF surface-vessel model and its default autopilot gains,
// and their loader from YAML (configs/vessels/*.yaml).
//
// Hydrodynamic coefficients follow Fossen's notation with Fossen's signs: added
// mass derivatives (X_udot, ...) and damping derivatives (X_u, X_uu, ...) are
// normally negative, so that M_A = -diag(X_udot, ...) and D(nu) = -diag(X_u + ...)
// are positive. The loader rejects a dissipative derivative with the wrong sign
// because it would make the "damping" an energy source. See libs/marine/README.md
// for the YAML format.
#pragma once

#include <stdexcept>
#include <string>

namespace pelorus::marine {

/// How the yaw moment is produced from the actuator command.
enum class YawActuation {
  /// As in the Telemetron reference model: one lateral force Fy (rudder) at a lever
  /// arm; tau_N = rudder_lever_m * Fy. The commanded yaw moment is ignored.
  kRudderLever,
  /// Independent yaw moment (e.g. azimuth thrusters), clamped to yaw_moment_nm limits.
  kIndependent,
};

/// Default gains of the PD course autopilot + feedback-linearising speed controller.
/// Stored with the vessel because they are tuned for it, and because the SB-MPC
/// own-ship predictor must use exactly the gains of the autopilot on board.
struct AutopilotGains {
  double kp_u = 1.0;    ///< [1/s] speed loop: u_dot = kp_u (u_c - u) (+ integral)
  double ki_u = 0.0;    ///< [1/s^2] speed integral gain (0 = off)
  double kp_psi = 5.0;  ///< [1/s^2] heading loop: r_dot = kp_psi (e_psi - kd_psi r) (+ integral)
  double kd_psi = 1.0;  ///< [s] yaw-rate damping time constant
  double ki_psi = 0.0;  ///< [1/s^3] heading integral gain (0 = off)
  /// [rad/s] turn-rate limit of the heading loop (0 = none): the proportional error is
  /// clamped to +-kd_psi * yaw_rate_max, so a large course change is sailed at about
  /// this rate instead of spinning up to what the rudder allows and overshooting.
  /// Default 15 deg/s, the Telemetron r_max of the reference.
  double yaw_rate_max_radps = 0.2617993877991494;
  /// Crab-angle compensation: command heading psi_c = chi_c - beta, beta = atan2(v, u).
  bool crab_compensation = true;
  /// Below this speed over ground [m/s] beta is not defined well; no compensation.
  double crab_min_speed_mps = 0.5;
  /// |beta| used for compensation is clamped to this [rad] (guards reversing/drifting).
  double crab_max_rad = 0.6;
  /// [s] first-order low-pass on beta (0 = none). The sway mode of a planing hull is
  /// slow and lightly damped; feeding the raw transient sway of a turn back into the
  /// heading command makes the course overshoot and ring. The filtered beta still
  /// converges to the steady crab angle (current, wind), which is what must be
  /// compensated for zero steady-state course error.
  double crab_filter_time_s = 10.0;
  /// [rad/s] the beta filter holds its value while |r| exceeds this (0 = never holds).
  double crab_freeze_yaw_rate_radps = 0.02;
  /// Integrator clamp, in units of the integrated error (m/s*s or rad*s).
  double integral_limit_u = 5.0;
  double integral_limit_psi = 0.5;
};

/// Everything needed to build a VesselModel and Autopilot.
struct VesselParams {
  std::string name;          ///< free text, e.g. "telemetron"
  std::string source;        ///< file the values came from ("" if built in code)
  double length_m = 0.0;     ///< length overall (used for safety radii / rendering)
  double width_m = 0.0;      ///< beam
  double max_speed_mps = 0;  ///< nominal maximum speed (documentation; 0 = unknown)

  // Rigid body
  double mass_kg = 0.0;         ///< m
  double inertia_z_kgm2 = 0.0;  ///< I_z about the body origin's z axis
  double cg_x_m = 0.0;          ///< x_g, CG ahead of the body origin

  // Added mass (Fossen signs, normally <= 0)
  double X_udot = 0.0, Y_vdot = 0.0, Y_rdot = 0.0, N_vdot = 0.0, N_rdot = 0.0;

  // Damping (Fossen signs; diagonal terms must be <= 0)
  double X_u = 0.0, Y_v = 0.0, Y_r = 0.0, N_v = 0.0, N_r = 0.0;  ///< linear
  double X_uu = 0.0, Y_vv = 0.0, N_rr = 0.0;                     ///< quadratic, X_|u|u etc.
  double X_uuu = 0.0, Y_vvv = 0.0, N_rrr = 0.0;                  ///< cubic

  // Actuator limits (body frame)
  double surge_force_min_n = 0.0, surge_force_max_n = 0.0;  ///< Fx range
  double sway_force_min_n = 0.0, sway_force_max_n = 0.0;    ///< Fy range
  YawActuation yaw_actuation = YawActuation::kRudderLever;
  double rudder_lever_m = 0.0;                              ///< tau_N = lever * Fy (kRudderLever)
  double yaw_moment_min_nm = 0.0, yaw_moment_max_nm = 0.0;  ///< (kIndependent)

  AutopilotGains autopilot;  ///< defaults for this vessel (YAML section `autopilot`)
};

/// Thrown for any invalid parameter file or value; what() is "file:line:col: reason".
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Loads a vessel YAML file. Throws ParamError naming file:line and the field for an
/// unreadable file, unknown key, missing required key, non-number, NaN/inf,
/// non-positive mass/inertia/length, inverted limits or damping of the wrong sign.
VesselParams load_vessel_params(const std::string& path);

/// Same, from YAML text; `origin` is the name used in error messages.
VesselParams parse_vessel_params(const std::string& yaml_text, const std::string& origin);

/// Checks physical consistency of already-filled parameters (also called by the
/// loaders). Throws ParamError prefixed with `origin`.
void validate_vessel_params(const VesselParams& p, const std::string& origin = "VesselParams");

/// The Telemetron reference values (NTNU psbmpc ship_model.cpp and colav-simulator models.py agree,
/// length/width from the paper's Table I), for tests and tools that need a vessel
/// without a file. configs/vessels/telemetron.yaml holds the same numbers.
VesselParams telemetron_params();

}  // namespace pelorus::marine

// 3-DOF (surge, sway, yaw) surface-vessel model of the paper's Section III-A:
//
//   eta_dot = R(psi) nu,   M nu_dot + C(nu) nu + D(nu) nu = tau
//
// with M = M_RB + M_A, C = C_RB(nu) + C_A(nu_r), D(nu_r) linear + quadratic +
// cubic, nu_r = nu - nu_c for an optional constant, irrotational ocean current.
// The same model integrates the simulated own ship / obstacle vessels and is
// used inside SB-MPC's own-ship prediction. It is a small value type with no
// heap members, so copying it into predictors and controllers is free.
//
// Frames: eta = (north, east, heading psi) in local NED; nu = (u, v, r) body
// fixed (x forward, y starboard, r positive turning to starboard), velocities
// relative to ground. Units SI, angles in radians.
#pragma once

#include "pelorus/marine/vessel_params.hpp"

namespace pelorus::marine {

/// Vessel state. Velocities are relative to ground (what a GNSS/INS measures).
struct VesselState {
  double north = 0.0;    ///< [m] NED x
  double east = 0.0;     ///< [m] NED y
  double heading = 0.0;  ///< [rad] psi, clockwise from north, kept in [-pi, pi)
  double u = 0.0;        ///< [m/s] surge
  double v = 0.0;        ///< [m/s] sway (positive to starboard)
  double r = 0.0;        ///< [rad/s] yaw rate (positive to starboard)
};

/// Generalised force in the body frame.
struct Tau {
  double surge_n = 0.0;  ///< X [N]
  double sway_n = 0.0;   ///< Y [N]
  double yaw_nm = 0.0;   ///< N [N m], positive turns to starboard
};

/// Constant ocean current over ground, NED [m/s] (direction it flows *towards*).
struct Current {
  double north_mps = 0.0;
  double east_mps = 0.0;
};

/// Time derivative of VesselState.
struct StateDerivative {
  double north = 0.0, east = 0.0, heading = 0.0, u = 0.0, v = 0.0, r = 0.0;
};

/// Course over ground chi = atan2(v_east, v_north), speed over ground U,
/// NED velocity. Defined for any state; for U == 0 course equals heading.
struct GroundVelocity {
  double v_north = 0.0, v_east = 0.0;
  double speed = 0.0;   ///< U [m/s]
  double course = 0.0;  ///< chi [rad] in [-pi, pi)
};
GroundVelocity ground_velocity(const VesselState& s);

class VesselModel {
 public:
  VesselModel() = default;
  /// Validates the parameters (throws ParamError) and precomputes M^-1.
  explicit VesselModel(const VesselParams& p);

  /// Same parameters (and so the same dynamics) as `o`.
  bool operator==(const VesselModel& o) const = default;

  /// Clamps tau to the actuator limits. In YawActuation::kRudderLever mode the
  /// yaw moment is rebuilt as rudder_lever * saturated Fy (the commanded N is
  /// ignored); in kIndependent mode each component is clamped separately.
  Tau saturate(const Tau& tau) const;

  /// nu_dot and eta_dot for the given (already saturated) force. Not saturating
  /// here lets tests probe the bare dynamics.
  StateDerivative derivative(const VesselState& s, const Tau& tau, const Current& c = {}) const;
  /// Same with cos/sin of s.heading supplied by the caller (integrators that
  /// propagate the rotation cheaply); they must match s.heading.
  StateDerivative derivative(const VesselState& s, const Tau& tau, const Current& c, double cos_psi,
                             double sin_psi) const;

  /// One RK4 step of length dt with tau saturated first and held over the step.
  /// Heading is wrapped to [-pi, pi) afterwards.
  void step(VesselState& s, const Tau& tau, double dt, const Current& c = {}) const;

  /// Integrates `duration` seconds with RK4 steps of at most max_dt (tau held).
  void advance(VesselState& s, const Tau& tau, double duration, double max_dt,
               const Current& c = {}) const;

  /// Without current only: derivative() with cd = coriolis_damping(s.u, s.v, s.r)
  /// supplied (bit-identical to derivative(s, tau, {}, cp, sp)), so a closed loop
  /// whose controller needs the same term computes it once.
  StateDerivative derivative_cd(const VesselState& s, const Tau& tau, const Tau& cd, double cos_psi,
                                double sin_psi) const;

  /// C(nu) nu + D(nu) nu with nu relative to water (no current): the term the
  /// feedback-linearising speed controller cancels.
  Tau coriolis_damping(double u, double v, double r) const;

  /// Steady surge speed reached with constant surge force fx on a straight course
  /// (solves X_u u + X_uu |u| u + X_uuu u^3 + fx = 0). fx is not saturated.
  double steady_surge_speed(double fx) const;

  /// Steady surge speed at full forward thrust (computed once at construction).
  double max_surge_speed() const { return max_surge_; }
  /// Steady surge speed at full reverse thrust (<= 0; computed once at construction).
  double min_surge_speed() const { return min_surge_; }

  /// Largest command the autopilot can usefully ask for.
  double surge_force_max() const { return surge_force_max_; }
  double surge_force_min() const { return surge_force_min_; }

  // Mass matrix entries M = M_RB + M_A (symmetrised).
  double m11() const { return m11_; }
  double m22() const { return m22_; }
  double m23() const { return m23_; }
  double m33() const { return m33_; }

  YawActuation yaw_actuation() const { return yaw_actuation_; }
  double rudder_lever() const { return rudder_lever_; }
  double sway_force_max() const { return sway_force_max_; }
  double sway_force_min() const { return sway_force_min_; }
  double yaw_moment_max() const { return yaw_moment_max_; }
  double yaw_moment_min() const { return yaw_moment_min_; }
  double length() const { return length_; }
  double width() const { return width_; }

 private:
  // Rigid body
  double m_ = 0, iz_ = 0, xg_ = 0;
  // Added mass, stored as positive "a" values (a = -derivative)
  double xud_ = 0, yvd_ = 0, yrd_ = 0, nrd_ = 0;
  // Damping derivatives (Fossen signs)
  double xu_ = 0, yv_ = 0, yr_ = 0, nv_ = 0, nr_ = 0;
  double xuu_ = 0, yvv_ = 0, nrr_ = 0, xuuu_ = 0, yvvv_ = 0, nrrr_ = 0;
  // Coriolis terms collected per velocity product (see the constructor)
  double cx_vr_ = 0, cx_rr_ = 0, cy_ur_ = 0, cn_ur_ = 0, cn_uv_ = 0;
  // Mass matrix and its inverse (row-major 3x3; only the sway/yaw block couples)
  double m11_ = 1, m22_ = 1, m23_ = 0, m33_ = 1;
  double inv_m11_ = 1, inv22_ = 1, inv23_ = 0, inv33_ = 1;
  // Actuators
  double surge_force_min_ = 0, surge_force_max_ = 0;
  double sway_force_min_ = 0, sway_force_max_ = 0;
  double yaw_moment_min_ = 0, yaw_moment_max_ = 0;
  double rudder_lever_ = 0;
  double max_surge_ = 0, min_surge_ = 0;  // steady speeds at full thrust (cached)
  YawActuation yaw_actuation_ = YawActuation::kRudderLever;
  double length_ = 0, width_ = 0;
};

}  // namespace pelorus::marine

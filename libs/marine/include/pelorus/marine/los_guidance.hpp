// Lookahead-based line-of-sight (LOS) path following along a waypoint list,
// giving the desired course chi_d and speed u_d that collision avoidance may
// modify (chi_c = chi_d + chi_m, u_c = u_d u_m):
//
//   alpha_k = atan2(e_{k+1} - e_k, n_{k+1} - n_k)            (path-tangential angle)
//   e       = -(n - n_k) sin(alpha_k) + (e - e_k) cos(alpha_k) (cross track, + = starboard)
//   chi_d   = alpha_k + atan(-e / lookahead)
//
// Leg k runs from waypoint k to waypoint k+1; it is left for the next one when
// the ship is within the acceptance (switching) radius of waypoint k+1, or
// (optionally) once it has passed waypoint k+1 along the track. After the last
// waypoint `finished` is set and the last leg's course is held.
//
// The waypoint list is shared immutably between copies (std::shared_ptr), so a
// copy is cheap and never allocates: SB-MPC copies the guidance into each
// behaviour's prediction. All positions are local NED [m].
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace pelorus::marine {

struct Waypoint {
  double north = 0.0;  ///< [m] NED
  double east = 0.0;   ///< [m] NED
  /// [m/s] desired speed on the leg that ENDS at this waypoint (sailing towards it).
  /// The first waypoint's speed is used only while approaching it as a single target.
  double speed = 0.0;
};

struct LosParams {
  double lookahead_m = 145.0;         ///< Delta (reference LOS_LA_DIST)
  double acceptance_radius_m = 20.0;  ///< switching radius (reference WP_R)
  /// Also switch when the along-track distance exceeds the leg length, so a ship
  /// pushed outside the acceptance circle does not turn back to hit it.
  bool switch_on_pass = true;
  /// Speed commanded after the last waypoint: < 0 keeps the last leg's speed.
  double speed_after_finish_mps = -1.0;
};

/// LOS output; field meanings mirror pelorus.msg.GuidanceReference/1.
struct Reference {
  double course = 0.0;       ///< chi_d [rad], clockwise from north, [-pi, pi)
  double speed = 0.0;        ///< u_d [m/s]
  double cross_track = 0.0;  ///< e [m], positive = ship to starboard of the path
  double along_track = 0.0;  ///< [m] from the leg start along the leg
  double path_course = 0.0;  ///< alpha_k [rad]
  std::uint32_t leg = 0;     ///< index k of the leg start waypoint
  bool finished = false;
};

/// Mutable part of the guidance (which leg, done?). Plain data so predictors can
/// keep their own copy against a shared const LosGuidance.
struct LosState {
  std::uint32_t leg = 0;
  bool finished = false;
  /// With a single waypoint the leg starts where the ship was at the first update.
  bool have_start = false;
  double start_north = 0.0, start_east = 0.0;
};

class LosGuidance {
 public:
  LosGuidance() = default;
  /// Throws std::invalid_argument for an empty list, NaN coordinates, negative
  /// speed, non-positive lookahead or negative radius.
  explicit LosGuidance(std::vector<Waypoint> waypoints, const LosParams& params = {});

  /// Advances leg switching with the ship's position and returns the reference.
  Reference update(double north, double east);

  /// Pure form: evaluates against an external state (updated in place). Const and
  /// allocation-free; this is what the SB-MPC predictor calls.
  Reference evaluate(LosState& state, double north, double east) const;

  const LosState& state() const { return state_; }
  void set_state(const LosState& s) { state_ = s; }
  /// Restarts at leg 0 (or the given leg).
  void reset(std::uint32_t leg = 0);

  std::span<const Waypoint> waypoints() const;
  const LosParams& params() const { return params_; }
  bool finished() const { return state_.finished; }
  bool empty() const;

 private:
  struct Path;  // waypoints + precomputed leg geometry, shared by copies
  std::shared_ptr<const Path> path_;
  LosParams params_;
  LosState state_;
};

}  // namespace pelorus::marine

// COLREGs geometry for SB-MPC: the encounter predicates evaluated at every
// predicted time (Johansen et al. 2016, as coded by the paper's authors) and the
// situation classification at the decision time that the transitional cost
// (Hagen et al. 2018), the stand-on extension and the diagnostics use.
//
// Frame: NED, x north, y east. A relative bearing is positive to starboard
// (clockwise). "Obstacle on starboard" means cross(own_dir, r) > 0 with r the
// vector own ship -> obstacle. Exactly dead ahead/astern counts as port.
// All angle parameters are radians (Params::phi_*_rad); see README for values.
#pragma once

#include <cstdint>

#include "pelorus/sbmpc/params.hpp"

namespace pelorus::sbmpc {

/// Matches pel_colregs_situation_t of the ABI numerically.
enum class Situation : uint32_t {
  kNone = 0,
  kHeadOn = 1,
  kCrossingFromStarboard = 2,  ///< own ship gives way (Rule 15)
  kCrossingFromPort = 3,       ///< own ship stands on (Rules 15, 17)
  kOvertaking = 4,             ///< own ship overtakes (Rule 13)
  kOvertaken = 5               ///< own ship is overtaken, stands on (Rules 13, 17)
};
const char* to_string(Situation s);

/// Own ship at one instant: unit direction of motion (course, or heading when
/// nearly stopped) and speed over ground.
struct OwnKinematics {
  double dir_n = 1, dir_e = 0;  ///< unit vector
  double speed = 0;             ///< [m/s]
};

/// Obstacle relative to the own ship at one instant.
struct Relative {
  double r_n = 0, r_e = 0;  ///< own -> obstacle [m]
  double v_n = 0, v_e = 0;  ///< obstacle velocity over ground [m/s]
  double speed = 0;         ///< |v|
};

/// The predicates of the COLREGs cost (sbmpc.md Sec. 1.3).
struct EncounterFlags {
  bool starboard = false;  ///< SB: obstacle on own starboard side
  bool ahead = false;      ///< AH: within +-phi_ah of own direction
  bool head_on = false;    ///< HO: AH and courses within phi_ho of reciprocal
  bool crossing = false;   ///< CR: courses differ > phi_cr, obstacle forward of abaft_beam
  bool overtaken = false;  ///< OT: obstacle overtaking own ship (same way, faster)
};

EncounterFlags encounter_flags(const Params& p, const OwnKinematics& own, const Relative& rel);

/// Cosines of the angle thresholds, computed once per planner: the predicates run in the
/// innermost loop and must not call cos().
struct FlagThresholds {
  double cos_ah, cos_ho, cos_cr, cos_ot, cos_abaft, min_speed;
  explicit FlagThresholds(const Params& p);
};
/// Same as encounter_flags() with precomputed thresholds and the range r = |rel.r| given.
inline EncounterFlags encounter_flags_fast(const FlagThresholds& th, const OwnKinematics& own,
                                           const Relative& rel, double r) {
  EncounterFlags f;
  const double along = own.dir_n * rel.r_n + own.dir_e * rel.r_e;
  const double side = own.dir_n * rel.r_e - own.dir_e * rel.r_n;
  const double vdot = own.dir_n * rel.v_n + own.dir_e * rel.v_e;
  f.starboard = side > 0;
  f.ahead = along > th.cos_ah * r;
  const bool moving = rel.speed > th.min_speed;
  f.head_on = moving && f.ahead && vdot < -th.cos_ho * rel.speed;
  f.crossing = moving && vdot < th.cos_cr * rel.speed && along > th.cos_abaft * r;
  f.overtaken = vdot > th.cos_ot * rel.speed && own.speed < rel.speed;
  return f;
}

/// Johansen's violation indicator: (SB and HO) or (SB and CR and not OT).
inline bool colregs_violation(const EncounterFlags& f) {
  return (f.starboard && f.head_on) || (f.starboard && f.crossing && !f.overtaken);
}

/// The encounter is over: the range is opening and larger than d_safe.
bool passed(const Params& p, const OwnKinematics& own, const Relative& rel);

/// Situation at the decision time. Order of tests: stationary -> none; moving
/// apart and outside d_safe -> none (passed); overtaken; overtaking; head-on;
/// obstacle abaft abaft_beam -> none; courses differ > phi_cr -> crossing (side by
/// the sign of the relative bearing); fine angle (courses within phi_cr): without
/// fine_angle_risk() none, else Rule 13(c) doubt (we, faster, abaft the other's beam
/// overtake; a faster vessel abaft our beam overtakes us only with
/// Params::overtaken_doubt_band), else crossing. See README "Situation at t0".
Situation classify(const Params& p, const OwnKinematics& own, const Relative& rel);

/// Rule 13(c) doubt band of ours toward a vessel on our starboard side: classify() gives
/// overtaking, but the own ship is not more than 22.5 deg abaft the obstacle's beam
/// (bearing of the own ship from her bow <= abaft_beam), so she reads it as a crossing
/// (Rule 13(b)) and we are on her port side.
bool overtaking_in_doubt_starboard(const Params& p, const OwnKinematics& own, const Relative& rel);

/// Risk of collision for a fine-angle vessel: straight-line CPA (both ships at their
/// present velocities) is in the future and closer than d_safe, the radius inside which
/// the collision cost acts (L_i/2 is not added: the classifier does not know L_i).
bool fine_angle_risk(const Params& p, const OwnKinematics& own, const Relative& rel);

/// Transitional indicator at a predicted time (Hagen 2018 adapted to NED):
///   overtaking / overtaken : the obstacle's side flips w.r.t. t0
///   crossing from starboard: obstacle still on starboard and the behaviour turns to
///                            port of the previous offset (chi_m < chi_m_last)
///   head-on                : obstacle on port at t0 now on starboard
bool transition(Situation s0, bool starboard0, const EncounterFlags& now, double chi_m,
                double chi_m_last);

}  // namespace pelorus::sbmpc

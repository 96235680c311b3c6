#include "pelorus/sbmpc/colregs.hpp"

#include <cmath>

namespace pelorus::sbmpc {

const char* to_string(Situation s) {
  switch (s) {
    case Situation::kNone:
      return "none";
    case Situation::kHeadOn:
      return "head-on";
    case Situation::kCrossingFromStarboard:
      return "crossing-from-starboard";
    case Situation::kCrossingFromPort:
      return "crossing-from-port";
    case Situation::kOvertaking:
      return "overtaking";
    case Situation::kOvertaken:
      return "overtaken";
  }
  return "?";
}

FlagThresholds::FlagThresholds(const Params& p)
    : cos_ah(std::cos(p.phi_ah_rad)),
      cos_ho(std::cos(p.phi_ho_rad)),
      cos_cr(std::cos(p.phi_cr_rad)),
      cos_ot(std::cos(p.phi_ot_rad)),
      cos_abaft(std::cos(p.abaft_beam_rad)),
      min_speed(p.min_obstacle_speed_mps) {}

EncounterFlags encounter_flags(const Params& p, const OwnKinematics& own, const Relative& rel) {
  return encounter_flags_fast(FlagThresholds(p), own, rel, std::hypot(rel.r_n, rel.r_e));
}

bool passed(const Params& p, const OwnKinematics& own, const Relative& rel) {
  const double r = std::hypot(rel.r_n, rel.r_e);
  if (r <= 0) return false;
  const double vs_n = own.dir_n * own.speed, vs_e = own.dir_e * own.speed;
  const double range_rate = (rel.r_n * (rel.v_n - vs_n) + rel.r_e * (rel.v_e - vs_e)) / r;
  return range_rate > 0 && r > p.d_safe_m;
}

Situation classify(const Params& p, const OwnKinematics& own, const Relative& rel) {
  if (!(rel.speed > p.min_obstacle_speed_mps)) return Situation::kNone;
  const double r = std::hypot(rel.r_n, rel.r_e);
  if (r <= 0) return Situation::kNone;
  const double along = own.dir_n * rel.r_n + own.dir_e * rel.r_e;
  const double side = own.dir_n * rel.r_e - own.dir_e * rel.r_n;
  const double vdot = own.dir_n * rel.v_n + own.dir_e * rel.v_e;
  // An opening encounter outside the safety radius is over; keeping a role for it would
  // only constrain the others.
  if (passed(p, own, rel)) return Situation::kNone;
  const double cos_abaft = std::cos(p.abaft_beam_rad);
  const bool same_way = vdot > std::cos(p.phi_ot_rad) * rel.speed;
  // Rule 13: coming up from more than 22.5 deg abaft the other's beam.
  if (same_way && rel.speed > own.speed && along < cos_abaft * r) return Situation::kOvertaken;
  if (same_way && own.speed > rel.speed) {
    // Own ship abaft the obstacle's beam: bearing of the own ship from the obstacle,
    // relative to the obstacle's course, beyond abaft_beam.
    const double o_along = -(rel.v_n * rel.r_n + rel.v_e * rel.r_e) / rel.speed;
    if (o_along < cos_abaft * r) return Situation::kOvertaking;
  }
  const bool ahead = along > std::cos(p.phi_ah_rad) * r;
  if (ahead && vdot < -std::cos(p.phi_ho_rad) * rel.speed) return Situation::kHeadOn;
  const Situation crossing =
      side > 0 ? Situation::kCrossingFromStarboard : Situation::kCrossingFromPort;
  if (along <= cos_abaft * r) return Situation::kNone;
  // Crossing as published: courses differ by more than phi_cr.
  if (vdot < std::cos(p.phi_cr_rad) * rel.speed) return crossing;
  // Fine-angle vessel forward of our abaft-beam line (courses within phi_cr). Rule 15 has
  // no minimum crossing angle, so it is a crossing too, but only with risk of collision
  // (Rule 15 "so as to involve risk"): without that gate every roughly parallel vessel
  // would get a role, and one from port the Rule 17 surcharge on all our manoeuvres (with
  // d_close as the gate, Imazu 11 and 16 lost their COLREGs score that way).
  if (!fine_angle_risk(p, own, rel)) return Situation::kNone;
  // Rule 13(c): in doubt whether she is overtaking, a vessel assumes she is. That doubt is
  // the overtaking vessel's: when we are the faster one abaft the other's beam we overtake.
  // A faster vessel between our beam and the abaft-beam line is not overtaking by Rule
  // 13(b) and we cannot count on its assuming it is, so by default it is crossing (from
  // starboard we give way; standing on for it, the own ship met it at the Rule 17 point
  // and turned to port for it on the generated dev suite).
  if (p.overtaken_doubt_band && rel.speed > own.speed && along < 0) return Situation::kOvertaken;
  if (own.speed > rel.speed) {
    const double o_along = -(rel.v_n * rel.r_n + rel.v_e * rel.r_e) / rel.speed;
    if (o_along < 0) return Situation::kOvertaking;
  }
  return crossing;
}

bool overtaking_in_doubt_starboard(const Params& p, const OwnKinematics& own, const Relative& rel) {
  if (classify(p, own, rel) != Situation::kOvertaking) return false;
  const double r = std::hypot(rel.r_n, rel.r_e);
  const double side = own.dir_n * rel.r_e - own.dir_e * rel.r_n;
  const double o_along = -(rel.v_n * rel.r_n + rel.v_e * rel.r_e) / rel.speed;
  return side > 0 && !(o_along < std::cos(p.abaft_beam_rad) * r);
}

bool fine_angle_risk(const Params& p, const OwnKinematics& own, const Relative& rel) {
  const double wn = rel.v_n - own.dir_n * own.speed, we = rel.v_e - own.dir_e * own.speed;
  const double w2 = wn * wn + we * we;
  if (!(w2 > 0)) return false;
  const double t_cpa = -(rel.r_n * wn + rel.r_e * we) / w2;
  if (!(t_cpa > 0)) return false;
  const double d_cpa = std::hypot(rel.r_n + wn * t_cpa, rel.r_e + we * t_cpa);
  return d_cpa < p.d_safe_m;
}

bool transition(Situation s0, bool starboard0, const EncounterFlags& now, double chi_m,
                double chi_m_last) {
  switch (s0) {
    case Situation::kOvertaking:
    case Situation::kOvertaken:
      return now.starboard != starboard0;
    case Situation::kCrossingFromStarboard:
      return now.starboard && chi_m < chi_m_last;
    case Situation::kHeadOn:
      return !starboard0 && now.starboard;
    default:
      return false;
  }
}

}  // namespace pelorus::sbmpc

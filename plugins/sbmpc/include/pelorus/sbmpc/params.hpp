// Tuning of the SB-MPC decision (paper Section III, Table III) in one struct.
//
// Defaults: Table III for T_s, T, d_init, d_close, d_safe; the authors' own code
// (NTNU psbmpc, the sb_mpc library of the paper's field runs) for the weights, which the paper
// does not list. Everything is SI / radians internally; the plugin converts the
// degree-valued parameters at the edge.
#pragma once

#include <string>
#include <vector>

namespace pelorus::sbmpc {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

struct Params {
  // --- scenario grid and horizon (Sec. III-A) -------------------------------------
  double sample_time_s = 5.0;  ///< T_s: decision period and cost-sample spacing
  double horizon_s = 300.0;    ///< T
  double own_dt_s = 2.5;  ///< own-ship guidance step in the prediction (RK4 sub-steps <= 0.5 s)
  /// libs/marine steady-state fast path in the own-ship prediction (tolerances of
  /// marine::SteadyStateConfig; position error bound in the README). false: full
  /// integration of every behaviour over the whole horizon.
  bool own_steady_state = true;
  /// With LOS guidance (and own_steady_state): libs/marine's quasi-steady phase, the
  /// cross-track convergence to the offset line advanced kinematically once surge, course
  /// and yaw rate follow the command (README "Speed": bound on positions and decisions).
  /// false: integrated until the steady-state path takes over.
  bool own_quasi_steady = true;
  /// chi_m^k, radians, positive = starboard (NED)
  std::vector<double> course_offsets_rad = {
      -90 * kDeg, -75 * kDeg, -60 * kDeg, -45 * kDeg, -30 * kDeg, -15 * kDeg, 0.0,
      15 * kDeg,  30 * kDeg,  45 * kDeg,  60 * kDeg,  75 * kDeg,  90 * kDeg};
  std::vector<double> speed_factors = {1.0, 0.5, 0.0};  ///< u_m^k

  // --- ranges (Table III) ---------------------------------------------------------
  double d_init_m = 1852.0;            ///< activate when any obstacle is closer than this
  double d_init_hysteresis_m = 185.2;  ///< ... and deactivate beyond d_init + this
  double d_close_m = 1000.0;           ///< COLREGs and transitional costs only inside this range
  double d_safe_m = 185.2;             ///< safety radius d_safe; obstacle i uses d_safe + L_i/2

  // --- collision cost c_i = K_coll |v_s - v_i|^2 * (d_safe_i/d)^q / t^p -------------
  /// Per (m/s)^2, without the lengths lineage A/B multiply in (K_coll L_os L_i ~ 80-1000 there);
  /// 1.0 left slow convergent encounters (Imazu 7) under-weighted against the effort term.
  double k_coll = 5.0;
  double p = 1.0;                  ///< time exponent
  double q = 4.0;                  ///< distance exponent
  double risk_time_floor_s = 5.0;  ///< t in 1/t^p is at least this (t = 0 at the decision)
  double risk_dist_floor_m = 1.0;  ///< d in (d_safe_i/d)^q is at least this

  // --- COLREGs cost mu_i = kappa * violation (Johansen 2016) -----------------------
  double kappa = 3.0;
  double phi_ah_rad = 68.5 * kDeg;       ///< "ahead": relative bearing within +-phi_ah
  double phi_ot_rad = 68.5 * kDeg;       ///< overtaking: courses within phi_ot of each other
  double phi_ho_rad = 22.5 * kDeg;       ///< head-on: courses within phi_ho of reciprocal
  double phi_cr_rad = 68.5 * kDeg;       ///< crossing: courses differ by more than phi_cr
  double abaft_beam_rad = 112.5 * kDeg;  ///< Rule 13 sector limit (22.5 deg abaft the beam)
  double min_obstacle_speed_mps = 0.25;  ///< slower obstacles have no COLREGs role

  // --- transitional cost tau_i = kappa_tc * transition (Hagen 2018) -----------------
  double kappa_tc = 100.0;

  // --- stand-on (Rule 17; Pelorus extension, see README) -----------------------------
  /// While the own ship is the stand-on vessel (obstacle crossing from port, or
  /// overtaking us) and either the obstacle is farther than this at the decision time or
  /// its current motion (nominal branch vs. own ship keeping course and speed) passes
  /// clear of d_safe_i, the obstacle's collision cost is scaled by
  /// stand_on_collision_weight and any change of course or speed costs kappa_so.
  /// 0 disables the extension.
  double stand_on_range_m = 1000.0;
  double stand_on_collision_weight = 0.0;
  double kappa_so = 3.0;
  /// Rule 17(a)(ii) point: the give-way vessel's action is evidently insufficient (and the
  /// stand-on role ends) when, with both vessels keeping their present motion (obstacle:
  /// nominal branch, own ship: behaviour (0, 1)), the predicted CPA is inside d_safe_i,
  /// the range is at most stand_on_range_m AND the time to that CPA is at most this.
  double stand_on_tcpa_s = 90.0;
  /// The time of the Rule 17(a)(ii) / action point is the time until the range first falls
  /// below d_safe_i (not the time to the CPA). For a slowly overtaking vessel the two differ
  /// by minutes (d_safe_i / closing speed): judged by the CPA the point came when it was
  /// already inside d_safe_i. false: time to CPA (the earlier definition).
  bool stand_on_time_to_dsafe = true;
  /// Rules 8(a), 16 (early and substantial action): for a vessel we give way to by turning
  /// to starboard (head-on, crossing from starboard), the action point of action_required
  /// uses this time limit instead of stand_on_tcpa_s (same range limit and CPA test). A
  /// slowly closing give-way encounter has a collision cost below the effort of any course
  /// change, so without it the first action came inside d_safe, too late for a starboard
  /// turn to clear.
  double give_way_action_tcpa_s = 300.0;
  /// Track continuity: a track considered for the first time within this distance of one
  /// that was considered at the last decision and is now lost (l_i < 1) or gone is the
  /// same vessel under a new id (a radar track re-initiated after a miss). It inherits the
  /// encounter state of the old id (latched role, Rule 17 point passed, commitment), and
  /// the pair counts as one vessel for the single-vessel filter. 0 = off.
  double successor_gate_m = 200.0;
  /// After a commitment is released because every vessel it was held for is passed, return
  /// to (0, 1) at once when that is clear of every obstacle (every branch) and of land and
  /// costs nothing for any obstacle (instead of the stepwise return the course-change effort
  /// gives).
  bool return_direct = true;
  /// Rule 17(c): while an obstacle on our port side has a stand-on role (crossing from
  /// port, overtaking us) and is inside d_close, port course offsets are not chosen.
  bool stand_on_no_port = true;
  /// Rule 13(c) is the doubt of the vessel that may be overtaking. With this false (the
  /// default) a faster fine-angle vessel between our beam and 22.5 deg abaft it (with risk)
  /// is crossing (from starboard: we give way; from port: we stand on), as Rule 13(b)
  /// defines overtaking; true restores the earlier reading that makes it overtaking us
  /// (we stand on). Our own doubt band (we are faster, abaft its beam) is always overtaking.
  bool overtaken_doubt_band = false;
  /// Our own doubt band toward a vessel on our starboard side (we are faster, between her
  /// beam and 22.5 deg abaft it, courses within phi_cr): Rule 13(c) makes us the
  /// overtaking vessel, but she sees us forward of her abaft-beam line on her port side, a
  /// crossing in which she stands on (Rules 15, 17). With this true the give-way side
  /// rules (course_change_first, action_required) treat her as a crossing-from-starboard
  /// vessel: a readily apparent alteration to starboard, passing astern (Rules 8(b), 15),
  /// instead of the port turn the overtaking transitional cost led argmin H to.
  bool doubt_overtaking_starboard = true;
  /// "Passed" (range opening and beyond d_safe), which ends a vessel's latched role and
  /// releases a commitment made for it, also needs the path to stay clear of it: own ship
  /// on (0, 1), the vessel straight on, not inside d_safe_i later than one sample. A
  /// vessel we have only turned away from is not passed (else its role was dropped, the
  /// manoeuvre released, the return closed the range, and a new role and manoeuvre
  /// followed).
  bool passed_on_path = true;

  // --- decision layer on top of argmin H (Pelorus extension, see README) ----------------
  /// Rules 8/14/15/16: with a give-way role present (head-on, crossing from starboard,
  /// overtaking), a cost-best behaviour that slows down, or that starts a manoeuvre with
  /// an alteration smaller than min_apparent_offset, or that turns to port against a
  /// head-on / crossing-from-starboard vessel, is replaced by the cheapest full-speed
  /// course change of at least min_apparent_offset (starboard only unless the role is
  /// overtaking) that is *available*: no grounding cost and the predicted CPA on every
  /// branch of every considered obstacle >= d_safe_i. If none is available, a speed-only
  /// action is at least a halving of speed.
  bool course_change_first = true;
  /// course_change_first also when the manoeuvre is made for a vessel without a role (no
  /// straight-line risk, but a collision cost under keep-course from its uncertainty
  /// branches), to starboard, as long as no stand-on role is in force.
  bool course_change_no_role = true;
  /// course_change_first: when no full-speed course change is available, the same readily
  /// apparent course change (>= min_apparent_offset) with the speed reduced to >= 0.5 is
  /// tried before a speed-only action (Rules 8(b), 8(e), 15: a faster vessel from near or
  /// abaft the starboard beam).
  bool course_change_slow = true;
  /// Hysteresis: the previous manoeuvre is kept unless another behaviour is cheaper by more
  /// than this (about the effort of a first 30 deg starboard alteration, 0.55).
  double switch_margin = 0.5;
  /// A chosen manoeuvre is committed and held until a new obstacle is considered, the
  /// obstacles it was chosen for are passed, or its predicted CPA (any branch) to an
  /// obstacle falls below d_safe_i (or it would ground).
  bool commit = true;
  /// Rule 17(b)/8(e): an obstacle inside d_safe_i with the range closing forces the
  /// behaviour among {hard starboard (largest offset), stop} with the largest predicted
  /// nominal-branch CPA.
  bool emergency = true;
  /// Rules 8(d)/17(a)(ii): inside the action point of a vessel that is not (or no longer)
  /// stood on -- nominal CPA < d_safe_i, range <= stand_on_range_m, time to CPA <=
  /// stand_on_tcpa_s, range closing -- the chosen plan must pass it at >= d_safe_i when any
  /// plan does.
  bool action_required = true;
  /// Rule 17(b) inside action_required: when no plan of the grid passes a vessel at its
  /// action point at d_safe_i, the plan with the largest nominal-branch CPA to it is taken
  /// (unless the cost-best plan is within best_aid_margin_m of that CPA).
  bool best_aid = true;
  double best_aid_margin_m = 10.0;
  /// Rule 17/obstacle gating: an obstacle is considered only after it has been inside
  /// d_init (until it is beyond d_init + d_init_hysteresis again), so a track first seen far
  /// away never triggers a manoeuvre there.
  bool gate_obstacles_at_d_init = true;

  // --- effort f (lineage B form) -----------------------------------------------------
  double k_p = 10.5;       ///< K_P (1 - u_m)^2
  double k_dp = 0.5;       ///< K_DP (u_m_last - u_m)^2
  double k_chi_sb = 1.5;   ///< K_CHI_SB chi_m^2 for chi_m > 0 (starboard)
  double k_chi_p = 10.5;   ///< K_CHI_P chi_m^2 for chi_m < 0 (port)
  double k_dchi_sb = 0.5;  ///< K_DCHI_SB (chi_m - chi_m_last)^2 for a change to starboard
  double k_dchi_p = 0.9;   ///< K_DCHI_P ... to port

  // --- readily apparent first alteration (Rule 8; Pelorus extension) -------------------
  /// Starting a manoeuvre from chi_m_last = 0 with 0 < |chi_m| < min_apparent_offset
  /// costs k_apparent extra, so the first alteration is large enough to be seen.
  double k_apparent = 1.0;
  double min_apparent_offset_rad = 30 * kDeg;

  // --- grounding g -------------------------------------------------------------------
  double k_ground = 1000.0;   ///< G
  double d_ground_m = 100.0;  ///< land safety distance
  double q_ground = 4.0;

  // --- obstacle branches (Sec. III-D) -------------------------------------------------
  int branches = 9;                 ///< 9 = U_i x Psi_i, 1 = nominal only
  double u_br1_mps = 1.0;           ///< slower branch offset
  double u_br2_mps = 0.1;           ///< faster branch offset
  double chi_br1_rad = 1.0 * kDeg;  ///< port branch offset
  double chi_br2_rad = 5.0 * kDeg;  ///< starboard branch offset
  double sigma_u_max_mps = 2.0;     ///< \bar sigma_u
  double sigma_chi_max_rad = 0.31;  ///< \bar sigma_chi

  // --- young tracks (Pelorus extension, see README) ------------------------------------
  /// Obstacles whose source track is younger than this are not considered at all, so a
  /// false track that dies before t_min^track (and is then dropped by the obstacle
  /// manager) never causes a manoeuvre. 0 disables.
  double min_age_s = 15.0;

  // --- execution -----------------------------------------------------------------------
  int threads = 1;  ///< behaviours evaluated in parallel (results bit-identical)
};

/// Throws std::invalid_argument naming the field for an unusable value.
void validate(const Params& p);

}  // namespace pelorus::sbmpc

# Human-readable mirror of the compiled descriptor (src/plugin.cpp). Angles in the
# parameters are degrees (converted at the edge); everything inside is radians, NED,
# positive course offset = starboard.
id: org.pelorus.sbmpc
kind: collision_avoidance
name: SB-MPC collision avoidance (Kufoalor et al. 2019, Sec. III)
version: 0.1.0
library: pelorus_sbmpc.so
recommended_rate_hz: 0.2          # = 1 / sample_time_s
inputs:
  - {name: nav, schema: pelorus.msg.NavState/1, required: true}
  - {name: obstacles, schema: pelorus.msg.Obstacles/1, required: true}
  - {name: guidance, schema: pelorus.msg.GuidanceReference/1, required: false, description: "chi_d, u_d and active leg"}
outputs:
  - {name: colav, schema: pelorus.msg.ColavCommand/1, description: "PEL_COLAV_OFFSETS, published on every step"}
  - {name: diagnostics, schema: pelorus.msg.ColavDiagnostics/1, description: "cost of every behaviour, per-obstacle situation/CPA/cost"}
params:
  scenario: {type: path, default: "", description: "own-ship waypoints (LOS in the prediction) and land/no-go polygons"}
  vessel: {type: path, default: "", description: "vessel file; default scenario own ship, else Telemetron"}
  sample_time_s: {type: double, default: 5.0, unit: s, range: [0.1, 60]}
  horizon_s: {type: double, default: 300.0, unit: s, range: [1, 3600]}
  own_dt_s: {type: double, default: 2.5, unit: s, range: [0.01, 60], description: "guidance step of the own-ship prediction (libs/marine splits RK4 to <= 0.5 s)"}
  own_steady_state: {type: bool, default: true, description: "own-ship prediction: once the closed loop has converged, advance analytically along the straight line until the guidance changes (libs/marine steady-state path; bound in README)"}
  course_offsets_deg: {type: double_array, default: [-90, -75, -60, -45, -30, -15, 0, 15, 30, 45, 60, 75, 90], unit: deg}
  speed_factors: {type: double_array, default: [1, 0.5, 0]}
  d_init_m: {type: double, default: 1852.0, unit: m}
  d_init_hysteresis_m: {type: double, default: 185.2, unit: m}
  d_close_m: {type: double, default: 1000.0, unit: m}
  d_safe_m: {type: double, default: 185.2, unit: m}
  k_coll: {type: double, default: 5.0}
  p: {type: double, default: 1.0}
  q: {type: double, default: 4.0}
  risk_time_floor_s: {type: double, default: 5.0, unit: s}
  kappa: {type: double, default: 3.0}
  kappa_tc: {type: double, default: 100.0}
  phi_ah_deg: {type: double, default: 68.5, unit: deg}
  phi_ot_deg: {type: double, default: 68.5, unit: deg}
  phi_ho_deg: {type: double, default: 22.5, unit: deg}
  phi_cr_deg: {type: double, default: 68.5, unit: deg}
  abaft_beam_deg: {type: double, default: 112.5, unit: deg}
  stand_on_range_m: {type: double, default: 1000.0, unit: m, description: "0 disables the Rule 17 extension"}
  stand_on_collision_weight: {type: double, default: 0.0, range: [0, 1]}
  kappa_so: {type: double, default: 3.0}
  stand_on_tcpa_s: {type: double, default: 90.0, unit: s, description: "Rule 17(a)(ii) point: CPA < d_safe, range <= stand_on_range_m, time to CPA <= this"}
  stand_on_no_port: {type: bool, default: true, description: "Rule 17(c)"}
  course_change_first: {type: bool, default: true, description: "give-way by an available readily apparent course change"}
  switch_margin: {type: double, default: 0.5, description: "hysteresis between manoeuvres"}
  commit: {type: bool, default: true, description: "hold a chosen manoeuvre until the situation changes"}
  emergency: {type: bool, default: true, description: "Rule 17(b)/8(e) escalation inside d_safe"}
  action_required: {type: bool, default: true, description: "Rules 8(d)/17(a)(ii): at the action point of a vessel not stood on, a plan passing at d_safe"}
  gate_obstacles_at_d_init: {type: bool, default: true, description: "consider an obstacle only once inside d_init"}
  k_p: {type: double, default: 10.5}
  k_dp: {type: double, default: 0.5}
  k_chi_sb: {type: double, default: 1.5}
  k_chi_p: {type: double, default: 10.5}
  k_dchi_sb: {type: double, default: 0.5}
  k_dchi_p: {type: double, default: 0.9}
  k_apparent: {type: double, default: 1.0, description: "Rule 8: extra cost of a first alteration < min_apparent_offset"}
  min_apparent_offset_deg: {type: double, default: 30.0, unit: deg}
  k_ground: {type: double, default: 1000.0}
  d_ground_m: {type: double, default: 100.0, unit: m}
  q_ground: {type: double, default: 4.0}
  branches: {type: int, default: 9, description: "9 (U_i x Psi_i) or 1 (nominal)"}
  u_br1_mps: {type: double, default: 1.0, unit: m/s}
  u_br2_mps: {type: double, default: 0.1, unit: m/s}
  chi_br1_deg: {type: double, default: 1.0, unit: deg, description: "port branch"}
  chi_br2_deg: {type: double, default: 5.0, unit: deg, description: "starboard branch"}
  sigma_u_max_mps: {type: double, default: 2.0, unit: m/s}
  sigma_chi_max_deg: {type: double, default: 17.76, unit: deg, description: "0.31 rad"}
  min_age_s: {type: double, default: 15.0, unit: s, description: "younger obstacles ignored (false-track guard)"}
  threads: {type: int, default: 1, range: [1, 64], description: "bit-identical for any value"}
  los_lookahead_m: {type: double, default: 145.0, unit: m}
  los_acceptance_radius_m: {type: double, default: 20.0, unit: m}
  stale_timeout_s: {type: double, default: 10.0, unit: s}
  fallback_hold_s: {type: double, default: 10.0, unit: s}
  report_compute_time: {type: bool, default: false, description: "wall time of each decision in diagnostics (breaks byte-identical sim recordings)"}

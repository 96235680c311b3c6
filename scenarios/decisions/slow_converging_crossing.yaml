# A vessel crossing from starboard at our speed (3.1 vs 3.2 m/s), 43 deg converging: the range
# closes at ~2 m/s and the straight-line CPA is ~155 m (inside d_safe). The collision cost of
# keeping course stays below the effort of any starboard course change, so argmin H kept
# course until the 90 s action point at ~250 m, where only a port turn still passed. Rule 16
# (early and substantial action) brings the action point of a give-way vessel forward
# (plugins/sbmpc README, "Action required", give_way_action_tcpa_s). Geometry of the generated
# dev case cr_gw_109, rotated to an own course of north.
schema: pelorus.scenario/1
name: "slow_converging_crossing"
description: "Slowly closing crossing from starboard (Rule 15/16): own ship gives way early to starboard"
duration_s: 1100
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 3.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.22}
    - {north_m: 5542, east_m: 0, speed_mps: 3.22}
vessels:
  - name: "crossing from starboard"
    length_m: 28.6
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 661.3, east_m: 1908.2, course_deg: 316.65, speed_mps: 3.138}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

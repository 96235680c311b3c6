schema: pelorus.scenario/1
name: "cr_so_104"
description: "generated CR_SO (seed 2002, index 104): CR_SO colregs CPA 195.6 m at 722 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 179.722828, speed_mps: 6.3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.3}
    - {north_m: -8110.905093, east_m: 39.23738, speed_mps: 6.3}
vessels:
  - name: "CR_SO 1"
    length_m: 9.5
    width_m: 3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4298.445695, east_m: 3605.335524, course_deg: 264.134281, speed_mps: 5.189167}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

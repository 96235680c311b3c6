schema: pelorus.scenario/1
name: "cr_gw_143"
description: "generated CR_GW (seed 3003, index 143): CR_GW colregs CPA 139.1 m at 617 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 171.658778, speed_mps: 4.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.05}
    - {north_m: -5424.999048, east_m: 795.40828, speed_mps: 4.05}
vessels:
  - name: "CR_GW 1"
    length_m: 16.4
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3798.814148, east_m: -534.450137, course_deg: 38.485119, speed_mps: 2.691735}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_109"
description: "generated CR_GW (seed 3003, index 109): CR_GW colregs CPA 181.5 m at 828 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 299.039736, speed_mps: 5.81}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.81}
    - {north_m: 3988.51825, east_m: -7183.723342, speed_mps: 5.81}
vessels:
  - name: "CR_GW 1"
    length_m: 38.6
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3629.269527, east_m: -5221.635291, course_deg: 147.764861, speed_mps: 2.056405}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

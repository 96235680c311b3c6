schema: pelorus.scenario/1
name: "cr_gw_157"
description: "generated CR_GW (seed 3003, index 157): CR_GW colregs CPA 91.9 m at 571 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 180.550594, speed_mps: 7.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.05}
    - {north_m: -7780.640731, east_m: -74.771748, speed_mps: 7.05}
vessels:
  - name: "CR_GW 1"
    length_m: 18.3
    width_m: 5.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3821.146176, east_m: -1376.679486, course_deg: 99.345848, speed_mps: 2.528916}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

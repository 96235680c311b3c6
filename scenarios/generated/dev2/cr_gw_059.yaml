schema: pelorus.scenario/1
name: "cr_gw_059"
description: "generated CR_GW (seed 3003, index 59): CR_GW colregs CPA 274.8 m at 767 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 16.024778, speed_mps: 5.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.03}
    - {north_m: 6805.17658, east_m: 1954.53826, speed_mps: 5.03}
vessels:
  - name: "CR_GW 1"
    length_m: 36.7
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 960.699757, east_m: 2097.116852, course_deg: 340.494492, speed_mps: 3.474855}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

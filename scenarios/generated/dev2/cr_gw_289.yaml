schema: pelorus.scenario/1
name: "cr_gw_289"
description: "generated CR_GW (seed 3003, index 289): CR_GW colregs CPA 205.6 m at 587 s"
duration_s: 830
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 195.354632, speed_mps: 5.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.48}
    - {north_m: -6314.657306, east_m: -1733.968185, speed_mps: 5.48}
vessels:
  - name: "CR_GW 1"
    length_m: 21.5
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2065.375513, east_m: -5019.042439, course_deg: 101.790993, speed_mps: 7.096952}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_119"
description: "generated CR_GW (seed 3003, index 119): CR_GW colregs CPA 175.9 m at 647 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 306.542982, speed_mps: 6.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.31}
    - {north_m: 4534.702207, east_m: -6118.693382, speed_mps: 6.31}
vessels:
  - name: "CR_GW 1"
    length_m: 24.3
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6248.449981, east_m: 2976.588607, course_deg: 237.48439, speed_mps: 11.169391}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

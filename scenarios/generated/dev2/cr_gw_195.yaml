schema: pelorus.scenario/1
name: "cr_gw_195"
description: "generated CR_GW (seed 3003, index 195): CR_GW colregs CPA 75.7 m at 726 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 62.316945, speed_mps: 6.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.7}
    - {north_m: 3948.466848, east_m: 7526.128523, speed_mps: 6.7}
vessels:
  - name: "CR_GW 1"
    length_m: 26.3
    width_m: 6.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1744.466536, east_m: 6122.914013, course_deg: 283.849845, speed_mps: 2.54631}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

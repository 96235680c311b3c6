schema: pelorus.scenario/1
name: "cr_gw_009"
description: "generated CR_GW (seed 3003, index 9): CR_GW colregs CPA 259.8 m at 368 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 83.874007, speed_mps: 7.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.42}
    - {north_m: 696.444434, east_m: 6488.933009, speed_mps: 7.42}
vessels:
  - name: "CR_GW 1"
    length_m: 13.2
    width_m: 3.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1790.270377, east_m: 6752.688224, course_deg: 294.064789, speed_mps: 12.180223}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_012"
description: "generated HO (seed 3003, index 12): HO colregs CPA 265 m at 579 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 275.701643, speed_mps: 7.76}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.76}
    - {north_m: 830.86958, east_m: -8321.824919, speed_mps: 7.76}
vessels:
  - name: "HO 1"
    length_m: 13
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2151.814221, east_m: -7111.297565, course_deg: 118.158081, speed_mps: 5.302548}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

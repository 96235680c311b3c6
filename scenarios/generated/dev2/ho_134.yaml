schema: pelorus.scenario/1
name: "ho_134"
description: "generated HO (seed 3003, index 134): HO colregs CPA 138.4 m at 521 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 233.09144, speed_mps: 7.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.62}
    - {north_m: -4724.686024, east_m: -6290.733243, speed_mps: 7.62}
vessels:
  - name: "HO 1"
    length_m: 38.4
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4143.710415, east_m: -6203.902367, course_deg: 57.588112, speed_mps: 6.712313}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

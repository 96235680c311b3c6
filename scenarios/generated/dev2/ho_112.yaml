schema: pelorus.scenario/1
name: "ho_112"
description: "generated HO (seed 3003, index 112): HO colregs CPA 216.1 m at 677 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 187.87906, speed_mps: 4.97}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.97}
    - {north_m: -6510.3541, east_m: -900.961297, speed_mps: 4.97}
vessels:
  - name: "HO 1"
    length_m: 13.7
    width_m: 4.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5234.158828, east_m: 186.550038, course_deg: 347.189461, speed_mps: 2.876205}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

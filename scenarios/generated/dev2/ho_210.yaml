schema: pelorus.scenario/1
name: "ho_210"
description: "generated HO (seed 3003, index 210): HO colregs CPA 208.2 m at 628 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 58.594165, speed_mps: 3.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.73}
    - {north_m: 2733.20354, east_m: 4476.68096, speed_mps: 3.73}
vessels:
  - name: "HO 1"
    length_m: 16.5
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2067.170439, east_m: 5261.651856, course_deg: 258.961792, speed_mps: 5.402246}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

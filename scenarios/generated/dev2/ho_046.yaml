schema: pelorus.scenario/1
name: "ho_046"
description: "generated HO (seed 3003, index 46): HO colregs CPA 263.2 m at 543 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 283.723588, speed_mps: 3.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.72}
    - {north_m: 1171.671524, east_m: -4797.80484, speed_mps: 3.72}
vessels:
  - name: "HO 1"
    length_m: 25.7
    width_m: 8.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1575.43367, east_m: -4486.008373, course_deg: 107.994436, speed_mps: 5.024722}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

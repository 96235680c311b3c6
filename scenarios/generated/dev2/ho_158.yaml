schema: pelorus.scenario/1
name: "ho_158"
description: "generated HO (seed 3003, index 158): HO colregs CPA 116.5 m at 403 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 277.749457, speed_mps: 5.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.22}
    - {north_m: 727.200434, east_m: -5343.746675, speed_mps: 5.22}
vessels:
  - name: "HO 1"
    length_m: 21
    width_m: 5.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 478.331151, east_m: -3973.809187, course_deg: 92.376028, speed_mps: 4.726356}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_090"
description: "generated HO (seed 2002, index 90): HO colregs CPA 104.4 m at 556 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 144.665988, speed_mps: 7.58}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.58}
    - {north_m: -6578.566195, east_m: 4663.749866, speed_mps: 7.58}
vessels:
  - name: "HO 1"
    length_m: 6.8
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6623.9093, east_m: 4056.251496, course_deg: 334.724296, speed_mps: 6.447597}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

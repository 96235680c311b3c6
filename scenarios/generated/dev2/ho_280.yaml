schema: pelorus.scenario/1
name: "ho_280"
description: "generated HO (seed 3003, index 280): HO colregs CPA 203.9 m at 344 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 153.394782, speed_mps: 6.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.42}
    - {north_m: -5174.949842, east_m: 2592.011376, speed_mps: 6.42}
vessels:
  - name: "HO 1"
    length_m: 12.6
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4283.507676, east_m: 2787.693977, course_deg: 318.104193, speed_mps: 8.545816}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_240"
description: "generated HO (seed 3003, index 240): HO colregs CPA 38.5 m at 739 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 324.726928, speed_mps: 4.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.88}
    - {north_m: 5537.212947, east_m: -3916.659615, speed_mps: 4.88}
vessels:
  - name: "HO 1"
    length_m: 13.4
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4059.689258, east_m: -5077.349442, course_deg: 109.794083, speed_mps: 4.345229}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

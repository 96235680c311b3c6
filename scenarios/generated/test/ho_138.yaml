schema: pelorus.scenario/1
name: "ho_138"
description: "generated HO (seed 2002, index 138): HO colregs CPA 195 m at 428 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 152.319113, speed_mps: 3.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.62}
    - {north_m: -3918.906939, east_m: 2055.804846, speed_mps: 3.62}
vessels:
  - name: "HO 1"
    length_m: 37.7
    width_m: 11.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2602.344804, east_m: 1176.777964, course_deg: 348.05232, speed_mps: 3.107274}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_030"
description: "generated HO (seed 1001, index 30): HO colregs CPA 157.3 m at 528 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 325.51575, speed_mps: 4.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.05}
    - {north_m: 4219.086663, east_m: -2897.99068, speed_mps: 4.05}
vessels:
  - name: "HO 1"
    length_m: 7.9
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4614.690514, east_m: -1746.010449, course_deg: 166.309157, speed_mps: 5.436669}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

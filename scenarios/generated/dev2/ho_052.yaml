schema: pelorus.scenario/1
name: "ho_052"
description: "generated HO (seed 3003, index 52): HO colregs CPA 23.6 m at 739 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 278.793861, speed_mps: 5.78}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.78}
    - {north_m: 1171.73306, east_m: -7574.303202, speed_mps: 5.78}
vessels:
  - name: "HO 1"
    length_m: 25.9
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -448.8904, east_m: -6612.961575, course_deg: 65.756587, speed_mps: 3.554088}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_076"
description: "generated HO (seed 3003, index 76): HO colregs CPA 10.7 m at 427 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 125.722767, speed_mps: 7.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.21}
    - {north_m: -3988.198826, east_m: 5545.514639, speed_mps: 7.21}
vessels:
  - name: "HO 1"
    length_m: 9.5
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6398.311591, east_m: 4201.611483, course_deg: 339.811908, speed_mps: 11.499454}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

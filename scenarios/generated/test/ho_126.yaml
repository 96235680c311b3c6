schema: pelorus.scenario/1
name: "ho_126"
description: "generated HO (seed 2002, index 126): HO colregs CPA 23.7 m at 713 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 67.910516, speed_mps: 7.4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.4}
    - {north_m: 3423.597522, east_m: 8435.745137, speed_mps: 7.4}
vessels:
  - name: "HO 1"
    length_m: 7.5
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2067.61519, east_m: 6914.975309, course_deg: 266.977221, speed_mps: 2.838706}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_286"
description: "generated HO (seed 3003, index 286): HO colregs CPA 251.6 m at 543 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 290.547051, speed_mps: 3.13}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.13}
    - {north_m: 1569.812364, east_m: -4188.165999, speed_mps: 3.13}
vessels:
  - name: "HO 1"
    length_m: 11.9
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 367.097477, east_m: -2773.224849, course_deg: 90.793125, speed_mps: 2.071007}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_198"
description: "generated HO (seed 2002, index 198): HO colregs CPA 154.4 m at 552 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 0.572912, speed_mps: 7.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.87}
    - {north_m: 8295.58527, east_m: 82.951946, speed_mps: 7.87}
vessels:
  - name: "HO 1"
    length_m: 23.1
    width_m: 4.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7452.068114, east_m: 790.048985, course_deg: 196.224588, speed_mps: 5.838561}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

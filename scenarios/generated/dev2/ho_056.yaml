schema: pelorus.scenario/1
name: "ho_056"
description: "generated HO (seed 3003, index 56): HO colregs CPA 33.6 m at 720 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 126.892521, speed_mps: 3.73}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.73}
    - {north_m: -3372.634353, east_m: 4493.148688, speed_mps: 3.73}
vessels:
  - name: "HO 1"
    length_m: 9.5
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4747.882026, east_m: 4933.919403, course_deg: 317.92484, speed_mps: 5.816873}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

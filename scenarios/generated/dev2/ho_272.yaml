schema: pelorus.scenario/1
name: "ho_272"
description: "generated HO (seed 3003, index 272): HO colregs CPA 213.9 m at 664 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 86.401435, speed_mps: 5.36}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.36}
    - {north_m: 431.676206, east_m: 6864.039438, speed_mps: 5.36}
vessels:
  - name: "HO 1"
    length_m: 15.8
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 867.343844, east_m: 7012.406424, course_deg: 255.991794, speed_mps: 5.323623}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

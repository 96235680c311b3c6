schema: pelorus.scenario/1
name: "ho_012"
description: "generated HO (seed 1001, index 12): HO colregs CPA 175.8 m at 422 s"
duration_s: 670
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 72.889084, speed_mps: 6.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.48}
    - {north_m: 1865.840927, east_m: 6060.901599, speed_mps: 6.48}
vessels:
  - name: "HO 1"
    length_m: 39
    width_m: 9.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 691.599351, east_m: 4988.918287, course_deg: 268.539237, speed_mps: 5.55211}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

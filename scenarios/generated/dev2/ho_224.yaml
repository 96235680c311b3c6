schema: pelorus.scenario/1
name: "ho_224"
description: "generated HO (seed 3003, index 224): HO colregs CPA 126 m at 827 s"
duration_s: 1070
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 65.711074, speed_mps: 5.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.19}
    - {north_m: 3106.960835, east_m: 6884.70299, speed_mps: 5.19}
vessels:
  - name: "HO 1"
    length_m: 33.3
    width_m: 8.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1433.336024, east_m: 7708.290525, course_deg: 273.15605, speed_mps: 4.570251}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

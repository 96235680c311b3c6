schema: pelorus.scenario/1
name: "ho_036"
description: "generated HO (seed 3003, index 36): HO colregs CPA 45.3 m at 417 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 18.326321, speed_mps: 7.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.02}
    - {north_m: 6296.771606, east_m: 2085.667657, speed_mps: 7.02}
vessels:
  - name: "HO 1"
    length_m: 17.5
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5910.045164, east_m: 3866.542711, course_deg: 223.840587, speed_mps: 10.338492}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_028"
description: "generated HO (seed 3003, index 28): HO colregs CPA 26 m at 830 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 122.223606, speed_mps: 5.3}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.3}
    - {north_m: -4118.628881, east_m: 6534.299667, speed_mps: 5.3}
vessels:
  - name: "HO 1"
    length_m: 17.2
    width_m: 5.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2522.534148, east_m: 5482.13085, course_deg: 274.924393, speed_mps: 2.14024}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

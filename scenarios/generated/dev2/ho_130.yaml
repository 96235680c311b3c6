schema: pelorus.scenario/1
name: "ho_130"
description: "generated HO (seed 3003, index 130): HO colregs CPA 81.2 m at 474 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 253.315678, speed_mps: 4.28}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.28}
    - {north_m: -1458.919276, east_m: -4867.670193, speed_mps: 4.28}
vessels:
  - name: "HO 1"
    length_m: 27.4
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -402.445513, east_m: -4551.287667, course_deg: 92.194911, speed_mps: 5.481846}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_174"
description: "generated HO (seed 2002, index 174): HO colregs CPA 52.1 m at 431 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 24.188851, speed_mps: 7.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.59}
    - {north_m: 6532.445686, east_m: 2934.269721, speed_mps: 7.59}
vessels:
  - name: "HO 1"
    length_m: 12.9
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6700.125597, east_m: 2265.86685, course_deg: 193.213222, speed_mps: 8.903471}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

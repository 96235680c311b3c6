schema: pelorus.scenario/1
name: "ho_274"
description: "generated HO (seed 3003, index 274): HO colregs CPA 104.6 m at 494 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 114.786961, speed_mps: 3.37}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.37}
    - {north_m: -1884.005363, east_m: 4079.799288, speed_mps: 3.37}
vessels:
  - name: "HO 1"
    length_m: 40
    width_m: 9.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1029.001672, east_m: 1988.0497, course_deg: 294.39308, speed_mps: 1.153265}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_066"
description: "generated HO (seed 1001, index 66): HO colregs CPA 1.9 m at 535 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 247.366564, speed_mps: 3.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.59}
    - {north_m: -1847.280205, east_m: -4430.516435, speed_mps: 3.59}
vessels:
  - name: "HO 1"
    length_m: 27.3
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1034.614988, east_m: -2687.302073, course_deg: 71.986217, speed_mps: 1.793374}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

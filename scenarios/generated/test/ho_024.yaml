schema: pelorus.scenario/1
name: "ho_024"
description: "generated HO (seed 2002, index 24): HO colregs CPA 21.3 m at 453 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 113.853203, speed_mps: 7.38}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.38}
    - {north_m: -2897.892636, east_m: 6553.912898, speed_mps: 7.38}
vessels:
  - name: "HO 1"
    length_m: 6.9
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1765.905377, east_m: 4573.584688, course_deg: 284.49267, speed_mps: 3.469492}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

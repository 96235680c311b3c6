schema: pelorus.scenario/1
name: "ho_212"
description: "generated HO (seed 3003, index 212): HO colregs CPA 2 m at 466 s"
duration_s: 710
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 316.708219, speed_mps: 3.33}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.33}
    - {north_m: 3176.647993, east_m: -2992.661361, speed_mps: 3.33}
vessels:
  - name: "HO 1"
    length_m: 18.3
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2489.159255, east_m: -2091.693113, course_deg: 142.990123, speed_mps: 3.653863}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

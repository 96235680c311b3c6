schema: pelorus.scenario/1
name: "ho_168"
description: "generated HO (seed 2002, index 168): HO colregs CPA 224.2 m at 458 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 41.142256, speed_mps: 5.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.1}
    - {north_m: 4194.646492, east_m: 3664.67472, speed_mps: 5.1}
vessels:
  - name: "HO 1"
    length_m: 29.1
    width_m: 7.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3416.594375, east_m: 2304.252002, course_deg: 197.993724, speed_mps: 4.075069}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_090"
description: "generated HO (seed 3003, index 90): HO colregs CPA 162 m at 633 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 329.648343, speed_mps: 7.05}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.05}
    - {north_m: 7079.562464, east_m: -4145.529075, speed_mps: 7.05}
vessels:
  - name: "HO 1"
    length_m: 30.7
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5354.188365, east_m: -3170.571055, course_deg: 153.919683, speed_mps: 2.789596}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_124"
description: "generated HO (seed 3003, index 124): HO colregs CPA 147 m at 509 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 266.287638, speed_mps: 4.56}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.56}
    - {north_m: -350.932078, east_m: -5408.62706, speed_mps: 4.56}
vessels:
  - name: "HO 1"
    length_m: 38.8
    width_m: 12.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 434.976977, east_m: -3685.618383, course_deg: 107.619233, speed_mps: 2.847924}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

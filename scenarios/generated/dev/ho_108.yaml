schema: pelorus.scenario/1
name: "ho_108"
description: "generated HO (seed 1001, index 108): HO colregs CPA 64.7 m at 440 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 260.281579, speed_mps: 4.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.06}
    - {north_m: -803.652906, east_m: -4692.478945, speed_mps: 4.06}
vessels:
  - name: "HO 1"
    length_m: 38.4
    width_m: 10.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1060.697393, east_m: -4363.548734, course_deg: 75.107371, speed_mps: 6.158981}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

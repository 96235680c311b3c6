schema: pelorus.scenario/1
name: "ho_246"
description: "generated HO (seed 3003, index 246): HO colregs CPA 259.1 m at 624 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 25.254994, speed_mps: 3.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.71}
    - {north_m: 4728.025784, east_m: 2230.385499, speed_mps: 3.71}
vessels:
  - name: "HO 1"
    length_m: 30.3
    width_m: 10
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3800.544968, east_m: 2604.617487, course_deg: 217.164508, speed_mps: 3.697974}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_054"
description: "generated HO (seed 1001, index 54): HO colregs CPA 143.6 m at 371 s"
duration_s: 620
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 243.270144, speed_mps: 6.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.5}
    - {north_m: -2712.200274, east_m: -5385.616926, speed_mps: 6.5}
vessels:
  - name: "HO 1"
    length_m: 22.9
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1653.541846, east_m: -2687.918828, course_deg: 53.734913, speed_mps: 2.024673}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_102"
description: "generated HO (seed 1001, index 102): HO colregs CPA 51.3 m at 832 s"
duration_s: 1080
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 236.985496, speed_mps: 4.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.12}
    - {north_m: -3514.073053, east_m: -5408.200323, speed_mps: 4.12}
vessels:
  - name: "HO 1"
    length_m: 9.6
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1733.157843, east_m: -7095.05595, course_deg: 91.151968, speed_mps: 5.059732}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

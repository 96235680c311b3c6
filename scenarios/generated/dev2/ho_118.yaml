schema: pelorus.scenario/1
name: "ho_118"
description: "generated HO (seed 3003, index 118): HO colregs CPA 84.9 m at 323 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 328.356026, speed_mps: 3.42}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.42}
    - {north_m: 3362.22111, east_m: -2072.010995, speed_mps: 3.42}
vessels:
  - name: "HO 1"
    length_m: 15.2
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2054.954811, east_m: -630.73121, course_deg: 181.575498, speed_mps: 3.515142}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

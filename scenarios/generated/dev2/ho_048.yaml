schema: pelorus.scenario/1
name: "ho_048"
description: "generated HO (seed 3003, index 48): HO colregs CPA 42.6 m at 311 s"
duration_s: 560
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 102.975622, speed_mps: 7.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.39}
    - {north_m: -1378.294594, east_m: 5981.660185, speed_mps: 7.39}
vessels:
  - name: "HO 1"
    length_m: 14.3
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -796.553259, east_m: 4965.98889, course_deg: 276.770456, speed_mps: 8.824779}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

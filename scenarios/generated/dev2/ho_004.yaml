schema: pelorus.scenario/1
name: "ho_004"
description: "generated HO (seed 3003, index 4): HO colregs CPA 39.9 m at 640 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 226.456417, speed_mps: 7.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.06}
    - {north_m: -5706.485208, east_m: -6004.227022, speed_mps: 7.06}
vessels:
  - name: "HO 1"
    length_m: 21.6
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4900.053167, east_m: -4206.02321, course_deg: 26.388075, speed_mps: 3.158146}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

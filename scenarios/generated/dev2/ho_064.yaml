schema: pelorus.scenario/1
name: "ho_064"
description: "generated HO (seed 3003, index 64): HO colregs CPA 274.8 m at 401 s"
duration_s: 650
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 3.789937, speed_mps: 4.03}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.03}
    - {north_m: 4609.397581, east_m: 305.342746, speed_mps: 4.03}
vessels:
  - name: "HO 1"
    length_m: 6.9
    width_m: 1.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3583.96638, east_m: -383.952796, course_deg: 158.370523, speed_mps: 5.143318}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

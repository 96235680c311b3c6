schema: pelorus.scenario/1
name: "ho_102"
description: "generated HO (seed 2002, index 102): HO colregs CPA 197.5 m at 484 s"
duration_s: 730
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 62.184743, speed_mps: 7.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.9}
    - {north_m: 3624.254473, east_m: 6869.57557, speed_mps: 7.9}
vessels:
  - name: "HO 1"
    length_m: 12.8
    width_m: 2.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2612.851739, east_m: 4410.384142, course_deg: 239.733303, speed_mps: 2.680422}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

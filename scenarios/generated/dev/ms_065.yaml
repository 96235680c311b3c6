schema: pelorus.scenario/1
name: "ms_065"
description: "generated MS (seed 1001, index 65): CR_GW colregs CPA 202.9 m at 558 s; HO non_cooperating CPA 228.5 m at 870 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 228.041873, speed_mps: 3.69}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.69}
    - {north_m: -4100.312331, east_m: -4560.556394, speed_mps: 3.69}
vessels:
  - name: "CR_GW 1"
    length_m: 23.2
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1428.732977, east_m: -3716.160008, course_deg: 144.867602, speed_mps: 6.556593}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 12
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3278.383799, east_m: -3675.417869, course_deg: 56.315512, speed_mps: 1.978315}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false

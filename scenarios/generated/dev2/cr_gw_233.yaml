schema: pelorus.scenario/1
name: "cr_gw_233"
description: "generated CR_GW (seed 3003, index 233): CR_GW colregs CPA 57 m at 792 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 187.280456, speed_mps: 3.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.82}
    - {north_m: -5924.64566, east_m: -756.910591, speed_mps: 3.82}
vessels:
  - name: "CR_GW 1"
    length_m: 7.1
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -73.078869, east_m: -3089.513562, course_deg: 136.728118, speed_mps: 4.978741}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

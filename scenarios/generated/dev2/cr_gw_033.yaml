schema: pelorus.scenario/1
name: "cr_gw_033"
description: "generated CR_GW (seed 3003, index 33): CR_GW colregs CPA 239.6 m at 856 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 318.038485, speed_mps: 4.23}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.23}
    - {north_m: 4947.131614, east_m: -4448.40396, speed_mps: 4.23}
vessels:
  - name: "CR_GW 1"
    length_m: 34.2
    width_m: 7.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6984.672594, east_m: 111.941566, course_deg: 212.950189, speed_mps: 5.953912}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

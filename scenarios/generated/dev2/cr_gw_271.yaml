schema: pelorus.scenario/1
name: "cr_gw_271"
description: "generated CR_GW (seed 3003, index 271): CR_GW colregs CPA 34.7 m at 754 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 23.18012, speed_mps: 6.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.88}
    - {north_m: 8163.135069, east_m: 3495.372062, speed_mps: 6.88}
vessels:
  - name: "CR_GW 1"
    length_m: 15.4
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 505.529307, east_m: 6409.359869, course_deg: 314.074349, speed_mps: 8.062225}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

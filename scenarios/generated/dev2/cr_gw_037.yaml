schema: pelorus.scenario/1
name: "cr_gw_037"
description: "generated CR_GW (seed 3003, index 37): CR_GW colregs CPA 51.9 m at 325 s"
duration_s: 570
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 89.691827, speed_mps: 7.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.19}
    - {north_m: 32.800385, east_m: 6098.211789, speed_mps: 7.19}
vessels:
  - name: "CR_GW 1"
    length_m: 34.1
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -715.049753, east_m: 2071.487925, course_deg: 20.200336, speed_mps: 2.542647}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_103"
description: "generated CR_GW (seed 1001, index 103): CR_GW colregs CPA 50.1 m at 874 s"
duration_s: 1120
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 217.912534, speed_mps: 3.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.94}
    - {north_m: -5059.376541, east_m: -3940.395013, speed_mps: 3.94}
vessels:
  - name: "CR_GW 1"
    length_m: 10.2
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2499.120435, east_m: -3204.616499, course_deg: 102.884628, speed_mps: 1.315338}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

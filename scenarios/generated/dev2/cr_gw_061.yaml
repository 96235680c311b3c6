schema: pelorus.scenario/1
name: "cr_gw_061"
description: "generated CR_GW (seed 3003, index 61): CR_GW colregs CPA 98.3 m at 412 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 299.36526, speed_mps: 3.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.87}
    - {north_m: 2233.267734, east_m: -3969.036768, speed_mps: 3.87}
vessels:
  - name: "CR_GW 1"
    length_m: 39.1
    width_m: 11.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2066.882361, east_m: -839.767149, course_deg: 200.327004, speed_mps: 3.218712}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

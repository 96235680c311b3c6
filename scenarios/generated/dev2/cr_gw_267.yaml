schema: pelorus.scenario/1
name: "cr_gw_267"
description: "generated CR_GW (seed 3003, index 267): CR_GW colregs CPA 3.4 m at 516 s"
duration_s: 760
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 173.320943, speed_mps: 7.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.84}
    - {north_m: -7904.388157, east_m: 925.623259, speed_mps: 7.84}
vessels:
  - name: "CR_GW 1"
    length_m: 20.5
    width_m: 4.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -355.277006, east_m: -3985.695562, course_deg: 129.396568, speed_mps: 11.173678}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

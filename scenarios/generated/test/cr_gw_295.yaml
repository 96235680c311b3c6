schema: pelorus.scenario/1
name: "cr_gw_295"
description: "generated CR_GW (seed 2002, index 295): CR_GW colregs CPA 240 m at 890 s"
duration_s: 1140
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 257.476682, speed_mps: 3.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.79}
    - {north_m: -1370.539461, east_m: -6170.219279, speed_mps: 3.79}
vessels:
  - name: "CR_GW 1"
    length_m: 22.7
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 986.360887, east_m: -2462.35674, course_deg: 205.959137, speed_mps: 2.41346}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

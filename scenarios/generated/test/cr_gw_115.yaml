schema: pelorus.scenario/1
name: "cr_gw_115"
description: "generated CR_GW (seed 2002, index 115): CR_GW colregs CPA 217.7 m at 865 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.642031, speed_mps: 4.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.72}
    - {north_m: -7224.579696, east_m: -459.853074, speed_mps: 4.72}
vessels:
  - name: "CR_GW 1"
    length_m: 20.5
    width_m: 4.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5390.607494, east_m: -1189.406906, course_deg: 42.135864, speed_mps: 1.965471}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

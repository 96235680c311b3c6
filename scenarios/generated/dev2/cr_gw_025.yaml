schema: pelorus.scenario/1
name: "cr_gw_025"
description: "generated CR_GW (seed 3003, index 25): CR_GW colregs CPA 141.6 m at 536 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 98.985527, speed_mps: 6.43}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.43}
    - {north_m: -1095.700037, east_m: 6929.30578, speed_mps: 6.43}
vessels:
  - name: "CR_GW 1"
    length_m: 8.2
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3316.938279, east_m: 4473.95381, course_deg: 336.596881, speed_mps: 5.415964}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

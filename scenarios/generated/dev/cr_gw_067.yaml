schema: pelorus.scenario/1
name: "cr_gw_067"
description: "generated CR_GW (seed 1001, index 67): CR_GW colregs CPA 186 m at 556 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 121.347413, speed_mps: 5.21}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.21}
    - {north_m: -3208.753988, east_m: 5267.648607, speed_mps: 5.21}
vessels:
  - name: "CR_GW 1"
    length_m: 10.8
    width_m: 3.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3024.171508, east_m: 1566.728964, course_deg: 27.775093, speed_mps: 2.887773}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

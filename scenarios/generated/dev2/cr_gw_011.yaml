schema: pelorus.scenario/1
name: "cr_gw_011"
description: "generated CR_GW (seed 3003, index 11): CR_GW colregs CPA 142.3 m at 367 s"
duration_s: 610
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 324.325333, speed_mps: 5.67}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.67}
    - {north_m: 4434.328293, east_m: -3183.416134, speed_mps: 5.67}
vessels:
  - name: "CR_GW 1"
    length_m: 27.1
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1080.605017, east_m: 2142.971904, course_deg: 282.239944, speed_mps: 9.516205}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

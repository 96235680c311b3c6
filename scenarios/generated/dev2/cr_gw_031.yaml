schema: pelorus.scenario/1
name: "cr_gw_031"
description: "generated CR_GW (seed 3003, index 31): CR_GW colregs CPA 192.7 m at 731 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 350.856461, speed_mps: 3.01}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.01}
    - {north_m: 4886.904556, east_m: -786.564621, speed_mps: 3.01}
vessels:
  - name: "CR_GW 1"
    length_m: 21.2
    width_m: 5.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2761.257642, east_m: 2035.163018, course_deg: 259.59108, speed_mps: 3.522562}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

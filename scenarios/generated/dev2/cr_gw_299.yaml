schema: pelorus.scenario/1
name: "cr_gw_299"
description: "generated CR_GW (seed 3003, index 299): CR_GW colregs CPA 209.2 m at 857 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 243.457756, speed_mps: 3.5}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.5}
    - {north_m: -2614.116528, east_m: -5233.440052, speed_mps: 3.5}
vessels:
  - name: "CR_GW 1"
    length_m: 22
    width_m: 5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1675.356611, east_m: -2995.863734, course_deg: 171.90546, speed_mps: 3.331501}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

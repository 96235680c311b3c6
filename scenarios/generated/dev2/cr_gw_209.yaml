schema: pelorus.scenario/1
name: "cr_gw_209"
description: "generated CR_GW (seed 3003, index 209): CR_GW colregs CPA 221.7 m at 791 s"
duration_s: 1040
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 279.984895, speed_mps: 3.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.25}
    - {north_m: 932.830391, east_m: -5298.511816, speed_mps: 3.25}
vessels:
  - name: "CR_GW 1"
    length_m: 20.1
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4455.439342, east_m: -1878.737668, course_deg: 191.914526, speed_mps: 5.277436}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

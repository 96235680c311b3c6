schema: pelorus.scenario/1
name: "ms_263"
description: "generated MS (seed 2002, index 263): OT_en non_cooperating CPA 256.3 m at 1233 s; CR_GW colregs CPA 176 m at 689 s"
duration_s: 1480
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 183.57926, speed_mps: 3.94}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.94}
    - {north_m: -7815.924399, east_m: -488.895933, speed_mps: 3.94}
vessels:
  - name: "OT_en 1"
    length_m: 26.6
    width_m: 6.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4337.366224, east_m: 1310.182983, course_deg: 191.519324, speed_mps: 7.530174}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false
  - name: "CR_GW 2"
    length_m: 11.5
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -646.424059, east_m: -3202.226183, course_deg: 122.36079, speed_mps: 5.132879}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

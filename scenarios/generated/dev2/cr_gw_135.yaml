schema: pelorus.scenario/1
name: "cr_gw_135"
description: "generated CR_GW (seed 3003, index 135): CR_GW non_cooperating CPA 38.5 m at 611 s"
duration_s: 860
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 97.153113, speed_mps: 4.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.39}
    - {north_m: -719.160344, east_m: 5730.449682, speed_mps: 4.39}
vessels:
  - name: "CR_GW 1"
    length_m: 35.1
    width_m: 7.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1131.305859, east_m: 3016.24642, course_deg: 334.07625, speed_mps: 1.386551}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false

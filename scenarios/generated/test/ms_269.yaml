schema: pelorus.scenario/1
name: "ms_269"
description: "generated MS (seed 2002, index 269): HO colregs CPA 149 m at 356 s; CR_GW non_cooperating CPA 45.5 m at 464 s"
duration_s: 710
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 339.731481, speed_mps: 3.79}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.79}
    - {north_m: 4400.436722, east_m: -1625.022914, speed_mps: 3.79}
vessels:
  - name: "HO 1"
    length_m: 36.6
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3304.854567, east_m: -316.901291, course_deg: 180.092289, speed_mps: 5.664258}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 39.1
    width_m: 9.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2238.838976, east_m: -239.006698, course_deg: 209.1204, speed_mps: 1.439546}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: false

schema: pelorus.scenario/1
name: "ms_281"
description: "generated MS (seed 2002, index 281): HO colregs CPA 5.4 m at 706 s; CR_SO wrong_way CPA 227.6 m at 446 s; CR_GW colregs CPA 16.2 m at 318 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 29.616075, speed_mps: 6.38}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.38}
    - {north_m: 7007.881238, east_m: 3983.631704, speed_mps: 6.38}
vessels:
  - name: "HO 1"
    length_m: 9.9
    width_m: 3.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6317.989348, east_m: 4249.312057, course_deg: 220.019742, speed_mps: 4.440506}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_SO 2"
    length_m: 35.9
    width_m: 12
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4662.724148, east_m: 448.84874, course_deg: 151.71614, speed_mps: 5.605549}
    behaviour:
      type: non_cooperating
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
      wrong_way_turn: true
  - name: "CR_GW 3"
    length_m: 14.6
    width_m: 3.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1496.356201, east_m: 1545.358343, course_deg: 296.503714, speed_mps: 1.953419}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ms_113"
description: "generated MS (seed 2002, index 113): CR_SO colregs CPA 102.5 m at 694 s; HO colregs CPA 184.5 m at 581 s; HO colregs CPA 115.7 m at 849 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 79.273577, speed_mps: 4.87}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.87}
    - {north_m: 1360.218896, east_m: 7180.602582, speed_mps: 4.87}
vessels:
  - name: "CR_SO 1"
    length_m: 30.1
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5971.796155, east_m: 2363.835772, course_deg: 168.94758, speed_mps: 7.902508}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 2"
    length_m: 14.9
    width_m: 3.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 461.230681, east_m: 5307.358155, course_deg: 275.607884, speed_mps: 4.394179}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "HO 3"
    length_m: 8.1
    width_m: 1.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -344.332703, east_m: 7279.190192, course_deg: 287.229164, speed_mps: 3.969365}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

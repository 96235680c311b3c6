schema: pelorus.scenario/1
name: "ms_287"
description: "generated MS (seed 2002, index 287): OT_ing colregs CPA 173.3 m at 1013 s; CR_GW colregs CPA 242.5 m at 503 s; OT_en colregs CPA 46.1 m at 1001 s"
duration_s: 1260
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 287.733371, speed_mps: 7.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.46}
    - {north_m: 3472.17991, east_m: -10857.939345, speed_mps: 7.46}
vessels:
  - name: "OT_ing 1"
    length_m: 6.9
    width_m: 2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3406.381666, east_m: -5476.310564, course_deg: 239.714211, speed_mps: 1.868704}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 16.4
    width_m: 4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4058.605152, east_m: -2665.475027, course_deg: 200.253211, speed_mps: 6.431121}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 3"
    length_m: 22.7
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -6856.426141, east_m: 2898.324137, course_deg: 312.184424, speed_mps: 13.552202}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

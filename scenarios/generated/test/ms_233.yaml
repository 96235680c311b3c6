schema: pelorus.scenario/1
name: "ms_233"
description: "generated MS (seed 2002, index 233): OT_en colregs CPA 160.4 m at 631 s; OT_en colregs CPA 201.2 m at 733 s; CR_GW colregs CPA 36.1 m at 683 s"
duration_s: 980
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 76.272907, speed_mps: 3.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.85}
    - {north_m: 1369.918642, east_m: 5608.105912, speed_mps: 3.85}
vessels:
  - name: "OT_en 1"
    length_m: 19.2
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1034.749199, east_m: -3048.303318, course_deg: 75.039258, speed_mps: 8.941607}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "OT_en 2"
    length_m: 30.4
    width_m: 8.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1996.95072, east_m: -1644.367289, course_deg: 104.684924, speed_mps: 6.389048}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 3"
    length_m: 14
    width_m: 4.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2186.280058, east_m: 2847.623109, course_deg: 353.574843, speed_mps: 4.096136}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

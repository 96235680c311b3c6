schema: pelorus.scenario/1
name: "ms_017"
description: "generated MS (seed 2002, index 17): OT_en colregs CPA 125.1 m at 385 s; CR_GW colregs CPA 1.1 m at 763 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 257.714763, speed_mps: 4.54}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.54}
    - {north_m: -1401.232439, east_m: -6434.597175, speed_mps: 4.54}
vessels:
  - name: "OT_en 1"
    length_m: 36.2
    width_m: 11.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -230.498643, east_m: 2264.692561, course_deg: 266.164375, speed_mps: 10.349722}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 24.5
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3811.967937, east_m: -3697.783045, course_deg: 176.066121, speed_mps: 5.978012}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

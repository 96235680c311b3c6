schema: pelorus.scenario/1
name: "cr_gw_105"
description: "generated CR_GW (seed 3003, index 105): CR_GW colregs CPA 226.9 m at 804 s"
duration_s: 1050
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 7.879773, speed_mps: 6.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.44}
    - {north_m: 8679.26852, east_m: 1201.225187, speed_mps: 6.44}
vessels:
  - name: "CR_GW 1"
    length_m: 27.1
    width_m: 6.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2480.720133, east_m: 2530.902663, course_deg: 325.068762, speed_mps: 4.277949}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

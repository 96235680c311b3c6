schema: pelorus.scenario/1
name: "cr_gw_181"
description: "generated CR_GW (seed 2002, index 181): CR_GW colregs CPA 7.3 m at 696 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 127.268062, speed_mps: 5.7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.7}
    - {north_m: -4455.599279, east_m: 5855.578457, speed_mps: 5.7}
vessels:
  - name: "CR_GW 1"
    length_m: 31.1
    width_m: 7.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2880.464047, east_m: 660.400127, course_deg: 79.127354, speed_mps: 3.641919}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

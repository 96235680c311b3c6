schema: pelorus.scenario/1
name: "cr_gw_121"
description: "generated CR_GW (seed 2002, index 121): CR_GW colregs CPA 264 m at 638 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 285.317379, speed_mps: 5.86}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.86}
    - {north_m: 1890.580426, east_m: -6902.571397, speed_mps: 5.86}
vessels:
  - name: "CR_GW 1"
    length_m: 13.5
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4579.291677, east_m: 1110.985396, course_deg: 234.710232, speed_mps: 9.544393}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

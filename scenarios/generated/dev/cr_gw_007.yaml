schema: pelorus.scenario/1
name: "cr_gw_007"
description: "generated CR_GW (seed 1001, index 7): CR_GW colregs CPA 54.5 m at 663 s"
duration_s: 910
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 262.646601, speed_mps: 6.43}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.43}
    - {north_m: -1004.879936, east_m: -7786.727683, speed_mps: 6.43}
vessels:
  - name: "CR_GW 1"
    length_m: 27.3
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4587.073906, east_m: -122.053739, course_deg: 219.039377, speed_mps: 9.963067}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

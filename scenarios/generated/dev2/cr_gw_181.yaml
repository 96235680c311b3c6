schema: pelorus.scenario/1
name: "cr_gw_181"
description: "generated CR_GW (seed 3003, index 181): CR_GW colregs CPA 82.8 m at 439 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 250.949369, speed_mps: 6.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.44}
    - {north_m: -2082.193569, east_m: -6029.814473, speed_mps: 6.44}
vessels:
  - name: "CR_GW 1"
    length_m: 12.1
    width_m: 2.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3011.602553, east_m: -2614.625198, course_deg: 179.92306, speed_mps: 8.839277}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

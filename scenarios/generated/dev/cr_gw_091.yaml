schema: pelorus.scenario/1
name: "cr_gw_091"
description: "generated CR_GW (seed 1001, index 91): CR_GW colregs CPA 26.4 m at 757 s"
duration_s: 1000
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 182.355471, speed_mps: 5.93}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.93}
    - {north_m: -7923.29973, east_m: -325.916217, speed_mps: 5.93}
vessels:
  - name: "CR_GW 1"
    length_m: 6.9
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -510.009003, east_m: -6400.488312, course_deg: 122.450288, speed_mps: 9.722543}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

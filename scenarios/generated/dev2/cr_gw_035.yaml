schema: pelorus.scenario/1
name: "cr_gw_035"
description: "generated CR_GW (seed 3003, index 35): CR_GW colregs CPA 9.9 m at 543 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 271.601036, speed_mps: 4.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.88}
    - {north_m: 163.592631, east_m: -5852.914188, speed_mps: 4.88}
vessels:
  - name: "CR_GW 1"
    length_m: 23.2
    width_m: 7.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4089.611699, east_m: -3947.005692, course_deg: 161.932949, speed_mps: 7.772471}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

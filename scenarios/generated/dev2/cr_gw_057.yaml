schema: pelorus.scenario/1
name: "cr_gw_057"
description: "generated CR_GW (seed 3003, index 57): CR_GW colregs CPA 14.3 m at 886 s"
duration_s: 1130
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 95.792419, speed_mps: 5.1}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.1}
    - {north_m: -783.478124, east_m: 7723.362676, speed_mps: 5.1}
vessels:
  - name: "CR_GW 1"
    length_m: 20.3
    width_m: 5.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4121.632665, east_m: 1017.563171, course_deg: 43.584312, speed_mps: 5.716625}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

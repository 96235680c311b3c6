schema: pelorus.scenario/1
name: "cr_so_296"
description: "generated CR_SO (seed 2002, index 296): CR_SO colregs CPA 180 m at 497 s"
duration_s: 740
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 48.294142, speed_mps: 5.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.44}
    - {north_m: 4008.872007, east_m: 4498.53316, speed_mps: 5.44}
vessels:
  - name: "CR_SO 1"
    length_m: 18.5
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4213.073451, east_m: -478.489323, course_deg: 131.704717, speed_mps: 7.207279}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_019"
description: "generated CR_GW (seed 1001, index 19): CR_GW colregs CPA 101.5 m at 354 s"
duration_s: 600
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 357.130736, speed_mps: 7.63}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.63}
    - {north_m: 6569.753513, east_m: -329.27614, speed_mps: 7.63}
vessels:
  - name: "CR_GW 1"
    length_m: 20.4
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1069.24679, east_m: 4055.178005, course_deg: 290.195538, speed_mps: 12.527303}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_151"
description: "generated CR_GW (seed 2002, index 151): CR_GW colregs CPA 126.5 m at 398 s"
duration_s: 640
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 113.420422, speed_mps: 4.74}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.74}
    - {north_m: -2000.730063, east_m: 4618.896857, speed_mps: 4.74}
vessels:
  - name: "CR_GW 1"
    length_m: 9.8
    width_m: 3.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -1991.832251, east_m: 1782.436212, course_deg: 2.056376, speed_mps: 3.321159}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

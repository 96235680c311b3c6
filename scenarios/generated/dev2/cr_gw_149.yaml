schema: pelorus.scenario/1
name: "cr_gw_149"
description: "generated CR_GW (seed 3003, index 149): CR_GW colregs CPA 214.6 m at 344 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 137.86609, speed_mps: 6.75}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.75}
    - {north_m: -4436.495895, east_m: 4013.453678, speed_mps: 6.75}
vessels:
  - name: "CR_GW 1"
    length_m: 19.6
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2631.572195, east_m: 1138.664236, course_deg: 15.866665, speed_mps: 2.443323}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

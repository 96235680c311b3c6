schema: pelorus.scenario/1
name: "cr_gw_153"
description: "generated CR_GW (seed 3003, index 153): CR_GW colregs CPA 211.8 m at 721 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 305.570822, speed_mps: 5.88}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.88}
    - {north_m: 4481.252037, east_m: -6266.085951, speed_mps: 5.88}
vessels:
  - name: "CR_GW 1"
    length_m: 38.7
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 3302.719561, east_m: -1076.516793, course_deg: 250.949022, speed_mps: 3.781064}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

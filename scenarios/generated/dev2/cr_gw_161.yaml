schema: pelorus.scenario/1
name: "cr_gw_161"
description: "generated CR_GW (seed 3003, index 161): CR_GW colregs CPA 59 m at 510 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 88.420567, speed_mps: 3.25}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.25}
    - {north_m: 122.30997, east_m: 4435.814076, speed_mps: 3.25}
vessels:
  - name: "CR_GW 1"
    length_m: 24.6
    width_m: 6.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2082.903813, east_m: 766.130228, course_deg: 23.769793, speed_mps: 4.603436}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_089"
description: "generated CR_GW (seed 3003, index 89): CR_GW colregs CPA 100.7 m at 746 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 135.331993, speed_mps: 3.15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.15}
    - {north_m: -3640.236927, east_m: 3598.293674, speed_mps: 3.15}
vessels:
  - name: "CR_GW 1"
    length_m: 26.2
    width_m: 7.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5406.869635, east_m: 1470.923112, course_deg: 1.287973, speed_mps: 4.975224}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_221"
description: "generated CR_GW (seed 3003, index 221): CR_GW colregs CPA 96.1 m at 693 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 21.619536, speed_mps: 6.26}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.26}
    - {north_m: 7329.739675, east_m: 2904.940559, speed_mps: 6.26}
vessels:
  - name: "CR_GW 1"
    length_m: 22.6
    width_m: 5.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4845.343782, east_m: 3466.386707, course_deg: 244.194328, speed_mps: 2.864156}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

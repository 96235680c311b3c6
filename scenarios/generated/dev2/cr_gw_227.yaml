schema: pelorus.scenario/1
name: "cr_gw_227"
description: "generated CR_GW (seed 3003, index 227): CR_GW colregs CPA 77 m at 631 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 276.823459, speed_mps: 5.83}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.83}
    - {north_m: 847.166502, east_m: -7079.894991, speed_mps: 5.83}
vessels:
  - name: "CR_GW 1"
    length_m: 25
    width_m: 6.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1831.076965, east_m: -3373.052962, course_deg: 192.202585, speed_mps: 2.370281}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_133"
description: "generated CR_GW (seed 2002, index 133): CR_GW colregs CPA 102.2 m at 641 s"
duration_s: 890
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 35.434716, speed_mps: 3.96}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.96}
    - {north_m: 4501.152136, east_m: 3202.908804, speed_mps: 3.96}
vessels:
  - name: "CR_GW 1"
    length_m: 12.2
    width_m: 4.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1179.679399, east_m: 1745.220715, course_deg: 341.585151, speed_mps: 1.60591}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_215"
description: "generated CR_GW (seed 3003, index 215): CR_GW colregs CPA 213 m at 675 s"
duration_s: 920
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 58.872671, speed_mps: 6.06}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.06}
    - {north_m: 3915.936733, east_m: 6484.527318, speed_mps: 6.06}
vessels:
  - name: "CR_GW 1"
    length_m: 34.1
    width_m: 10.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 958.50311, east_m: 6598.648958, course_deg: 293.686097, speed_mps: 5.044813}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_066"
description: "generated HO (seed 2002, index 66): HO colregs CPA 86.9 m at 579 s"
duration_s: 820
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 268.974373, speed_mps: 3.63}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.63}
    - {north_m: -89.079249, east_m: -4975.802694, speed_mps: 3.63}
vessels:
  - name: "HO 1"
    length_m: 20.9
    width_m: 6.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -598.398969, east_m: -2954.673378, course_deg: 61.346224, speed_mps: 1.712827}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_132"
description: "generated HO (seed 3003, index 132): HO colregs CPA 110.6 m at 638 s"
duration_s: 880
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 88.728214, speed_mps: 7.52}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.52}
    - {north_m: 191.267956, east_m: 8615.477139, speed_mps: 7.52}
vessels:
  - name: "HO 1"
    length_m: 26.7
    width_m: 5.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 419.910023, east_m: 6373.66074, course_deg: 262.678564, speed_mps: 2.493487}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

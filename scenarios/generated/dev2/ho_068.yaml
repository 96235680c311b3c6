schema: pelorus.scenario/1
name: "ho_068"
description: "generated HO (seed 3003, index 68): HO colregs CPA 142.2 m at 696 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 158.524912, speed_mps: 3.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.19}
    - {north_m: -4651.581373, east_m: 1829.97068, speed_mps: 3.19}
vessels:
  - name: "HO 1"
    length_m: 30.4
    width_m: 9.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4007.880791, east_m: 697.552307, course_deg: 359.297019, speed_mps: 2.745313}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

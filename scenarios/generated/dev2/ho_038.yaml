schema: pelorus.scenario/1
name: "ho_038"
description: "generated HO (seed 3003, index 38): HO colregs CPA 49.8 m at 719 s"
duration_s: 960
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 178.8016, speed_mps: 3.62}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.62}
    - {north_m: -5474.002398, east_m: 114.511073, speed_mps: 3.62}
vessels:
  - name: "HO 1"
    length_m: 22.7
    width_m: 6.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5009.826686, east_m: 1662.285926, course_deg: 327.215676, speed_mps: 4.007901}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_200"
description: "generated HO (seed 3003, index 200): HO colregs CPA 146.8 m at 506 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 305.741296, speed_mps: 4.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.22}
    - {north_m: 3017.012721, east_m: -4192.237975, speed_mps: 4.22}
vessels:
  - name: "HO 1"
    length_m: 8.4
    width_m: 2.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1845.811703, east_m: -5002.233054, course_deg: 97.89147, speed_mps: 6.618282}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

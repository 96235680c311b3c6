schema: pelorus.scenario/1
name: "ho_216"
description: "generated HO (seed 2002, index 216): HO colregs CPA 15.2 m at 532 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 62.168779, speed_mps: 4.52}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.52}
    - {north_m: 2579.729035, east_m: 4886.435661, speed_mps: 4.52}
vessels:
  - name: "HO 1"
    length_m: 6.6
    width_m: 1.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2393.623471, east_m: 4263.222601, course_deg: 238.901617, speed_mps: 4.666802}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_000"
description: "generated HO (seed 2002, index 0): HO colregs CPA 39.5 m at 550 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 20.803073, speed_mps: 7.54}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.54}
    - {north_m: 7508.366824, east_m: 2852.621888, speed_mps: 7.54}
vessels:
  - name: "HO 1"
    length_m: 32.3
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5274.874152, east_m: 1242.803093, course_deg: 172.109322, speed_mps: 2.545474}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

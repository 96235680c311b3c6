schema: pelorus.scenario/1
name: "ho_072"
description: "generated HO (seed 2002, index 72): HO colregs CPA 161.9 m at 842 s"
duration_s: 1090
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 3.418657, speed_mps: 5.66}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.66}
    - {north_m: 8154.862251, east_m: 487.152986, speed_mps: 5.66}
vessels:
  - name: "HO 1"
    length_m: 39.5
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6551.440274, east_m: 1005.39742, course_deg: 197.1651, speed_mps: 2.256436}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

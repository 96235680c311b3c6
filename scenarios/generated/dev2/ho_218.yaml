schema: pelorus.scenario/1
name: "ho_218"
description: "generated HO (seed 3003, index 218): HO colregs CPA 222.9 m at 410 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 186.464907, speed_mps: 7.64}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.64}
    - {north_m: -6997.617416, east_m: -792.936479, speed_mps: 7.64}
vessels:
  - name: "HO 1"
    length_m: 22.5
    width_m: 5.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -5653.509047, east_m: -1810.478913, course_deg: 25.55704, speed_mps: 7.022565}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_186"
description: "generated HO (seed 3003, index 186): HO colregs CPA 49.8 m at 527 s"
duration_s: 770
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 7.816801, speed_mps: 5.48}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.48}
    - {north_m: 6161.80748, east_m: 845.903503, speed_mps: 5.48}
vessels:
  - name: "HO 1"
    length_m: 34
    width_m: 11.4
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4117.238786, east_m: -225.180526, course_deg: 155.643468, speed_mps: 2.613629}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

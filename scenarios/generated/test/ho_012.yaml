schema: pelorus.scenario/1
name: "ho_012"
description: "generated HO (seed 2002, index 12): HO colregs CPA 217.8 m at 554 s"
duration_s: 800
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 51.921671, speed_mps: 3.85}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.85}
    - {north_m: 3133.029963, east_m: 3998.815231, speed_mps: 3.85}
vessels:
  - name: "HO 1"
    length_m: 26.4
    width_m: 5.7
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2372.323261, east_m: 2683.802159, course_deg: 232.142364, speed_mps: 2.603803}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

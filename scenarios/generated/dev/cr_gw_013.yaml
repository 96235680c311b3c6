schema: pelorus.scenario/1
name: "cr_gw_013"
description: "generated CR_GW (seed 1001, index 13): CR_GW colregs CPA 19.1 m at 703 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 319.819063, speed_mps: 6.98}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.98}
    - {north_m: 6594.176666, east_m: -5568.751665, speed_mps: 6.98}
vessels:
  - name: "CR_GW 1"
    length_m: 15.3
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 7072.836315, east_m: -2032.32363, course_deg: 198.527306, speed_mps: 4.986113}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

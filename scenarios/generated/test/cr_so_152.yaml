schema: pelorus.scenario/1
name: "cr_so_152"
description: "generated CR_SO (seed 2002, index 152): CR_SO colregs CPA 193.4 m at 656 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 105.549481, speed_mps: 4.6}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.6}
    - {north_m: -1645.952722, east_m: 5915.27173, speed_mps: 4.6}
vessels:
  - name: "CR_SO 1"
    length_m: 8.9
    width_m: 1.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4152.053294, east_m: 1818.506494, course_deg: 169.392345, speed_mps: 7.566045}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

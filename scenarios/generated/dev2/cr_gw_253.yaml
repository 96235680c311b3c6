schema: pelorus.scenario/1
name: "cr_gw_253"
description: "generated CR_GW (seed 3003, index 253): CR_GW colregs CPA 92.1 m at 697 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 260.420301, speed_mps: 5.31}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.31}
    - {north_m: -1163.504469, east_m: -6893.905374, speed_mps: 5.31}
vessels:
  - name: "CR_GW 1"
    length_m: 17.2
    width_m: 4.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2179.768873, east_m: -2202.479813, course_deg: 206.935705, speed_mps: 4.388569}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

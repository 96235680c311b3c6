schema: pelorus.scenario/1
name: "cr_gw_073"
description: "generated CR_GW (seed 1001, index 73): CR_GW colregs CPA 226 m at 865 s"
duration_s: 1110
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 12.435287, speed_mps: 6.12}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.12}
    - {north_m: 8586.910157, east_m: 1893.499457, speed_mps: 6.12}
vessels:
  - name: "CR_GW 1"
    length_m: 25
    width_m: 6.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1754.093813, east_m: 5622.650773, course_deg: 306.013896, speed_mps: 6.2974}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

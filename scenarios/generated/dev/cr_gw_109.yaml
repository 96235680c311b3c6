schema: pelorus.scenario/1
name: "cr_gw_109"
description: "generated CR_GW (seed 1001, index 109): CR_GW colregs CPA 155.4 m at 857 s"
duration_s: 1100
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 19.862119, speed_mps: 3.22}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.22}
    - {north_m: 5212.322851, east_m: 1882.93773, speed_mps: 3.22}
vessels:
  - name: "CR_GW 1"
    length_m: 28.6
    width_m: 8.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -26.301054, east_m: 2019.397571, course_deg: 336.513244, speed_mps: 3.138163}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

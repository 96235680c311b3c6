schema: pelorus.scenario/1
name: "cr_gw_177"
description: "generated CR_GW (seed 3003, index 177): CR_GW colregs CPA 23.8 m at 625 s"
duration_s: 870
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 165.285911, speed_mps: 5.34}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.34}
    - {north_m: -6427.853136, east_m: 1688.005244, speed_mps: 5.34}
vessels:
  - name: "CR_GW 1"
    length_m: 28.6
    width_m: 7.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2174.400787, east_m: -2074.667887, course_deg: 109.983727, speed_mps: 5.006025}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

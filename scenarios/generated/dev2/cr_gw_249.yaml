schema: pelorus.scenario/1
name: "cr_gw_249"
description: "generated CR_GW (seed 3003, index 249): CR_GW colregs CPA 116.8 m at 340 s"
duration_s: 580
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 229.772141, speed_mps: 3.83}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.83}
    - {north_m: -2726.302499, east_m: -3222.963333, speed_mps: 3.83}
vessels:
  - name: "CR_GW 1"
    length_m: 19.1
    width_m: 5.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -9.378418, east_m: -3065.533953, course_deg: 109.048247, speed_mps: 6.441594}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

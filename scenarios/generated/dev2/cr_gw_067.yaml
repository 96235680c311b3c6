schema: pelorus.scenario/1
name: "cr_gw_067"
description: "generated CR_GW (seed 3003, index 67): CR_GW colregs CPA 65.5 m at 438 s"
duration_s: 680
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 273.554043, speed_mps: 7.92}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.92}
    - {north_m: 457.833258, east_m: -7371.395802, speed_mps: 7.92}
vessels:
  - name: "CR_GW 1"
    length_m: 22.8
    width_m: 4.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 5252.550043, east_m: -1554.986507, course_deg: 201.307005, speed_mps: 12.383714}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_005"
description: "generated CR_GW (seed 3003, index 5): CR_GW colregs CPA 111.3 m at 702 s"
duration_s: 950
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 335.693346, speed_mps: 5.44}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.44}
    - {north_m: 6532.596092, east_m: -2950.493568, speed_mps: 5.44}
vessels:
  - name: "CR_GW 1"
    length_m: 8.1
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4705.713301, east_m: -257.478421, course_deg: 229.283389, speed_mps: 2.679616}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_037"
description: "generated CR_GW (seed 2002, index 37): CR_GW colregs CPA 178.8 m at 460 s"
duration_s: 700
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 265.063244, speed_mps: 6.19}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.19}
    - {north_m: -544.9931, east_m: -6309.50644, speed_mps: 6.19}
vessels:
  - name: "CR_GW 1"
    length_m: 37.9
    width_m: 7.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2053.459049, east_m: -4872.43391, course_deg: 141.414002, speed_mps: 6.849744}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_001"
description: "generated CR_GW (seed 3003, index 1): CR_GW colregs CPA 163.8 m at 775 s"
duration_s: 1020
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 263.80814, speed_mps: 6.95}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.95}
    - {north_m: -980.322486, east_m: -9035.977469, speed_mps: 6.95}
vessels:
  - name: "CR_GW 1"
    length_m: 13.2
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 6470.007142, east_m: -4357.223519, course_deg: 189.055237, speed_mps: 9.324537}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_275"
description: "generated CR_GW (seed 3003, index 275): CR_GW colregs CPA 65.5 m at 749 s"
duration_s: 990
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 127.013804, speed_mps: 5.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.72}
    - {north_m: -4613.062385, east_m: 6118.673, speed_mps: 5.72}
vessels:
  - name: "CR_GW 1"
    length_m: 22.3
    width_m: 5.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4296.023281, east_m: -739.7656, course_deg: 67.159801, speed_mps: 5.933522}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

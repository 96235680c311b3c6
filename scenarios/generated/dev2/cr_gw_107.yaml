schema: pelorus.scenario/1
name: "cr_gw_107"
description: "generated CR_GW (seed 3003, index 107): CR_GW colregs CPA 167.7 m at 414 s"
duration_s: 660
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 337.627578, speed_mps: 4.02}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4.02}
    - {north_m: 4302.950602, east_m: -1771.125732, speed_mps: 4.02}
vessels:
  - name: "CR_GW 1"
    length_m: 9.8
    width_m: 2.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2242.139994, east_m: -646.932198, course_deg: 191.469563, speed_mps: 1.823681}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

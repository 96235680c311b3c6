schema: pelorus.scenario/1
name: "cr_gw_001"
description: "generated CR_GW (seed 2002, index 1): CR_GW colregs CPA 129.4 m at 476 s"
duration_s: 720
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 136.050408, speed_mps: 5.72}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.72}
    - {north_m: -4404.946228, east_m: 4246.323974, speed_mps: 5.72}
vessels:
  - name: "CR_GW 1"
    length_m: 30.2
    width_m: 10.8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -3873.601362, east_m: -767.096148, course_deg: 52.594136, speed_mps: 6.688595}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

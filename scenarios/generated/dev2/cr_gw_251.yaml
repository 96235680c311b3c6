schema: pelorus.scenario/1
name: "cr_gw_251"
description: "generated CR_GW (seed 3003, index 251): CR_GW colregs CPA 61.4 m at 653 s"
duration_s: 900
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 341.649612, speed_mps: 7.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.84}
    - {north_m: 8595.493116, east_m: -2851.075954, speed_mps: 7.84}
vessels:
  - name: "CR_GW 1"
    length_m: 10.1
    width_m: 2.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4064.189078, east_m: 579.064693, course_deg: 290.208205, speed_mps: 3.476314}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_015"
description: "generated CR_GW (seed 3003, index 15): CR_GW colregs CPA 232.8 m at 690 s"
duration_s: 940
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 276.681944, speed_mps: 3.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.9}
    - {north_m: 659.282996, east_m: -5627.512944, speed_mps: 3.9}
vessels:
  - name: "CR_GW 1"
    length_m: 15.2
    width_m: 3.6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1909.693999, east_m: -3332.575831, course_deg: 163.499191, speed_mps: 2.705559}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

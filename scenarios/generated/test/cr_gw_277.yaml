schema: pelorus.scenario/1
name: "cr_gw_277"
description: "generated CR_GW (seed 2002, index 277): CR_GW colregs CPA 57.5 m at 768 s"
duration_s: 1010
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 112.300548, speed_mps: 3.66}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.66}
    - {north_m: -2161.660404, east_m: 5270.528992, speed_mps: 3.66}
vessels:
  - name: "CR_GW 1"
    length_m: 6.6
    width_m: 1.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -4453.504182, east_m: 247.329271, course_deg: 35.401412, speed_mps: 5.418465}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

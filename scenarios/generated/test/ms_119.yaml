schema: pelorus.scenario/1
name: "ms_119"
description: "generated MS (seed 2002, index 119): OT_en colregs CPA 129.9 m at 535 s; CR_GW colregs CPA 35.4 m at 593 s"
duration_s: 840
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 33.393725, speed_mps: 3.59}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.59}
    - {north_m: 4187.565301, east_m: 2760.532595, speed_mps: 3.59}
vessels:
  - name: "OT_en 1"
    length_m: 7.3
    width_m: 2.3
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2296.476076, east_m: -873.84591, course_deg: 28.046206, speed_mps: 8.149946}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4
  - name: "CR_GW 2"
    length_m: 11.9
    width_m: 3.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 20.040197, east_m: 4100.049764, course_deg: 300.475392, speed_mps: 5.72559}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

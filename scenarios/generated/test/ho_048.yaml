schema: pelorus.scenario/1
name: "ho_048"
description: "generated HO (seed 2002, index 48): HO colregs CPA 159.1 m at 348 s"
duration_s: 590
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 327.193772, speed_mps: 7.82}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.82}
    - {north_m: 5558.949948, east_m: -3583.354004, speed_mps: 7.82}
vessels:
  - name: "HO 1"
    length_m: 11.3
    width_m: 2.9
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4127.841364, east_m: -3428.811097, course_deg: 136.6547, speed_mps: 7.644146}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

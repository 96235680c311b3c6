schema: pelorus.scenario/1
name: "cr_gw_235"
description: "generated CR_GW (seed 2002, index 235): CR_GW colregs CPA 160.7 m at 546 s"
duration_s: 790
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 168.121443, speed_mps: 3.9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 3.9}
    - {north_m: -4972.195917, east_m: 1045.86269, speed_mps: 3.9}
vessels:
  - name: "CR_GW 1"
    length_m: 34.6
    width_m: 10.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -2381.691633, east_m: -819.661943, course_deg: 72.924934, speed_mps: 2.112399}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

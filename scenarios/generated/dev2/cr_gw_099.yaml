schema: pelorus.scenario/1
name: "cr_gw_099"
description: "generated CR_GW (seed 3003, index 99): CR_GW colregs CPA 179.9 m at 535 s"
duration_s: 780
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 217.682154, speed_mps: 6.71}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 6.71}
    - {north_m: -5724.930331, east_m: -4421.881403, speed_mps: 6.71}
vessels:
  - name: "CR_GW 1"
    length_m: 20.9
    width_m: 7.1
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1892.834818, east_m: -1698.489813, course_deg: 184.601326, speed_mps: 8.634969}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "ho_156"
description: "generated HO (seed 2002, index 156): HO colregs CPA 265.5 m at 384 s"
duration_s: 630
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 6.722958, speed_mps: 7.46}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7.46}
    - {north_m: 6653.730975, east_m: 784.336762, speed_mps: 7.46}
vessels:
  - name: "HO 1"
    length_m: 21.4
    width_m: 6
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4099.244116, east_m: 272.425533, course_deg: 189.333037, speed_mps: 3.206612}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

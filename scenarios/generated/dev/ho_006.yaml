schema: pelorus.scenario/1
name: "ho_006"
description: "generated HO (seed 1001, index 6): HO colregs CPA 97.7 m at 505 s"
duration_s: 750
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 107.48607, speed_mps: 5.84}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.84}
    - {north_m: -1917.023625, east_m: 6085.180394, speed_mps: 5.84}
vessels:
  - name: "HO 1"
    length_m: 13.2
    width_m: 4.5
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -589.392079, east_m: 4059.613051, course_deg: 260.744538, speed_mps: 2.468072}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

schema: pelorus.scenario/1
name: "cr_gw_253"
description: "generated CR_GW (seed 2002, index 253): CR_GW colregs CPA 64.4 m at 724 s"
duration_s: 970
own_ship:
  name: "Telemetron"
  vessel: "../../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 315.146623, speed_mps: 5.39}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 5.39}
    - {north_m: 5124.243018, east_m: -5098.083403, speed_mps: 5.39}
vessels:
  - name: "CR_GW 1"
    length_m: 19.5
    width_m: 4.2
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 4280.866919, east_m: -520.986284, course_deg: 236.415052, speed_mps: 3.805134}
    behaviour:
      type: colregs
      detect_range_m: 1852
      safe_distance_m: 185.2
      horizon_s: 600
      turn_deg: 30
      resume_distance_m: 370.4

# A faster vessel converging from 8.5 deg abaft our starboard beam (courses 44 deg apart) on a
# collision course: not overtaking by Rule 13(b) (that needs more than 22.5 deg abaft the
# beam), so a crossing from starboard in which the own ship gives way (plugins/sbmpc README,
# "Situation at t0"). Collision point (2400, 0) at t = 600 s.
schema: pelorus.scenario/1
name: "crossing_abaft_beam"
description: "Faster vessel from just abaft the starboard beam, fine crossing angle (Rule 13(b)/15): own ship gives way to starboard"
duration_s: 900
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8
  width_m: 3
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 4}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 4}
    - {north_m: 5000, east_m: 0, speed_mps: 4}
vessels:
  - name: "ship 1"
    length_m: 30
    width_m: 8
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -405.6, east_m: 2709.0, course_deg: 316, speed_mps: 6.5}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: -405.6, east_m: 2709.0, speed_mps: 6.5}
        - {north_m: 4344.4, east_m: -1878.0, speed_mps: 6.5}

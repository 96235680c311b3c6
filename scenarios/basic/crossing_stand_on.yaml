# Converted by pelorus_scenario_convert from crossing_stand_on.yaml
schema: pelorus.scenario/1
name: "crossing_stand_on1"
description: "Basic COLREGs encounter 'crossing_stand_on', from NTNU colav-simulator scenarios/crossing_stand_on.yaml (commit af85408), open water"
duration_s: 300
origin: {lat_deg: 62.466535250, lon_deg: 6.069790082}  # UTM zone 33N north 6958000 east 40500
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_mps: 15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 15}
    - {north_m: 2000, east_m: 0, speed_mps: 15}
vessels:
  - name: "ship 1"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 1000, east_m: -1000, course_deg: 90, speed_mps: 15}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 1000, east_m: -1000, speed_mps: 15}
        - {north_m: 1000, east_m: 1000, speed_mps: 15}

# Converted by pelorus_scenario_convert from overtaken.yaml
schema: pelorus.scenario/1
name: "overtaken"
description: "Basic COLREGs encounter 'overtaken', from NTNU colav-simulator scenarios/overtaken.yaml (commit af85408), open water"
duration_s: 300
origin: {lat_deg: 62.465917149, lon_deg: 6.060213169}  # UTM zone 33N north 6958000 east 40000
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 45, speed_mps: 7}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7}
    - {north_m: 1500, east_m: 1500, speed_mps: 7}
vessels:
  - name: "ship 1"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: -500, east_m: -500, course_deg: 45, speed_mps: 15}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: -500, east_m: -500, speed_mps: 15}
        - {north_m: 1500, east_m: 1500, speed_mps: 15}

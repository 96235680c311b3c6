# Converted by pelorus_scenario_convert from overtaking.yaml
schema: pelorus.scenario/1
name: "overtaking"
description: "Basic COLREGs encounter 'overtaking', from NTNU colav-simulator scenarios/overtaking.yaml (commit af85408), open water"
duration_s: 300
origin: {lat_deg: 62.460865051, lon_deg: 6.051973728}  # UTM zone 33N north 6957500 east 39500
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 45, speed_mps: 15}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 15}
    - {north_m: 2000, east_m: 2000, speed_mps: 15}
vessels:
  - name: "ship 1"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 500, east_m: 500, course_deg: 45, speed_mps: 5}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 500, east_m: 500, speed_mps: 5}
        - {north_m: 2000, east_m: 2000, speed_mps: 5}

# Converted by pelorus_scenario_convert from head_on_sbmpc.yaml
schema: pelorus.scenario/1
name: "head_on_sbmpc"
description: "Basic COLREGs encounter 'head_on_sbmpc', from NTNU colav-simulator scenarios/head_on_sbmpc.yaml (commit af85408), open water"
duration_s: 250
origin: {lat_deg: 62.460865051, lon_deg: 6.051973728}  # UTM zone 33N north 6957500 east 39500
own_ship:
  name: "own ship"
  vessel: "../../configs/vessels/telemetron.yaml"
  length_m: 8.45
  width_m: 2.71
  start: {north_m: 0, east_m: 0, course_deg: 45, speed_mps: 9}
  waypoints:
    - {north_m: 0, east_m: 0, speed_mps: 7}
    - {north_m: 2000, east_m: 2000, speed_mps: 7}
vessels:
  - name: "ship 1"
    length_m: 8.45
    width_m: 2.71
    kinematic: {max_turn_rate_degps: 3, max_accel_mps2: 0.2}
    start: {north_m: 2000, east_m: 2000, course_deg: 225, speed_mps: 7}
    behaviour:
      type: waypoints
      waypoints:
        - {north_m: 2000, east_m: 2000, speed_mps: 7}
        - {north_m: 0, east_m: 0, speed_mps: 7}

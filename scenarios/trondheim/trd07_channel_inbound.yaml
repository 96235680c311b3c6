schema: pelorus.scenario/1
name: trd07_channel_inbound
description: "Channel passage: own ship from the fjord through the 190 m entrance behind the breakwater into the 130 m wide channel between Brattøra and Nyhavna; Ocean Space Drone I crosses the approach from starboard, north-east bound out of the basin (non-cooperating)."
duration_s: 1100
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: 2600, east_m: 2350, speed_mps: 5}
    - {north_m: 900, east_m: 2050}
    - {north_m: -450, east_m: 1830, speed_mps: 3}
    - {north_m: -650, east_m: 1740, speed_mps: 3}
    - {north_m: -800, east_m: 1620, speed_mps: 3}
    - {north_m: -1000, east_m: 1540, speed_mps: 3}
    - {north_m: -1200, east_m: 1455, speed_mps: 3}
    - {north_m: -1400, east_m: 1370, speed_mps: 3}
    - {north_m: -1600, east_m: 1278, speed_mps: 3}

vessels:
  - name: Ocean Space Drone I
    length_m: 12
    width_m: 3
    start: {north_m: -600, east_m: 800, course_deg: 43.6, speed_mps: 4.5}
    behaviour:
      type: non_cooperating
      waypoints:
        - {north_m: 1500, east_m: 2800, speed_mps: 4.5}
        - {north_m: 2600, east_m: 4300, speed_mps: 4.5}

areas:
  # Munkholmen is not in the chart data below: an approximate outline of the island
  # (about 200 m east-west, 120 m north-south, centred on the scenario origin).
  - name: Munkholmen
    type: land
    points: [[60, 0], [42, 71], [0, 100], [-42, 71], [-60, 0], [-42, -71], [0, -100], [42, -71]]

land_files:
  # Trondheim harbour and city shore (PSB-MPC grounding-hazard polygons, UTM 32), cut to the
  # field area and simplified to 2 m (the file digitises the coast at ~1 m spacing).
  - path: ../../data/trondheim-land/piren_frame_psbmpc_polygons_trd.csv
    format: psbmpc_csv
    utm_zone: 32
    clip: {north_m: [-2600, 2400], east_m: [-4600, 5000]}
    simplify_m: 2

schema: pelorus.scenario/1
name: trd08_channel_outbound
description: "Channel passage: own ship out of the channel into the fjord; Munkholmen II inbound towards the harbour, head-on in the approach (colregs)."
duration_s: 700
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: -1600, east_m: 1278, speed_mps: 3}
    - {north_m: -1400, east_m: 1370}
    - {north_m: -1200, east_m: 1455}
    - {north_m: -1000, east_m: 1540}
    - {north_m: -800, east_m: 1620}
    - {north_m: -650, east_m: 1740}
    - {north_m: -450, east_m: 1830}
    - {north_m: 900, east_m: 2050, speed_mps: 5}
    - {north_m: 2000, east_m: 2300}
    - {north_m: 2600, east_m: 4300}

vessels:
  - name: Munkholmen II
    length_m: 14
    width_m: 6
    start: {north_m: 1500, east_m: 2200, course_deg: 194.0, speed_mps: 2.5}
    behaviour:
      type: colregs
      waypoints:
        - {north_m: 900, east_m: 2050, speed_mps: 2.5}
        - {north_m: -300, east_m: 1700, speed_mps: 2.5}
        - {north_m: -300, east_m: -1500, speed_mps: 2.5}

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

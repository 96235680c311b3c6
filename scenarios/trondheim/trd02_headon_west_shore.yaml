schema: pelorus.scenario/1
name: trd02_headon_west_shore
description: "Head-on along the western shore of the harbour basin: own ship south-east about 450 m off the shore on its starboard side; Ocean Space Drone I outbound on the reciprocal route, colregs (gives way to starboard, towards open water)."
duration_s: 600
origin: {lat_deg: 63.4511, lon_deg: 10.3828}   # Munkholmen (the paper's field area)

own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  waypoints:
    - {north_m: 1400, east_m: -3800, speed_mps: 5}
    - {north_m: 400, east_m: -2600}
    - {north_m: -300, east_m: -1500}
    - {north_m: -1100, east_m: -900}

vessels:
  - name: Ocean Space Drone I
    length_m: 12
    width_m: 3
    start: {north_m: -1100, east_m: -900, course_deg: 323.1, speed_mps: 2.5}
    behaviour:
      type: colregs
      waypoints:
        - {north_m: -300, east_m: -1500, speed_mps: 2.5}
        - {north_m: 400, east_m: -2600, speed_mps: 2.5}
        - {north_m: 1400, east_m: -3800, speed_mps: 2.5}
        - {north_m: 2300, east_m: -4500, speed_mps: 2.5}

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

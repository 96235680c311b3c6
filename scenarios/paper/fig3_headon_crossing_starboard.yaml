# Kufoalor et al. (ECC 2019), Fig. 3: obstacle vessels head-on and crossing
# from starboard. Field run in the Trondheimsfjord reconstructed from the text:
# the ASV sails north at its 10 kn reference; Ocean Space Drone I comes from
# the north (head-on), Munkholmen II crosses west-bound from starboard (the ASV
# must give way). Both obstacles follow COLREGs: OSD I turns to starboard in
# the head-on, Munkholmen II stands on. An eastward current as reported.
# Vessel sizes and speeds: Table I; obstacle speeds as reported for Fig. 4.
# Geometry: without any manoeuvre OSD I would pass 50 m and Munkholmen II 0 m
# from the ASV (both < d_safe = 185.2 m); both start > 1852 m (d_init) away.
schema: pelorus.scenario/1
name: fig3_headon_crossing_starboard
description: "Paper Fig. 3: head-on (OSD I) + crossing from starboard (Munkholmen II), cooperating obstacles"
duration_s: 1000
origin: {lat_deg: 63.4600, lon_deg: 10.3700}   # Trondheimsfjord, north of Trondheim
own_ship:
  name: Telemetron
  vessel: ../../configs/vessels/telemetron.yaml
  length_m: 8.0
  width_m: 3.0
  start: {north_m: 0, east_m: 0, course_deg: 0, speed_kn: 10}
  waypoints:
    - {north_m: 0, east_m: 0, speed_kn: 10}
    - {north_m: 5000, east_m: 0, speed_kn: 10}
vessels:
  - name: Ocean Space Drone I
    length_m: 12.0
    width_m: 3.0
    vessel: ../../configs/vessels/osd1.yaml
    # Meets the ASV after 400 s: 400 s * (5.144 + 2.5) m/s = 3058 m.
    start: {north_m: 3058, east_m: 50, course_deg: 180, speed_mps: 2.5}
    behaviour:
      type: colregs
      waypoints:
        - {north_m: -2000, east_m: 50, speed_mps: 2.5}
      detect_range_m: 1852
      safe_distance_m: 185.2
      turn_deg: 30
  - name: Munkholmen II
    length_m: 14.0
    width_m: 6.0
    vessel: ../../configs/vessels/munkholmen2.yaml
    # Crosses the ASV's path where the ASV is after 550 s (2829 m north).
    start: {north_m: 2829, east_m: 1650, course_deg: 270, speed_mps: 3.0}
    behaviour:
      type: colregs
      waypoints:
        - {north_m: 2829, east_m: -2500, speed_mps: 3.0}
      detect_range_m: 1852
      safe_distance_m: 185.2
      turn_deg: 30
environment:
  current: {north_mps: 0.0, east_mps: 0.2}
  # Seapath 330+: 0.1 m RMS position, 0.1 deg RMS heading.
  nav_noise: {position_m: 0.1, heading_deg: 0.1, speed_mps: 0.02, yaw_rate_degps: 0.05, course_deg: 0.2}

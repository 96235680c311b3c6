# A real bridge network: Navico radar on multicast, GNSS / compass / AIS as NMEA 0183
# over UDP (the usual 10110), Pelorus tracks back to the chart plotter as ARPA
# TTM/TLL + OSD over UDP broadcast. Wall clock. Adapt the vars to the vessel.
schema: pelorus.graph/1
name: vessel-network
vars:
  origin_lat: 63.4305          # graph origin (NED 0,0), degrees WGS-84: near the operating area
  origin_lon: 10.3951
  nic: ""                      # radar NIC address or name ('' = any)
  nmea_port: 10110             # NMEA-UDP from the multiplexer / AIS transponder
  plotter: 255.255.255.255     # where TTM/TLL/OSD go (OpenCPN: add a UDP input on this port)
  plotter_port: 10111
  tracker: ipda                # ipda | jipda (org.pelorus.<tracker>)
clock: {mode: wall}
nodes:
  radar:
    plugin: org.pelorus.radar_simrad.driver
    rate_hz: 50
    params: {interface: "${nic}", radar_type: "4G", channel: "A"}
  nmea_in:                     # GNSS (GGA/RMC/VTG), compass (HDT/THS), ROT, and !AIVDM
    plugin: org.pelorus.nmea.input
    rate_hz: 20
    params:
      source: udp
      port: ${nmea_port}
      origin_lat_deg: ${origin_lat}
      origin_lon_deg: ${origin_lon}
  plots:
    plugin: org.pelorus.radar_simrad.plot_extractor
    trigger: spokes
  tracker:
    plugin: org.pelorus.${tracker}
    trigger: plots
  fusion:                      # radar tracks + AIS: length_m from AIS, AIS-only targets added
    plugin: org.pelorus.nmea.ais_fusion
    trigger: tracks
  obstacles:
    plugin: org.pelorus.obstacle_manager
    rate_hz: 1
  arpa_out:                    # radar tracks (not AIS-only ones) to the plotter
    plugin: org.pelorus.nmea.output
    trigger: tracks
    params:
      udp_host: "${plotter}"
      udp_port: ${plotter_port}
      origin_lat_deg: ${origin_lat}
      origin_lon_deg: ${origin_lon}
connections:
  - {from: radar.spokes, to: plots.spokes}
  - {from: nmea_in.nav, to: plots.nav}
  - {from: plots.plots, to: tracker.plots}
  - {from: nmea_in.nav, to: tracker.nav}
  - {from: tracker.tracks, to: fusion.tracks}
  - {from: nmea_in.ais, to: fusion.ais}
  - {from: fusion.tracks, to: obstacles.tracks}
  - {from: nmea_in.nav, to: obstacles.nav}
  - {from: tracker.tracks, to: arpa_out.tracks}
  - {from: nmea_in.nav, to: arpa_out.nav}

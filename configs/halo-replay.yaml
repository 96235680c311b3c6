# Replays the NMEA 0183 / AIS traffic of the HALO capture (UDP broadcast to port
# 10110 in data/navico-halo-pcap/halo_and_0183.pcap): own ship from
# GLL/HDT/VTG, AIS targets, AIS-only tracks through the fusion node, and our
# TTM/TLL/OSD written to a file. Sim clock; the input node stops the run at the
# end of the capture (6.4 s).
#   pelorus run configs/halo-replay.yaml
schema: pelorus.graph/1
name: halo-replay
vars:
  # Relative to this file once it lives in configs/ (from the draft folder: --set vars.capture=...).
  capture: !path ../data/navico-halo-pcap/halo_and_0183.pcap
  origin_lat: 53.179           # near the capture's GLL positions (Harlingen, NL)
  origin_lon: 5.268
  arpa_file: !path halo-replay-arpa.nmea
clock: {mode: sim, duration_s: 30, seed: 1}
nodes:
  nmea_in:
    plugin: org.pelorus.nmea.input
    rate_hz: 10
    params:
      source: pcap
      path: "${capture}"
      port: 10110
      replay: timestamps
      origin_lat_deg: ${origin_lat}
      origin_lon_deg: ${origin_lon}
  fusion:                      # no radar tracker here: AIS-only tracks at 1 Hz
    plugin: org.pelorus.nmea.ais_fusion
    rate_hz: 1
  arpa_out:
    plugin: org.pelorus.nmea.output
    trigger: tracks
    params:
      file: "${arpa_file}"
      origin_lat_deg: ${origin_lat}
      origin_lon_deg: ${origin_lon}
connections:
  - {from: nmea_in.ais, to: fusion.ais}
  - {from: fusion.tracks, to: arpa_out.tracks}
  - {from: nmea_in.nav, to: arpa_out.nav}

# Real Navico HALO: the bundled capture (data/navico-halo-pcap/halo_and_0183.pcap, 6.4 s, two
# complete antenna revolutions) replayed through the HALO decoder, the plot extractor (Doppler
# classes on the plots) and the IPDA tracker; own ship from the NMEA 0183 on the same network
# (GLL/HDT/VTG, Harlingen NL). Sim clock; the replay stops the run at the end of the capture.
#   pelorus run configs/halo-radar-replay.yaml --record out/halo.mcap
# Six seconds are far too short for tracks to confirm: this graph shows that a HALO plays through
# the whole perception chain, not tracking performance.
schema: pelorus.graph/1
name: halo-radar-replay
vars:
  capture: ../data/navico-halo-pcap/halo_and_0183.pcap
  origin_lat: 53.179           # near the capture's GLL positions
  origin_lon: 5.268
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
  replay:
    plugin: org.pelorus.radar_simrad.pcap_replay
    rate_hz: 50
    params: {file: "${capture}", channel: A}
  plots:
    plugin: org.pelorus.radar_simrad.plot_extractor
    trigger: spokes
    params:
      scan_period_s: 2.0        # the HALO's measured rotation period in this capture
      use_radar_heading: true   # the spokes carry true heading (HDT 296.0 deg)
      # The HALO fills the first 6 cells of every spoke with level 14 (the main bang; 14 also
      # reads as "receding" with Doppler on): 6 x 24.9 m at this capture's 25465 m spoke range.
      min_range_m: 160
  tracker:
    plugin: org.pelorus.ipda
    trigger: plots
    params: {use_plot_sigmas: true}
connections:
  - {from: replay.spokes, to: plots.spokes}
  - {from: nmea_in.nav, to: plots.nav}
  - {from: plots.plots, to: tracker.plots}
  - {from: nmea_in.nav, to: tracker.nav}

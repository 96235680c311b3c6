# Replays a recorded 4G capture through the driver's decoder and the plot extractor.
#   pelorus run plugins/radar_simrad/configs/replay_plots.yaml --set replay.file=/path/to.pcap.gz
schema: pelorus.graph/1
name: radar_replay_plots
vars:
  capture: !path ../../../data/radar_pi/4g-heading.pcap.gz
clock: {mode: sim, seed: 1}
nodes:
  replay:
    plugin: org.pelorus.radar_simrad.pcap_replay
    rate_hz: 50
    params: {file: "${capture}", speed: 1.0}
  plots:
    plugin: org.pelorus.radar_simrad.plot_extractor
    trigger: spokes
    params: {use_radar_heading: true}
connections:
  - {from: replay.spokes, to: plots.spokes}

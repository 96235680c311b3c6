# The default graph with its own ship, radar tracks and SB-MPC status sent to a Signal K
# server (plugins/signalk/README.md): every track appears as a vessel on the server's chart
# plotters (Freeboard-SK, OpenCPN, ...).
#   pelorus run configs/signalk.yaml --clock wall \
#     --set vars.signalk_url=ws://boat.local:3000/signalk/v1/stream?subscribe=none
# The origin must be the scenario's (the NED frame of the graph): the default scenario's here.
# Access token: --set signalk.token=... or the SIGNALK_TOKEN environment variable.
include: default.yaml
vars:
  signalk_url: "ws://localhost:3000/signalk/v1/stream?subscribe=none"
  origin_lat: 63.46
  origin_lon: 10.37
nodes:
  signalk:
    plugin: org.pelorus.signalk.output
    rate_hz: 1   # only forwards the connection's log lines; messages are sent as they arrive
    params:
      url: "${signalk_url}"
      origin_lat_deg: ${origin_lat}
      origin_lon_deg: ${origin_lon}
connections:
  - {from: sim.nav, to: signalk.nav}
  - {from: tracker.tracks, to: signalk.tracks}
  - {from: colav.colav, to: signalk.colav}

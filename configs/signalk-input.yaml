# Own-ship navigation from a Signal K server instead of NMEA (plugins/signalk/README.md):
# records the NavState the rest of a graph would get. Wall clock: the server's data is live.
#   pelorus run configs/signalk-input.yaml --duration 10 \
#     --set vars.signalk_url=ws://boat.local:3000/signalk/v1/stream?subscribe=self
#   pelorus export out/signalk-input.mcap --topic /signalk_in/nav --format csv
# To drive a whole graph with it, replace sim.nav by signalk_in.nav in the connections.
schema: pelorus.graph/1
name: signalk-input
vars:
  signalk_url: "ws://localhost:3000/signalk/v1/stream?subscribe=self"
  origin_lat: 63.46
  origin_lon: 10.37
clock: {mode: wall}
record: out/signalk-input.mcap
nodes:
  signalk_in:
    plugin: org.pelorus.signalk.input
    rate_hz: 10
    params:
      url: "${signalk_url}"
      origin_lat_deg: ${origin_lat}
      origin_lon_deg: ${origin_lon}

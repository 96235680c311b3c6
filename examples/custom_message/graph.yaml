# The custom-message example: a simulated wave buoy publishes
# com.example.msg.SeaState, a second plugin summarises it as
# com.example.msg.SeaStateStats. Neither type is built into the host.
#   pelorus run graph.yaml --plugin-path build --duration 5 --record sea.mcap
#   pelorus export sea.mcap --topic /buoy/sea_state --format jsonl
schema: pelorus.graph/1
name: custom-message
clock: {mode: sim, seed: 1}
nodes:
  buoy: {plugin: com.example.wave_buoy, rate_hz: 2, params: {station: buoy-A}}
  stats: {plugin: com.example.wave_stats}
connections:
  - {from: buoy.sea_state, to: stats.sea_state}

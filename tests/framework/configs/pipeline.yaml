# A small graph of the test plugins: a periodic source, a triggered relay and a sink.
schema: pelorus.graph/1
name: framework-test-pipeline
vars:
  out: pipeline_sink.txt
clock: {mode: sim, duration_s: 10, seed: 7}
nodes:
  source:
    plugin: org.pelorus.test.counter
    rate_hz: 10
    params: {tracks: 3}
  relay:
    plugin: org.pelorus.test.relay
    trigger: in
    params: {add: 100}
  sink:
    plugin: org.pelorus.test.sink
    params: {out_file: "${out}"}
connections:
  - {from: source.out, to: relay.in}
  - {from: relay.out, to: sink.in}
  - {from: source.tracks, to: sink.tracks}

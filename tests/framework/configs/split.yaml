# The test pipeline placed in two processes, connected by the test spool transport.
schema: pelorus.graph/1
name: framework-test-split
vars:
  out: split_sink.txt
  spool: spool
  delay: false     # true: the single-process twin of the distributed run
clock: {mode: sim, duration_s: 10, seed: 7}
processes: [a, b]
transport:
  plugin: org.pelorus.test.spool_transport
  params: {dir: "${spool}"}
nodes:
  source:
    plugin: org.pelorus.test.counter
    process: a
    rate_hz: 10
    params: {tracks: 3}
  relay:
    plugin: org.pelorus.test.relay
    process: b
    trigger: in
    params: {add: 100}
  sink:
    plugin: org.pelorus.test.sink
    process: b
    params: {out_file: "${out}"}
connections:
  - {from: source.out, to: relay.in, delay: "${delay}", qos: {liveliness_s: 0.5}}
  - {from: relay.out, to: sink.in}
  - {from: source.tracks, to: sink.tracks, delay: "${delay}",
     qos: {reliability: reliable, history_depth: 0, liveliness_s: 0.5}}

# Same graph, one parameter changed: overlays swap plugins or values per vessel.
include: pipeline.yaml
nodes:
  relay: {params: {add: 1000}}

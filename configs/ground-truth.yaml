# The default graph with ground-truth obstacles instead of radar + IPDA.
include: default.yaml
vars: {perception: truth}

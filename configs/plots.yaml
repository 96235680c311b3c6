# The default graph with the fast plot-level radar model instead of spoke rendering.
include: default.yaml
vars: {perception: plots}

# The default graph with the Foxglove views written beside the raw channels (README,
# "Viewing a run in Foxglove"): open the recording in Foxglove with docs/foxglove/pelorus-layout.json.
include: default.yaml
record_views: true

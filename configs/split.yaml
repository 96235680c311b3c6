# The default graph split over two processes (or two computers), as on the
# paper's vessel where the tracker and SB-MPC ran on different machines:
#
#   process `control`: world simulator, LOS guidance, autopilot, obstacle manager, SB-MPC
#   process `radar`:   radar simulator, plot extraction, IPDA tracker
#
# Run both parts (any order; they wait for each other):
#   pelorus run configs/split.yaml --process control --record out/control.mcap &
#   pelorus run configs/split.yaml --process radar   --record out/radar.mcap
# Without --process the whole graph runs in one process, placement ignored.
#
# Connections between the parts travel over DDS (plugins/dds). On the
# simulated clock the parts run in lockstep and a run is deterministic; a
# cross-process connection then behaves like `delay: true` (delivered at the
# next tick). Give each run its own DDS domain with --set transport.domain_id=N
# when several split runs share a network.
include: default.yaml
name: default-split
processes:
  control: {description: "decision and vessel: drives the simulated clock"}
  radar: {description: "radar video to tracks"}
transport:
  plugin: org.pelorus.dds
  params: {domain_id: 0, transport: default}
nodes:
  radar_sim: {process: radar}
  plots: {process: radar}
  plot_sim: {process: radar}
  tracker: {process: radar}
connections:
  # Tracks (one scan per 2.8 s revolution): reliable, a deadline of two scans, and a
  # tracker whose liveliness lapses for 2 s counts as lost (the obstacle
  # manager then predicts its obstacles open loop; SB-MPC keeps commanding).
  - {from: tracker.tracks, to: obstacles.tracks,
     qos: {reliability: reliable, history_depth: 0, deadline_s: 6.0, liveliness_s: 2.0}}

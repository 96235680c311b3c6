# Open-loop replay of the decision part, the way a field test is analysed:
# the obstacle list, own-ship navigation and guidance recorded in a run are
# played into SB-MPC at their recorded times, and its commands are recorded
# again, so the same situation can be decided with other SB-MPC parameters:
#
#   pelorus run configs/replay-decision.yaml --set vars.recording=out/default.mcap \
#       --set colav.d_safe_m=300 --record out/replay.mcap
#   pelorus export out/replay.mcap --topic /colav/colav      # vs the same topic of the original
#
# The own ship does not react to the new commands (open loop); for a closed-loop
# re-run of a recorded run use `pelorus replay` (plugins/eval).
schema: pelorus.graph/1
name: replay-decision
vars:
  recording: !path ../out/default.mcap
  scenario: !path ../scenarios/paper/fig4_noncooperating_headon_crossing_port.yaml
  vessel: !path vessels/telemetron.yaml
clock: {mode: sim, seed: 1}
play:
  file: "${recording}"
  topics:
    - {topic: /obstacles/obstacles, to: colav.obstacles}
    - {topic: /sim/nav, to: colav.nav}
    - {topic: /guidance/guidance, to: colav.guidance}
nodes:
  colav:
    plugin: org.pelorus.sbmpc
    rate_hz: 0.2
    params: {scenario: "${scenario}", vessel: "${vessel}"}

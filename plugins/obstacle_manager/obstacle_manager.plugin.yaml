# Generated from the descriptors compiled into pelorus_obstacle_manager.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_obstacle_manager
plugins:
  - id: org.pelorus.obstacle_manager
    kind: obstacle-manager
    name: Obstacle manager (Kufoalor et al. 2019, Sec. III-E)
    vendor: Pelorus
    version: 0.1.0
    description: Keeps its own obstacle list keyed by track id, Kalman-smoothed, predicted open loop while lost, with the track-loss factor l_i = T_s / t_lost^q_l
    inputs:
      - {name: tracks, id: 1353810013, schema: pelorus.msg.Tracks/1, required: false, description: tracker output (confirmed + terminated tracks)}
      - {name: truth, id: 3598187358, schema: pelorus.msg.GroundTruth/1, required: false, description: simulator ground truth; every vessel but the own ship}
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: "own ship, only for max_range_m gating"}
    outputs:
      - {name: obstacles, id: 3190269333, schema: pelorus.msg.Obstacles/1, description: "managed obstacle list, sorted by (source, id)"}
    params:
      - name: t_min_track_s
        type: double
        default: 15
        min: 0
        max: 3600
        unit: s
        description: terminated tracks younger than this are dropped at once
      - name: t_lost_max_s
        type: double
        default: 60
        min: 0
        max: 3600
        unit: s
        description: lost obstacles are dropped after this long
      - name: sample_time_s
        type: double
        default: 5
        min: 0.01
        max: 600
        unit: s
        description: T_s of eq. (4)
      - name: q_l
        type: double
        default: 1
        min: 1
        max: 10
        description: exponent q_l of eq. (4)
      - name: max_position_sigma_m
        type: double
        default: 100
        min: 0.1
        max: 100000
        unit: m
        description: lost obstacles are dropped once their position sigma exceeds this
      - name: default_length_m
        type: double
        default: 10
        min: 0.1
        max: 1000
        unit: m
        description: L_i when the source has no length
      - name: default_width_m
        type: double
        default: 3
        min: 0.1
        max: 1000
        unit: m
        description: width default
      - name: use_source_length
        type: bool
        default: true
        description: take L_i from the track/truth length when positive
      - name: meas_sigma_pos_m
        type: double
        default: 10
        min: 0.01
        max: 10000
        unit: m
        description: KF measurement sigma, position (deliberately high)
      - name: meas_sigma_vel_mps
        type: double
        default: 0.5
        min: 0.001
        max: 100
        unit: m/s
        description: KF measurement sigma, velocity (deliberately high)
      - name: accel_sigma_mps2
        type: double
        default: 0.05
        min: 0.0001
        max: 10
        unit: m/s^2
        description: KF white-acceleration process noise
      - name: init_sigma_pos_m
        type: double
        default: 10
        min: 0.01
        max: 10000
        unit: m
        description: initial P
      - name: init_sigma_vel_mps
        type: double
        default: 1
        min: 0.001
        max: 100
        unit: m/s
        description: initial P
      - name: max_speed_mps
        type: double
        default: 40
        min: 0.1
        max: 1000
        unit: m/s
        description: faster measurements are rejected
      - name: jump_gate_m
        type: double
        default: 200
        min: 1
        max: 100000
        unit: m
        description: a larger position jump restarts the obstacle (id reused)
      - name: jump_gate_sigmas
        type: double
        default: 6
        min: 0.1
        max: 100
        description: ... or this many innovation sigmas, whichever is larger
      - name: max_range_m
        type: double
        default: 0
        min: 0
        max: 1000000
        unit: m
        description: ignore measurements farther from the own ship (0 = off)
      - name: scenario
        type: path
        default: ""
        description: "scenario file: tracks on its land polygons (graph frame) are ignored"
      - name: land_margin_m
        type: double
        default: 0
        min: 0
        max: 10000
        unit: m
        description: ignore tracks this close to land too (with `scenario`)
commands:
  []

# Generated from the descriptors compiled into pelorus_sim_world.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_sim_world
plugins:
  - id: org.pelorus.sim_world
    kind: simulator
    name: Simulated world
    vendor: Pelorus
    version: 0.1.0
    description: Own ship (3-DOF marine model) driven by actuator forces, other vessels per scenario behaviour, ocean current, seeded navigation noise; publishes nav and ground truth
    inputs:
      - {name: actuator, id: 211742486, schema: pelorus.msg.ActuatorCommand/1, required: false, description: forces on the own ship (held; zero until the first one)}
    outputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, description: own-ship navigation solution (noisy if nav_noise)}
      - {name: truth, id: 3598187358, schema: pelorus.msg.GroundTruth/1, description: "true state of every vessel, own ship id 0 first"}
    params:
      - name: scenario
        type: path
        required: true
        description: scenario file (pelorus.scenario/1 or colav-simulator YAML)
      - name: dt
        type: double
        default: 0.05
        min: 0.001
        max: 1
        unit: s
        description: integration substep, independent of rate_hz
      - name: nav_noise
        type: bool
        default: true
        description: add the scenario's environment.nav_noise to nav
      - name: own_vessel
        type: path
        default: ""
        description: vessel parameter file for the own ship; overrides the scenario's
      - name: default_own_vessel
        type: path
        default: ""
        description: vessel parameter file for the own ship of scenarios that name none (colav-simulator files); the scenario's own choice wins
      - name: vessel_dir
        type: path
        default: ""
        description: folder of vessel files for colav-simulator model names (configs/vessels)
      - name: summary_out
        type: path
        default: ""
        description: write the end-of-run summary as JSON here
      - name: stop_at_end
        type: bool
        default: true
        description: request_stop when the scenario duration is reached
      - name: perturb_seed
        type: int
        default: 0
        min: 0
        max: 2147483647
        description: "seed k > 0 varies the world within the bounds below (configs/default.yaml: ${seed}, the run seed); 0 = the nominal scenario"
      - name: perturb_geometry
        type: bool
        default: true
        description: "with perturb_seed > 0: vary the other vessels and the own start heading"
      - name: perturb_cross_track_m
        type: double
        default: 40
        min: 0
        max: 10000
        unit: m
        description: bound of each vessel's shift across its course
      - name: perturb_timing_s
        type: double
        default: 10
        min: 0
        max: 3600
        unit: s
        description: bound of the change of the time each vessel reaches its nominal CPA point
      - name: perturb_course_deg
        type: double
        default: 5
        min: 0
        max: 90
        unit: deg
        description: bound of the rotation of each vessel's plan about its nominal CPA point
      - name: perturb_speed_frac
        type: double
        default: 0.1
        min: 0
        max: 0.9
        description: bound of the relative change of each vessel's speeds
      - name: perturb_own_heading_deg
        type: double
        default: 5
        min: 0
        max: 180
        unit: deg
        description: bound of the own ship's start heading (and course) offset
      - name: model_mismatch_frac
        type: double
        default: 0
        min: 0
        max: 0.9
        description: "with perturb_seed > 0: bound of the relative change of the simulated own hull's mass/inertia, damping and thrust (realistic world: 0.15)"
      - name: current_max_mps
        type: double
        default: 0
        min: 0
        max: 10
        unit: m/s
        description: "with perturb_seed > 0: an added current of random direction and a strength uniform up to this (realistic world: 0.3)"
      - name: default_nav_noise
        type: bool
        default: false
        description: scenarios without environment.nav_noise get the paper's Seapath 330+ accuracy (0.1 m, 0.1 deg heading, 0.02 m/s, 0.05 deg/s, 0.2 deg course)
commands:
  []

# Generated from the descriptors compiled into pelorus_jipda.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_jipda
plugins:
  - id: org.pelorus.jipda
    kind: tracker
    name: JIPDA tracker
    vendor: Pelorus
    version: 1.0.0
    description: "Joint IPDA: exact joint association events over clusters of tracks sharing plots, existence per track as in IPDA; NCV motion, converted polar noise, single-point initiation, P_C/P_T track logic"
    inputs:
      - {name: plots, id: 3679976195, schema: pelorus.msg.RadarPlots/1, required: true, description: radar plots of one scan (trigger this node on it)}
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: own ship; used as antenna position if sensor_from_nav}
    outputs:
      - {name: tracks, id: 1353810013, schema: pelorus.msg.Tracks/1, description: "confirmed tracks, plus one TERMINATED entry per confirmed track that ended in this scan"}
      - {name: preliminary, id: 990649403, schema: pelorus.msg.Tracks/1, description: preliminary tracks (debug)}
    params:
      - name: process_noise
        type: double
        default: 0.0025
        min: 0
        max: 100
        unit: m^2/s^4
        description: "q of the NCV model (Table II: (0.05 m/s^2)^2); with motion_model imm the steady mode's q"
      - name: motion_model
        type: string
        default: ncv
        choices: [ncv, imm]
        description: "ncv: one NCV model with process_noise; imm: interacting multiple model of two NCV models, q = process_noise (steady) and imm_process_noise_high (manoeuvring), mixed every scan (one of ncv|imm)"
      - name: imm_process_noise_high
        type: double
        default: 0.5
        min: 0
        max: 100
        unit: m^2/s^4
        description: "with motion_model imm: q of the manoeuvring mode"
      - name: imm_switch_probability
        type: double
        default: 0.05
        min: 0
        max: 0.5
        description: "with motion_model imm: probability of changing mode per markov_interval_s (both ways)"
      - name: sigma_range_m
        type: double
        default: 20
        min: 0.01
        max: 1000
        unit: m
        description: "1-sigma range noise (Table II: 20 m)"
      - name: sigma_bearing_deg
        type: double
        default: 2.3
        min: 0.001
        max: 45
        unit: deg
        description: "1-sigma bearing noise (Table II: 2.3 deg)"
      - name: sigma_cartesian_m
        type: double
        default: 0
        min: 0
        max: 1000
        unit: m
        description: isotropic Cartesian noise added to the converted covariance (target extent)
      - name: use_plot_sigmas
        type: bool
        default: false
        description: use each plot's sigma_range/sigma_bearing instead of the two parameters above
      - name: detection_probability
        type: double
        default: 0.8
        min: 0.01
        max: 0.999
        description: P_D of a visible target
      - name: detection_probability_online
        type: bool
        default: false
        description: estimate P_D on line from the confirmed tracks (detection_probability is the prior)
      - name: detection_probability_time_constant_s
        type: double
        default: 300
        min: 1
        max: 1000000
        unit: s
        description: memory of the online P_D estimate (exponential forgetting)
      - name: detection_probability_prior_scans
        type: double
        default: 20
        min: 0
        max: 1000000
        description: weight of detection_probability at the start of the online estimate, in confirmed-track scans (forgotten like the data)
      - name: gate_probability
        type: double
        default: 0.99
        min: 0.5
        max: 0.999999
        description: P_G; gate threshold gamma = -2 ln(1 - P_G) (chi^2, 2 dof)
      - name: init_exclusion_probability
        type: double
        default: 0
        min: 0
        max: 0.999999
        description: "> 0: plots inside this gate (chi^2, 2 dof) of a confirmed track start no track (0 = off)"
      - name: clutter_model
        type: string
        default: parametric
        choices: [parametric, nonparametric]
        description: "parametric: clutter_density (and clutter map); nonparametric: m_k/V_k estimate per track (one of parametric|nonparametric)"
      - name: clutter_density
        type: double
        default: 1e-05
        min: 1e-12
        max: 1
        unit: 1/m^2
        description: lambda, false plots per m^2 per scan (floor when the clutter map is on)
      - name: clutter_window_area_m2
        type: double
        default: 0
        min: 0
        max: 1000000000
        unit: m^2
        description: "nonparametric clutter: count plots in the larger of the gate and a disc of this area around the prediction (0 = the gate alone)"
      - name: clutter_map
        type: bool
        default: false
        description: learn a spatial clutter density from plots not explained by confirmed tracks
      - name: clutter_map_cell_m
        type: double
        default: 10
        min: 1
        max: 1000
        unit: m
        description: clutter map cell size (density read as a 3x3-cell average)
      - name: clutter_map_time_constant_s
        type: double
        default: 60
        min: 1
        max: 1000000
        unit: s
        description: memory of the clutter map (exponential forgetting)
      - name: clutter_map_geometry
        type: string
        default: ned
        choices: [ned, polar]
        description: "ned: square cells fixed in the graph frame; polar: range x bearing cells around the plot's antenna (sea clutter) (one of ned|polar)"
      - name: clutter_map_prior_density
        type: double
        default: 0
        min: 0
        max: 1
        unit: 1/m^2
        description: "polar map: density assumed where the map has no data yet, forgotten with tau (0 = clutter_density)"
      - name: clutter_map_range_cell_m
        type: double
        default: 50
        min: 1
        max: 100000
        unit: m
        description: range size of a polar clutter-map cell
      - name: clutter_map_bearing_cell_deg
        type: double
        default: 10
        min: 0.1
        max: 90
        unit: deg
        description: bearing size of a polar clutter-map cell (rounded to divide 360)
      - name: survival_probability
        type: double
        default: 0.99
        min: 0.5
        max: 1
        description: P_S over markov_interval_s; P_S(dt) = P_S^(dt / markov_interval_s)
      - name: markov_interval_s
        type: double
        default: 2.8
        min: 0.01
        max: 1000
        unit: s
        description: reference interval of survival/visibility probabilities (Table II T_r)
      - name: visibility_model
        type: bool
        default: false
        description: "IPDA Markov chain two: existing targets may be invisible (occlusion)"
      - name: visibility_loss_probability
        type: double
        default: 0.1
        min: 0
        max: 1
        description: visible -> invisible per markov_interval_s
      - name: visibility_recovery_probability
        type: double
        default: 0.1
        min: 0
        max: 1
        description: invisible -> visible per markov_interval_s
      - name: initial_existence
        type: double
        default: 0.2
        min: 1e-06
        max: 0.99
        description: existence probability of a new preliminary track
      - name: birth_density
        type: double
        default: 0
        min: 0
        max: 1
        unit: 1/m^2
        description: "if > 0: r0 = P_D b / (lambda + P_D b) with the local clutter density"
      - name: max_speed_mps
        type: double
        default: 15
        min: 0.1
        max: 100
        unit: m/s
        description: v_max of the initiation velocity prior, sigma_v^2 = v_max^2 / 3
      - name: confirm_threshold
        type: double
        default: 0.95
        min: 0.5
        max: 0.999999
        description: "P_C (Table II: 0.95)"
      - name: terminate_threshold
        type: double
        default: 0.1
        min: 1e-06
        max: 0.5
        description: "P_T (Table II: 0.1)"
      - name: max_coast_s
        type: double
        default: 0
        min: 0
        max: 1000000
        unit: s
        description: terminate a track without a likely plot for this long (0 = off)
      - name: termination_grace_scans
        type: int
        default: 0
        min: 0
        max: 10
        description: a preliminary track is exempt from the P_T test for its first N scans (lets a small initial_existence survive the weak first update of a single-point track)
      - name: reinit_window_s
        type: double
        default: 0
        min: 0
        max: 1000000
        unit: s
        description: "a confirmed track deleted by P_T or coasting is kept predicted this long; a new track confirmed inside its gate takes its ID (0 = off: every track a new ID)"
      - name: reinit_existence
        type: double
        default: 0
        min: 0
        max: 0.99
        description: "with reinit_window_s: initial existence of a track started inside a lost track's gate (0 = initial_existence; the larger of the two is used)"
      - name: merge_threshold
        type: double
        default: 7.78
        min: 0
        max: 1000
        description: merge two tracks if their state difference has Mahalanobis^2 below this (4 dof, 0 = off)
      - name: merge_max_distance_m
        type: double
        default: 30
        min: 0
        max: 100000
        unit: m
        description: and their positions are closer than this
      - name: merge_distance_m
        type: double
        default: 10
        min: 0
        max: 100000
        unit: m
        description: also merge two tracks closer than this whose velocities differ by less than merge_speed_diff_mps (covariances of long-lived tracks get too small for the test above)
      - name: merge_speed_diff_mps
        type: double
        default: 1.5
        min: 0
        max: 100
        unit: m/s
        description: velocity difference limit of that Euclidean merge rule (0 = rule off)
      - name: grid_cell_m
        type: double
        default: 50
        min: 1
        max: 1000000
        unit: m
        description: cell size of the spatial index used for gating
      - name: max_tracks
        type: int
        default: 5000
        min: 1
        max: 1000000
        description: cap on live tracks; unused plots beyond it start no track (logged)
      - name: sensor_from_nav
        type: bool
        default: false
        description: replace each plot's antenna position by the latest NavState position
      - name: max_logged_rejections
        type: int
        default: 20
        min: 0
        max: 1000000
        description: rejection messages logged per scan before they are only counted
      - name: max_cluster_tracks
        type: int
        default: 8
        min: 1
        max: 64
        description: "tracks a cluster may have for exact joint enumeration (more: parallel IPDA update)"
      - name: max_joint_events
        type: int
        default: 20000
        min: 1
        max: 10000000
        description: "feasible joint association events a cluster may have (more: parallel IPDA update)"
commands:
  []

# Generated from the descriptors compiled into pelorus_sbmpc.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_sbmpc
plugins:
  - id: org.pelorus.sbmpc
    kind: collision-avoidance
    name: SB-MPC collision avoidance (Kufoalor et al. 2019, Sec. III)
    vendor: Pelorus
    version: 0.1.0
    description: "Scenario-based MPC: 13 course offsets x 3 speed factors over 300 s, obstacle uncertainty branches, COLREGs, transitional, effort and grounding costs"
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: true, description: own ship}
      - {name: obstacles, id: 3190269333, schema: pelorus.msg.Obstacles/1, required: true, description: obstacle manager output}
      - {name: guidance, id: 2009492183, schema: pelorus.msg.GuidanceReference/1, required: false, description: "chi_d, u_d and the active leg (optional)"}
    outputs:
      - {name: colav, id: 828095794, schema: pelorus.msg.ColavCommand/1, description: "PEL_COLAV_OFFSETS: chi_m, u_m"}
      - {name: diagnostics, id: 3917517815, schema: pelorus.msg.ColavDiagnostics/1, description: "cost of every behaviour, per obstacle"}
    params:
      - name: scenario
        type: path
        default: ""
        description: "scenario file: own-ship waypoints (LOS prediction) and land/no-go polygons"
      - name: vessel
        type: path
        default: ""
        description: "vessel parameter file; default: the scenario's own ship, else Telemetron"
      - name: sample_time_s
        type: double
        default: 5
        min: 0.1
        max: 60
        unit: s
        description: T_s
      - name: horizon_s
        type: double
        default: 300
        min: 1
        max: 3600
        unit: s
        description: T
      - name: own_dt_s
        type: double
        default: 2.5
        min: 0.01
        max: 60
        unit: s
        description: own-ship integration step
      - name: own_steady_state
        type: bool
        default: true
        description: "own-ship prediction: advance analytically once converged (README bound)"
      - name: own_quasi_steady
        type: bool
        default: true
        description: "LOS own-ship prediction: cross-track convergence advanced kinematically once the fast states follow the command (README bound)"
      - name: course_offsets_deg
        type: double[]
        default: [-90, -75, -60, -45, -30, -15, 0, 15, 30, 45, 60, 75, 90]
        min: -180
        max: 180
        unit: deg
        description: chi_m grid, positive = starboard
      - name: speed_factors
        type: double[]
        default: [1, 0.5, 0]
        min: 0
        max: 2
        description: u_m grid
      - name: d_init_m
        type: double
        default: 1852
        min: 1
        max: 100000
        unit: m
        description: activation range
      - name: d_init_hysteresis_m
        type: double
        default: 185.2
        min: 0
        max: 100000
        unit: m
        description: deactivate beyond d_init + this
      - name: d_close_m
        type: double
        default: 1000
        min: 1
        max: 100000
        unit: m
        description: COLREGs/transitional range
      - name: d_safe_m
        type: double
        default: 185.2
        min: 1
        max: 100000
        unit: m
        description: safety distance (+ L_i/2)
      - name: k_coll
        type: double
        default: 5
        min: 0
        max: 1000000
        description: K_coll
      - name: p
        type: double
        default: 1
        min: 0
        max: 10
        description: time exponent of the risk
      - name: q
        type: double
        default: 4
        min: 0
        max: 20
        description: distance exponent of the risk
      - name: risk_time_floor_s
        type: double
        default: 5
        min: 0.01
        max: 600
        unit: s
        description: t floor
      - name: kappa
        type: double
        default: 3
        min: 0
        max: 1000000
        description: COLREGs weight
      - name: kappa_tc
        type: double
        default: 100
        min: 0
        max: 1000000
        description: transitional weight
      - name: phi_ah_deg
        type: double
        default: 68.5
        min: 0.1
        max: 179.9
        unit: deg
        description: ahead sector
      - name: phi_ot_deg
        type: double
        default: 68.5
        min: 0.1
        max: 179.9
        unit: deg
        description: overtaking angle
      - name: phi_ho_deg
        type: double
        default: 22.5
        min: 0.1
        max: 179.9
        unit: deg
        description: head-on angle
      - name: phi_cr_deg
        type: double
        default: 68.5
        min: 0.1
        max: 179.9
        unit: deg
        description: crossing angle
      - name: abaft_beam_deg
        type: double
        default: 112.5
        min: 0.1
        max: 179.9
        unit: deg
        description: Rule 13 sector
      - name: stand_on_range_m
        type: double
        default: 1000
        min: 0
        max: 100000
        unit: m
        description: stand-on (Rule 17) extension while farther than this (0 = off)
      - name: stand_on_collision_weight
        type: double
        default: 0
        min: 0
        max: 1
        description: collision-cost weight of a give-way obstacle while standing on
      - name: kappa_so
        type: double
        default: 3
        min: 0
        max: 1000000
        description: cost of manoeuvring while standing on
      - name: stand_on_tcpa_s
        type: double
        default: 90
        min: 0
        max: 3600
        unit: s
        description: "Rule 17(a)(ii): stand-on ends when CPA < d_safe, range <= stand_on_range_m and time to CPA <= this"
      - name: stand_on_time_to_dsafe
        type: bool
        default: true
        description: "Rule 17(a)(ii) / action point: time until the range falls below d_safe (false: time to CPA)"
      - name: give_way_action_tcpa_s
        type: double
        default: 300
        min: 0
        max: 3600
        unit: s
        description: "action point for a head-on / crossing-from-starboard vessel: time limit instead of stand_on_tcpa_s (Rule 16)"
      - name: successor_gate_m
        type: double
        default: 200
        min: 0
        max: 10000
        unit: m
        description: a new track this close to a lost/gone one continues its encounter (role, commitment, single-vessel filter); 0 = off
      - name: return_direct
        type: bool
        default: true
        description: after every vessel of a manoeuvre is passed, return to (0, 1) in one step when that is clear and costs nothing
      - name: stand_on_no_port
        type: bool
        default: true
        description: "Rule 17(c): no port alteration for a stand-on-role vessel on the port side"
      - name: overtaken_doubt_band
        type: bool
        default: false
        description: "Rule 13(c) doubt band also for a faster vessel abaft our beam (it then overtakes us); false: it is crossing"
      - name: doubt_overtaking_starboard
        type: bool
        default: true
        description: "Rule 13(c) doubt band toward a vessel on our starboard side: give way to starboard as in a crossing (Rules 15, 8(b)) instead of the overtaking side"
      - name: passed_on_path
        type: bool
        default: true
        description: a vessel is passed only when keeping to the path stays clear of d_safe_i (not while we are only turned away from it)
      - name: course_change_first
        type: bool
        default: true
        description: "give-way: replace speed-only / small / port actions by an available readily apparent course change"
      - name: course_change_no_role
        type: bool
        default: true
        description: course_change_first also for a vessel without a role that makes keeping course costly (to starboard), unless standing on
      - name: course_change_slow
        type: bool
        default: true
        description: "course_change_first: before a speed-only action, try the readily apparent course change with the speed reduced to >= 0.5"
      - name: switch_margin
        type: double
        default: 0.5
        min: 0
        max: 1000000
        description: "hysteresis: keep the previous manoeuvre unless another is cheaper by more"
      - name: commit
        type: bool
        default: true
        description: hold a chosen manoeuvre until the situation changes
      - name: emergency
        type: bool
        default: true
        description: "inside d_safe with the range closing: hard starboard and/or stop"
      - name: action_required
        type: bool
        default: true
        description: "inside the Rule 17 action point of a vessel not stood on: choose a plan that passes it at d_safe if one exists"
      - name: best_aid
        type: bool
        default: true
        description: "Rule 17(b): at an action point that no plan passes at d_safe, take the plan with the largest CPA"
      - name: best_aid_margin_m
        type: double
        default: 10
        min: 0
        max: 10000
        unit: m
        description: keep the cost-best plan when its CPA is within this of the largest
      - name: gate_obstacles_at_d_init
        type: bool
        default: true
        description: consider an obstacle only once it has been inside d_init
      - name: k_p
        type: double
        default: 10.5
        min: 0
        max: 1000000
        description: K_P
      - name: k_dp
        type: double
        default: 0.5
        min: 0
        max: 1000000
        description: K_DP
      - name: k_chi_sb
        type: double
        default: 1.5
        min: 0
        max: 1000000
        description: K_CHI starboard
      - name: k_chi_p
        type: double
        default: 10.5
        min: 0
        max: 1000000
        description: K_CHI port
      - name: k_dchi_sb
        type: double
        default: 0.5
        min: 0
        max: 1000000
        description: K_DCHI to starboard
      - name: k_dchi_p
        type: double
        default: 0.9
        min: 0
        max: 1000000
        description: K_DCHI to port
      - name: k_apparent
        type: double
        default: 1
        min: 0
        max: 1000000
        description: extra cost of a first alteration smaller than min_apparent_offset
      - name: min_apparent_offset_deg
        type: double
        default: 30
        min: 0
        max: 90
        unit: deg
        description: smallest readily apparent first alteration (Rule 8)
      - name: k_ground
        type: double
        default: 1000
        min: 0
        max: 1000000000
        description: grounding weight G
      - name: d_ground_m
        type: double
        default: 100
        min: 0.1
        max: 100000
        unit: m
        description: land safety distance
      - name: q_ground
        type: double
        default: 4
        min: 0
        max: 20
        description: grounding distance exponent
      - name: branches
        type: int
        default: 9
        min: 1
        max: 9
        description: "obstacle branches: 9 (U x Psi) or 1"
      - name: u_br1_mps
        type: double
        default: 1
        min: 0
        max: 20
        unit: m/s
        description: slower branch offset
      - name: u_br2_mps
        type: double
        default: 0.1
        min: 0
        max: 20
        unit: m/s
        description: faster branch offset
      - name: chi_br1_deg
        type: double
        default: 1
        min: 0
        max: 89
        unit: deg
        description: port branch offset
      - name: chi_br2_deg
        type: double
        default: 5
        min: 0
        max: 89
        unit: deg
        description: starboard branch offset
      - name: sigma_u_max_mps
        type: double
        default: 2
        min: 0
        max: 20
        unit: m/s
        description: sigma_u limit
      - name: sigma_chi_max_deg
        type: double
        default: 17.7616916490555
        min: 0
        max: 89
        unit: deg
        description: sigma_chi limit
      - name: min_age_s
        type: double
        default: 15
        min: 0
        max: 3600
        unit: s
        description: obstacles with younger source tracks are ignored (false-track guard)
      - name: threads
        type: int
        default: 1
        min: 1
        max: 64
        description: behaviours in parallel (bit-identical)
      - name: los_lookahead_m
        type: double
        default: 145
        min: 1
        max: 100000
        unit: m
        description: LOS lookahead in the prediction
      - name: los_acceptance_radius_m
        type: double
        default: 20
        min: 0
        max: 100000
        unit: m
        description: waypoint switching radius
      - name: stale_timeout_s
        type: double
        default: 10
        min: 0.1
        max: 3600
        unit: s
        description: nav/obstacles older than this count as missing
      - name: fallback_hold_s
        type: double
        default: 10
        min: 0
        max: 3600
        unit: s
        description: hold the last command this long before commanding stop
      - name: report_compute_time
        type: bool
        default: false
        description: "fill diagnostics.compute_time_s with the wall time of each decision (off by default: it would make simulated recordings differ run to run)"
commands:
  []

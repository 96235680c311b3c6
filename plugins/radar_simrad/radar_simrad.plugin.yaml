# Generated from the descriptors compiled into pelorus_radar_simrad.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_radar_simrad
plugins:
  - id: org.pelorus.radar_simrad.driver
    kind: hardware-driver
    name: Navico BR24/3G/4G/HALO radar driver
    vendor: Pelorus
    version: 0.1.0
    description: Joins the radar's multicast groups (per radar type and A/B channel, or from the 01B2 locator beacon), decodes spokes and reports, sends keep-alive and configured controls. Poll it with rate_hz >= 50.
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: own ship heading/COG/SOG for send_halo_nav}
    outputs:
      - {name: spokes, id: 449114324, schema: pelorus.msg.RadarSpokes/1, description: one message per received spoke frame (32 spokes)}
      - {name: status, id: 3125508079, schema: pelorus.msg.RadarStatus/1, description: "power, range, gain, ... from the reports; 1 Hz"}
    params:
      - name: interface
        type: string
        default: ""
        description: "NIC to use: IPv4 address or name (e.g. eth0, lo); '' = any"
      - name: radar_type
        type: string
        default: 4G
        description: BR24, 3G, 4G or HALO (selects the default groups; a HALO needs discover or data_group/report_group/command_group)
      - name: channel
        type: string
        default: A
        description: A or B (4G / HALO dual range)
      - name: discover
        type: bool
        default: false
        description: query the locator (01 B1) and take groups from the 01B2 beacon
      - name: header_variant
        type: string
        default: auto
        description: "spoke header layout: auto, br24 or 4g"
      - name: data_group
        type: string
        default: ""
        description: override spoke group ip:port
      - name: report_group
        type: string
        default: ""
        description: override report group ip:port
      - name: command_group
        type: string
        default: ""
        description: override command group ip:port
      - name: transmit
        type: bool
        default: false
        description: switch the radar to transmit on activate (standby on deactivate)
      - name: keep_alive
        type: bool
        default: true
        description: send the 1 s keep-alive (A0 C1 ...) while active
      - name: keep_alive_period_s
        type: double
        default: 1
        min: 0.1
        max: 10
        unit: s
        description: keep-alive period
      - name: range_m
        type: double
        default: 0
        min: 0
        max: 72704
        unit: m
        description: range to command on activate; 0 = leave
      - name: gain
        type: int
        default: -2
        min: -2
        max: 100
        description: gain % on activate; -1 = auto, -2 = leave
      - name: sea
        type: int
        default: -2
        min: -2
        max: 100
        description: sea clutter % on activate; -1 = auto, -2 = leave
      - name: rain
        type: int
        default: -1
        min: -1
        max: 100
        description: rain clutter % on activate; -1 = leave
      - name: interference_rejection
        type: int
        default: -1
        min: -1
        max: 3
        description: 0..3 on activate; -1 = leave
      - name: halo_mode
        type: string
        default: ""
        description: "HALO mode on activate: custom, harbour, offshore, weather, bird; '' = leave"
      - name: doppler
        type: string
        default: ""
        description: "HALO Doppler on activate: off, both, approaching; '' = leave"
      - name: doppler_speed_mps
        type: double
        default: -1
        min: -1
        max: 15.94
        unit: m/s
        description: HALO Doppler speed threshold on activate; -1 = leave
      - name: scan_speed
        type: int
        default: -1
        min: -1
        max: 1
        description: "HALO scan speed on activate: 0 normal, 1 fast; -1 = leave"
      - name: no_transmit_sectors
        type: string
        default: ""
        description: HALO no-transmit sectors on activate, 'start:end,...' in deg from the bow (up to 4); 'none' switches all off; '' = leave
      - name: send_halo_nav
        type: bool
        default: false
        description: "HALO without a Navico MFD: send the heading (every 100 ms) and navigation (every 250 ms) packets to 239.238.55.73:7527 from the `nav` input, which the radar needs for Doppler"
      - name: max_datagrams_per_step
        type: int
        default: 4000
        min: 1
        max: 1000000
        description: receive budget per step
      - name: wall_clock_stamps
        type: bool
        default: false
        description: stamp spokes with the wall clock instead of the graph clock
  - id: org.pelorus.radar_simrad.pcap_replay
    kind: hardware-driver
    name: Navico radar pcap replay
    vendor: Pelorus
    version: 0.1.0
    description: Reads a .pcap/.pcapng(.gz) of a BR24/3G/4G/HALO radar and publishes its spokes and status at the recorded pace times `speed` (graph time). Requests a stop at the end.
    inputs:
      []
    outputs:
      - {name: spokes, id: 449114324, schema: pelorus.msg.RadarSpokes/1, description: one message per spoke frame}
      - {name: status, id: 3125508079, schema: pelorus.msg.RadarStatus/1, description: "from the recorded reports, on change"}
      - {name: spokes_b, id: 981383113, schema: pelorus.msg.RadarSpokes/1, description: channel B frames when channel is 'split'}
    params:
      - name: file
        type: path
        required: true
        description: capture to play
      - name: speed
        type: double
        default: 1
        min: 0.001
        max: 1000000
        description: playback speed; 1 = as recorded
      - name: channel
        type: string
        default: any
        choices: [A, B, any, split]
        description: "A, B, any (both on `spokes`) or split (A on `spokes`, B on `spokes_b`: dual range as two streams)"
      - name: header_variant
        type: string
        default: auto
        description: "spoke header layout: auto, br24 or 4g"
      - name: data_group_a
        type: string
        default: ""
        description: extra spoke group ip:port of channel A ('' = none)
      - name: report_group_a
        type: string
        default: ""
        description: extra report group ip:port of channel A
      - name: data_group_b
        type: string
        default: ""
        description: extra spoke group ip:port of channel B
      - name: report_group_b
        type: string
        default: ""
        description: extra report group ip:port of channel B
      - name: loop
        type: bool
        default: false
        description: start over at the end instead of stopping
      - name: stop_at_end
        type: bool
        default: true
        description: request_stop when the capture is exhausted
  - id: org.pelorus.radar_simrad.plot_extractor
    kind: sensor-processing
    name: Radar plot extraction
    vendor: Pelorus
    version: 0.1.0
    description: "CFAR/threshold detection, main-bang and land masking, connected components across spokes, centroid plots with the paper's polar noise converted to NED. Publishes once per revolution (trigger: spokes)."
    inputs:
      - {name: spokes, id: 449114324, schema: pelorus.msg.RadarSpokes/1, required: true, description: radar video}
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: own-ship pose at each spoke's time (else origin)}
    outputs:
      - {name: plots, id: 3679976195, schema: pelorus.msg.RadarPlots/1, description: plots of the last complete revolution}
      - {name: guard, id: 735142254, schema: pelorus.msg.RadarPlots/1, description: "guard-zone alarm: the plots inside guard zones, each scan while any is inside"}
    params:
      - name: detector
        type: string
        default: ca_cfar
        choices: [ca_cfar, os_cfar, threshold]
        description: ca_cfar, os_cfar or threshold
      - name: threshold_level
        type: int
        default: 8
        min: 1
        max: 15
        description: 4-bit level a cell must reach (also CFAR floor)
      - name: cfar_guard_m
        type: double
        default: 60
        min: 0
        max: 5000
        unit: m
        description: guard window each side
      - name: cfar_train_m
        type: double
        default: 200
        min: 1
        max: 10000
        unit: m
        description: training window each side
      - name: cfar_offset_levels
        type: double
        default: 5
        min: 0
        max: 15
        description: log-CFAR margin over the noise estimate
      - name: os_rank
        type: double
        default: 0.75
        min: 0
        max: 1
        description: OS-CFAR quantile
      - name: min_range_m
        type: double
        default: 40
        min: 0
        max: 5000
        unit: m
        description: main-bang blanking
      - name: min_cells
        type: int
        default: 3
        min: 1
        max: 1000000
        description: smallest blob
      - name: max_extent_range_m
        type: double
        default: 500
        min: 1
        max: 1000000
        unit: m
        description: longest blob along the beam
      - name: sigma_range_m
        type: double
        default: 20
        min: 0.1
        max: 1000
        unit: m
        description: plot range noise (paper 20 m)
      - name: sigma_bearing_deg
        type: double
        default: 2.3
        min: 0.01
        max: 45
        unit: deg
        description: plot bearing noise (paper 2.3)
      - name: cov_floor_m2
        type: double
        default: 0
        min: 0
        max: 1000000
        unit: m^2
        description: added to the converted covariance diagonal
      - name: use_radar_heading
        type: bool
        default: false
        description: bearing from the spoke's heading field when valid (else nav heading + angle)
      - name: scenario
        type: path
        default: ""
        description: "scenario file: its land areas are masked"
      - name: land
        type: yaml
        description: "extra land polygons to mask: [[[n, e], ...], ...]"
      - name: land_margin_m
        type: double
        default: 30
        min: 0
        max: 10000
        unit: m
        description: mask this close to land too
      - name: land_margin_deg
        type: double
        default: 3
        min: 0
        max: 30
        unit: deg
        description: mask this far in bearing from land too (beam smear)
      - name: scan_period_s
        type: double
        default: 2.8
        min: 0.1
        max: 60
        unit: s
        description: nominal revolution time (for the message)
      - name: doppler_split
        type: bool
        default: false
        description: "HALO Doppler: never join Doppler-marked and unmarked cells into one plot"
      - name: doppler_keep
        type: string
        default: all
        choices: [all, moving, static]
        description: "HALO Doppler: all, moving (drop static plots) or static (drop moving)"
      - name: doppler_min_fraction
        type: double
        default: 0.3
        min: 0
        max: 1
        description: share of a plot's cells that must be Doppler-marked for a moving class
      - name: guard_zones
        type: yaml
        description: "alarm sectors: [{name, range_m: [min, max], bearing_deg: [from, to], bearing: relative|true, acquire: bool}, ...]"
      - name: exclusion_zones
        type: yaml
        description: "plots dropped inside: sectors as guard_zones, or {rect_ned: [n0, n1, e0, e1]} / {rect_ship: [x0, x1, y0, y1]} (m)"
  - id: org.pelorus.radar_simrad.plot_simulator
    kind: simulator
    name: Plot-level radar model
    vendor: Pelorus
    version: 0.1.0
    description: "Once per scan period: each other vessel within range is detected with P_D and measured with polar noise; Poisson clutter uniform over the covered annulus. Plots carry the converted NED covariance. Step at >= 1/period_s."
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: own ship; else the truth's own ship}
      - {name: truth, id: 3598187358, schema: pelorus.msg.GroundTruth/1, required: true, description: vessels}
    outputs:
      - {name: plots, id: 3679976195, schema: pelorus.msg.RadarPlots/1, description: one message per scan}
    params:
      - name: period_s
        type: double
        default: 2.8
        min: 0.1
        max: 60
        unit: s
        description: scan period (paper T_r = 2.8 s)
      - name: p_d
        type: double
        default: 0.9
        min: 0
        max: 1
        description: detection probability
      - name: sigma_range_m
        type: double
        default: 20
        min: 0
        max: 1000
        unit: m
        description: range noise (paper 20 m)
      - name: sigma_bearing_deg
        type: double
        default: 2.3
        min: 0
        max: 45
        unit: deg
        description: bearing noise (paper 2.3)
      - name: clutter_per_km2
        type: double
        default: 0.01
        min: 0
        max: 100
        unit: 1/km^2
        description: false plots per km^2 per scan
      - name: min_range_m
        type: double
        default: 50
        min: 0
        max: 10000
        unit: m
        description: blind zone
      - name: max_range_m
        type: double
        default: 22224
        min: 10
        max: 200000
        unit: m
        description: range limit (12 NM)
      - name: cov_floor_m2
        type: double
        default: 0
        min: 0
        max: 1000000
        unit: m^2
        description: added to the converted covariance diagonal
      - name: noise_scale
        type: double
        default: 1
        min: 0
        max: 100
        description: true measurement noise = noise_scale x sigma (plots still report sigma)
      - name: track_loss
        type: string
        default: ""
        description: "track loss: no returns of target ID (GroundTruth id, 0 = all) for DURATION_S from START_S (sim time): 'ID:START_S:DURATION_S[,...]'"
      - name: false_plots_per_scan
        type: double
        default: 0
        min: 0
        max: 1000
        description: mean new spurious earth-fixed echoes per scan (Poisson); 0 = off
      - name: false_plot_scans
        type: int
        default: 1
        min: 1
        max: 10000
        description: scans each spurious echo persists at its position (> 1 can form false tracks)
      - name: false_plot_min_range_m
        type: double
        default: 200
        min: 0
        max: 200000
        unit: m
        description: spurious echoes lie beyond this range from the own ship
      - name: false_plot_max_range_m
        type: double
        default: 0
        min: 0
        max: 200000
        unit: m
        description: ... and within this range (0 = the radar's range)
  - id: org.pelorus.radar_simrad.simulator
    kind: simulator
    name: Simrad Broadband 4G spoke-level simulator
    vendor: Pelorus
    version: 0.1.0
    description: Renders ground truth (extended vessels), land, sea clutter and noise into real 4G spoke frames, published as RadarSpokes and optionally sent as UDP multicast (loopback) to a driver. Step at >= 10 Hz; frames are emitted when due.
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: own ship (antenna) pose; else the truth's own ship}
      - {name: truth, id: 3598187358, schema: pelorus.msg.GroundTruth/1, required: true, description: vessels to render}
    outputs:
      - {name: spokes, id: 449114324, schema: pelorus.msg.RadarSpokes/1, description: one message per 32-spoke frame}
    params:
      - name: range_m
        type: double
        default: 22224
        min: 50
        max: 72704
        unit: m
        description: range setting (nearest 4G code)
      - name: period_s
        type: double
        default: 2.8
        min: 0.5
        max: 10
        unit: s
        description: revolution time (paper Table II)
      - name: rpm
        type: double
        default: 0
        min: 0
        max: 120
        description: if > 0, overrides period_s = 60/rpm
      - name: sea_state
        type: double
        default: 2
        min: 0
        max: 9
        description: Douglas sea state; 0 = no clutter
      - name: k_distributed
        type: bool
        default: true
        description: "K-distributed clutter (false: Rayleigh)"
      - name: auto_sea
        type: bool
        default: true
        description: radar's automatic sea-clutter gain control (STC-like)
      - name: p_d
        type: double
        default: 0.95
        min: 0
        max: 1
        description: probability a target shows in a revolution
      - name: beamwidth_deg
        type: double
        default: 5.2
        min: 0.5
        max: 30
        unit: deg
        description: horizontal -3 dB beam width
      - name: range_jitter_m
        type: double
        default: 0
        min: 0
        max: 1000
        unit: m
        description: "per target and revolution range offset sigma (paper noise: 20)"
      - name: bearing_jitter_deg
        type: double
        default: 0
        min: 0
        max: 45
        unit: deg
        description: "per target and revolution bearing offset sigma (paper noise: 2.3)"
      - name: target_snr_db
        type: double
        default: 75
        min: 0
        max: 150
        unit: dB
        description: SNR of 20 m^2 at 1 km
      - name: land_snr_db
        type: double
        default: 60
        min: 0
        max: 150
        unit: dB
        description: land SNR at 1 km
      - name: scenario
        type: path
        default: ""
        description: "scenario file: its land areas are rendered"
      - name: land
        type: yaml
        description: "extra land polygons: [[[n, e], [n, e], ...], ...] (m, NED)"
      - name: send_heading
        type: bool
        default: true
        description: fill the spoke heading field (true heading)
      - name: publish
        type: bool
        default: true
        description: publish spokes in-process
      - name: send_udp
        type: bool
        default: false
        description: also send the frames (and 1 Hz reports) as UDP multicast
      - name: udp_interface
        type: string
        default: 127.0.0.1
        description: interface for send_udp
      - name: udp_data_group
        type: string
        default: 236.6.7.8:6678
        description: spoke group for send_udp
      - name: udp_report_group
        type: string
        default: 236.6.7.9:6679
        description: report group for send_udp
      - name: noise_table_size
        type: int
        default: 1048576
        min: 0
        max: 67108864
        description: receiver noise of signal-free cells copied from a table of this many i.i.d. levels at a random offset per spoke (fast); 0 = one draw per cell
      - name: false_plot_rcs_m2
        type: double
        default: 20
        min: 0.1
        max: 100000
        unit: m^2
        description: radar cross-section of each spurious echo (a point scatterer)
      - name: radar_type
        type: string
        default: 4G
        choices: [4G, HALO]
        description: "4G, or HALO: HALO spoke frames (header, range form) with Doppler marks"
      - name: doppler
        type: string
        default: both
        choices: [off, both, approaching]
        description: "HALO only: off, both (approaching 15 / receding 14) or approaching"
      - name: doppler_speed_mps
        type: double
        default: 0.5
        min: 0
        max: 15.94
        unit: m/s
        description: "HALO only: radial speed over ground above which echoes are marked"
      - name: track_loss
        type: string
        default: ""
        description: "track loss: no returns of target ID (GroundTruth id, 0 = all) for DURATION_S from START_S (sim time): 'ID:START_S:DURATION_S[,...]'"
      - name: false_plots_per_scan
        type: double
        default: 0
        min: 0
        max: 1000
        description: mean new spurious earth-fixed echoes per scan (Poisson); 0 = off
      - name: false_plot_scans
        type: int
        default: 1
        min: 1
        max: 10000
        description: scans each spurious echo persists at its position (> 1 can form false tracks)
      - name: false_plot_min_range_m
        type: double
        default: 200
        min: 0
        max: 200000
        unit: m
        description: spurious echoes lie beyond this range from the own ship
      - name: false_plot_max_range_m
        type: double
        default: 0
        min: 0
        max: 200000
        unit: m
        description: ... and within this range (0 = the radar's range)
commands:
  - {name: radar-info, summary: describe a Navico radar capture (.pcap/.pcap.gz) as JSON}

# Generated from the descriptors compiled into pelorus_nmea.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_nmea
plugins:
  - id: org.pelorus.nmea.ais_fusion
    kind: sensor-processing
    name: AIS / radar track fusion
    vendor: Pelorus
    version: 0.1.0
    description: "On each Tracks message: predicts the latest AIS reports to the tracks' time, associates them with radar tracks (chi-square position gate + velocity gate, greedy nearest first), fills length_m from AIS dimensions and appends unassociated AIS targets as confirmed tracks (id 0x4149530000000000 + MMSI). Output feeds the obstacle manager like any tracker."
    inputs:
      - {name: tracks, id: 1353810013, schema: pelorus.msg.Tracks/1, required: false, description: "radar tracker output (optional: AIS-only without it)"}
      - {name: ais, id: 842156164, schema: pelorus.msg.AisTargets/1, required: true, description: AIS target table}
    outputs:
      - {name: tracks, id: 1353810013, schema: pelorus.msg.Tracks/1, description: radar tracks with length_m + AIS-only tracks}
    params:
      - name: gate_chi2
        type: double
        default: 13.8
        min: 0.1
        max: 1000
        description: position gate on the Mahalanobis distance^2 (2 dof)
      - name: ais_sigma_m
        type: double
        default: 10
        min: 0.1
        max: 1000
        unit: m
        description: AIS position standard deviation
      - name: velocity_gate_mps
        type: double
        default: 3
        min: 0.01
        max: 100
        unit: m/s
        description: max velocity difference
      - name: max_ais_age_s
        type: double
        default: 60
        min: 0.1
        max: 3600
        unit: s
        description: ignore older AIS reports
      - name: max_prediction_s
        type: double
        default: 30
        min: 0
        max: 3600
        unit: s
        description: cap of the latency prediction
      - name: ais_velocity_sigma_mps
        type: double
        default: 0.5
        min: 0.01
        max: 100
        unit: m/s
        description: velocity sigma of AIS-only tracks
      - name: add_ais_only
        type: bool
        default: true
        description: publish unassociated AIS targets as tracks (without a tracks input, give the node a rate_hz and it publishes AIS-only tracks at that rate)
  - id: org.pelorus.nmea.input
    kind: hardware-driver
    name: NMEA 0183 / AIS input
    vendor: Pelorus
    version: 0.1.0
    description: Receives NMEA 0183 (GGA, RMC, VTG, HDT, THS, ROT, HDG/HDM) and AIS (!AIVDM) over UDP, TCP, serial, a log file or a pcap capture; publishes own-ship NavState in the NED frame of the origin and the AIS target table. Run it periodically (rate_hz).
    inputs:
      []
    outputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, description: "own ship, NED of (origin_lat_deg, origin_lon_deg)"}
      - {name: ais, id: 842156164, schema: pelorus.msg.AisTargets/1, description: "AIS targets with a position, ordered by MMSI"}
    params:
      - name: origin_lat_deg
        type: double
        required: true
        min: -90
        max: 90
        unit: deg
        description: graph origin latitude (WGS-84)
      - name: origin_lon_deg
        type: double
        required: true
        min: -180
        max: 180
        unit: deg
        description: graph origin longitude (WGS-84)
      - name: source
        type: string
        default: udp
        choices: [udp, tcp, serial, file, pcap]
        description: udp | tcp | serial | file | pcap
      - name: host
        type: string
        default: 0.0.0.0
        description: "udp: local bind address; tcp: server to connect to"
      - name: port
        type: int
        default: 10110
        min: 0
        max: 65535
        description: "udp: local port; tcp: server port; pcap: UDP destination port (0 = any)"
      - name: multicast_group
        type: string
        default: ""
        description: "udp: join this IPv4 multicast group"
      - name: interface
        type: string
        default: ""
        description: "udp multicast: local interface address (empty = any)"
      - name: device
        type: string
        default: ""
        description: "serial: device path, e.g. /dev/ttyUSB0"
      - name: baud
        type: int
        default: 4800
        min: 4800
        max: 115200
        description: "serial: 4800 (NMEA) or 38400 (AIS) ..."
      - name: path
        type: path
        default: ""
        description: "file or pcap: the recording to replay"
      - name: tcp_init
        type: string
        default: ""
        description: "tcp: text sent after connecting, e.g. ?WATCH={\"enable\":true,\"nmea\":true} for gpsd"
      - name: reconnect_s
        type: double
        default: 2
        min: 0.1
        max: 3600
        unit: s
        description: "tcp: retry interval"
      - name: replay
        type: string
        default: timestamps
        choices: [timestamps, rate, all]
        description: "file/pcap pacing: timestamps (recorded time x speed), rate (lines_per_s), all (as fast as possible)"
      - name: speed
        type: double
        default: 1
        min: 0.001
        max: 1000000
        description: replay speed factor for replay=timestamps
      - name: lines_per_s
        type: double
        default: 10
        min: 0.001
        max: 10000000
        unit: 1/s
        description: replay=rate line rate
      - name: loop
        type: bool
        default: false
        description: "file/pcap: start over at the end"
      - name: stop_at_end
        type: bool
        default: true
        description: "file/pcap: ask the host to stop after the last line"
      - name: require_checksum
        type: bool
        default: true
        description: reject sentences without *hh
      - name: use_magnetic_heading
        type: bool
        default: false
        description: use HDG/HDM (+variation) when no HDT/THS heading is fresh
      - name: magnetic_variation_deg
        type: double
        default: 0
        min: -180
        max: 180
        unit: deg
        description: variation (east +) when neither HDG nor RMC gives one
      - name: nav_max_age_s
        type: double
        default: 5
        min: 0.01
        max: 3600
        unit: s
        description: a nav component older than this loses its valid bit
      - name: ais_max_age_s
        type: double
        default: 360
        min: 1
        max: 86400
        unit: s
        description: drop AIS targets not heard for this
      - name: ais_fix_time_from_second
        type: bool
        default: false
        description: "wall clock only: date AIS positions by their UTC-second field instead of the arrival time"
      - name: log_rejections
        type: int
        default: 20
        min: 0
        max: 1000000
        description: log the first N rejected lines at warn level (all are counted)
  - id: org.pelorus.nmea.output
    kind: hardware-driver
    name: NMEA 0183 ARPA output
    vendor: Pelorus
    version: 0.1.0
    description: Sends TTM and TLL for every confirmed track (and a final TTM/TLL with status L when a track ends) plus OSD for the own ship, on each Tracks message, to UDP and/or a file. Target numbers 1..99 are assigned per track id and reused only after a track ends.
    inputs:
      - {name: tracks, id: 1353810013, schema: pelorus.msg.Tracks/1, required: true, description: tracker output (NED of the origin)}
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: "own ship; without it, distances/bearings are from the origin and CPA assumes a stationary own ship"}
    outputs:
      []
    params:
      - name: origin_lat_deg
        type: double
        required: true
        min: -90
        max: 90
        unit: deg
        description: graph origin latitude (WGS-84)
      - name: origin_lon_deg
        type: double
        required: true
        min: -180
        max: 180
        unit: deg
        description: graph origin longitude (WGS-84)
      - name: udp_host
        type: string
        default: ""
        description: destination address (unicast, broadcast or multicast); empty = no UDP
      - name: udp_port
        type: int
        default: 10110
        min: 1
        max: 65535
        description: destination port
      - name: multicast_ttl
        type: int
        default: 1
        min: 0
        max: 255
        description: TTL for multicast destinations
      - name: file
        type: path
        default: ""
        description: append sentences to this file (empty = none)
      - name: talker
        type: string
        default: RA
        description: two-letter talker of the sentences
      - name: send_ttm
        type: bool
        default: true
        description: send TTM
      - name: send_tll
        type: bool
        default: true
        description: send TLL
      - name: send_osd
        type: bool
        default: true
        description: send OSD (needs nav)
      - name: include_preliminary
        type: bool
        default: false
        description: also send preliminary tracks (status Q)
      - name: min_existence
        type: double
        default: 0
        min: 0
        max: 1
        description: skip tracks below this existence
      - name: utc_time
        type: bool
        default: true
        description: fill the UTC field from the graph clock's time of day (meaningful with the wall clock)
commands:
  - {name: nmea-decode, summary: decode NMEA 0183 / AIS lines to JSON (gpsd field names)}

# Generated from the descriptors compiled into pelorus_signalk.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_signalk
plugins:
  - id: org.pelorus.signalk.input
    kind: hardware-driver
    name: Signal K navigation input
    vendor: Pelorus
    version: 0.1.0
    description: Subscribes to the own vessel on a Signal K server's WebSocket stream and publishes NavState (navigation.position, courseOverGroundTrue, speedOverGround, headingTrue, rateOfTurn) in the NED frame of the origin, like org.pelorus.nmea.input. Run it periodically (rate_hz); publishes when something new arrived.
    inputs:
      []
    outputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, description: "own ship, NED of (origin_lat_deg, origin_lon_deg)"}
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
      - name: url
        type: string
        default: ws://localhost:3000/signalk/v1/stream?subscribe=self
        description: the server's WebSocket stream, ws://HOST:PORT/signalk/v1/stream[?query]
      - name: token
        type: string
        default: ""
        description: "access token, sent as 'Authorization: Bearer <token>' (empty: token_env, then none)"
      - name: token_env
        type: string
        default: SIGNALK_TOKEN
        description: environment variable read for the token when 'token' is empty
      - name: queue_max
        type: int
        default: 1000
        min: 1
        max: 1000000
        description: bounded queue (messages); when full the oldest is dropped and counted
      - name: reconnect_min_s
        type: double
        default: 0.5
        min: 0.01
        max: 3600
        unit: s
        description: first retry delay (doubles)
      - name: reconnect_max_s
        type: double
        default: 30
        min: 0.01
        max: 3600
        unit: s
        description: longest retry delay
      - name: connect_timeout_s
        type: double
        default: 5
        min: 0.1
        max: 600
        unit: s
        description: TCP connect + upgrade timeout
      - name: nav_max_age_s
        type: double
        default: 5
        min: 0.01
        max: 3600
        unit: s
        description: a nav component older than this loses its valid bit
      - name: log_rejections
        type: int
        default: 20
        min: 0
        max: 1000000
        description: log the first N malformed messages / rejected values (all are counted)
  - id: org.pelorus.signalk.output
    kind: hardware-driver
    name: Signal K output
    vendor: Pelorus
    version: 0.1.0
    description: "Sends Signal K delta messages over the WebSocket stream API on every input message: own ship (vessels.self navigation.*), every radar track as a vessel vessels.urn:mrn:signalk:uuid:... (position, COG/SOG, CPA/TCPA, pelorus.track.*), AIS targets in their MMSI contexts and SB-MPC status (vessels.self pelorus.colav.*). Never blocks the graph: a bounded queue (drop-oldest, counted) and reconnects with backoff."
    inputs:
      - {name: nav, id: 395242994, schema: pelorus.msg.NavState/1, required: false, description: own ship (NED of the origin)}
      - {name: tracks, id: 1353810013, schema: pelorus.msg.Tracks/1, required: false, description: tracker output (NED of the origin)}
      - {name: ais, id: 842156164, schema: pelorus.msg.AisTargets/1, required: false, description: AIS targets (WGS-84)}
      - {name: colav, id: 828095794, schema: pelorus.msg.ColavCommand/1, required: false, description: SB-MPC command}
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
      - name: url
        type: string
        default: ws://localhost:3000/signalk/v1/stream?subscribe=none
        description: the server's WebSocket stream, ws://HOST:PORT/signalk/v1/stream[?query]
      - name: token
        type: string
        default: ""
        description: "access token, sent as 'Authorization: Bearer <token>' (empty: token_env, then none)"
      - name: token_env
        type: string
        default: SIGNALK_TOKEN
        description: environment variable read for the token when 'token' is empty
      - name: queue_max
        type: int
        default: 1000
        min: 1
        max: 1000000
        description: bounded queue (messages); when full the oldest is dropped and counted
      - name: reconnect_min_s
        type: double
        default: 0.5
        min: 0.01
        max: 3600
        unit: s
        description: first retry delay (doubles)
      - name: reconnect_max_s
        type: double
        default: 30
        min: 0.01
        max: 3600
        unit: s
        description: longest retry delay
      - name: connect_timeout_s
        type: double
        default: 5
        min: 0.1
        max: 600
        unit: s
        description: TCP connect + upgrade timeout
      - name: source_label
        type: string
        default: pelorus
        description: the updates' $source (letters, digits, '-', '_', '.')
      - name: target_namespace
        type: string
        default: pelorus
        description: "hashed into the track uuids: give each system writing to one server its own"
      - name: send_own_ship
        type: bool
        default: true
        description: send the nav input as vessels.self
      - name: include_preliminary
        type: bool
        default: false
        description: also send preliminary (not confirmed) tracks
      - name: min_existence
        type: double
        default: 0
        min: 0
        max: 1
        description: skip tracks below this existence
      - name: flush_s
        type: double
        default: 2
        min: 0
        max: 60
        unit: s
        description: at the end of the run, wait up to this long for the queue to drain
commands:
  []

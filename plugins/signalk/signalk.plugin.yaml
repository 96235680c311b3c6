# pelorus_signalk.so — mirrors the compiled descriptors (src/*_node.cpp); `pelorus plugins --json`
# prints the authoritative version.
library: pelorus_signalk
plugins:
  - id: org.pelorus.signalk.output
    kind: hardware_driver
    version: 0.1.0
    description: own ship, radar tracks, AIS targets, SB-MPC status -> Signal K deltas over the WebSocket stream API
    inputs:
      - {name: nav, schema: pelorus.msg.NavState/1, required: false, description: "own ship -> vessels.self"}
      - {name: tracks, schema: pelorus.msg.Tracks/1, required: false, description: "each track -> vessels.urn:mrn:signalk:uuid:..."}
      - {name: ais, schema: pelorus.msg.AisTargets/1, required: false, description: "each target -> vessels.urn:mrn:imo:mmsi:..."}
      - {name: colav, schema: pelorus.msg.ColavCommand/1, required: false, description: "-> vessels.self pelorus.colav.*"}
    params:
      origin_lat_deg: {type: double, required: true, unit: deg, range: [-90, 90]}
      origin_lon_deg: {type: double, required: true, unit: deg, range: [-180, 180]}
      url: {type: string, default: "ws://localhost:3000/signalk/v1/stream?subscribe=none"}
      token: {type: string, default: "", description: "access token (Authorization: Bearer); empty: token_env"}
      token_env: {type: string, default: SIGNALK_TOKEN, description: "environment variable with the token"}
      queue_max: {type: int, default: 1000, range: [1, 1000000], description: "bounded send queue, drop-oldest"}
      reconnect_min_s: {type: double, default: 0.5, unit: s, range: [0.01, 3600]}
      reconnect_max_s: {type: double, default: 30.0, unit: s, range: [0.01, 3600]}
      connect_timeout_s: {type: double, default: 5.0, unit: s, range: [0.1, 600]}
      source_label: {type: string, default: pelorus, description: "the updates' $source"}
      target_namespace: {type: string, default: pelorus, description: "hashed into the track uuids"}
      send_own_ship: {type: bool, default: true}
      include_preliminary: {type: bool, default: false}
      min_existence: {type: double, default: 0.0, range: [0, 1]}
      flush_s: {type: double, default: 2.0, unit: s, range: [0, 60], description: "drain time at the end of the run"}
  - id: org.pelorus.signalk.input
    kind: hardware_driver
    version: 0.1.0
    description: own-ship navigation from a Signal K server -> NavState (an alternative to org.pelorus.nmea.input). Run with rate_hz.
    outputs:
      - {name: nav, schema: pelorus.msg.NavState/1, description: own ship in NED of the origin}
    params:
      origin_lat_deg: {type: double, required: true, unit: deg, range: [-90, 90]}
      origin_lon_deg: {type: double, required: true, unit: deg, range: [-180, 180]}
      url: {type: string, default: "ws://localhost:3000/signalk/v1/stream?subscribe=self"}
      token: {type: string, default: ""}
      token_env: {type: string, default: SIGNALK_TOKEN}
      queue_max: {type: int, default: 1000, range: [1, 1000000], description: "bounded receive queue, drop-oldest"}
      reconnect_min_s: {type: double, default: 0.5, unit: s, range: [0.01, 3600]}
      reconnect_max_s: {type: double, default: 30.0, unit: s, range: [0.01, 3600]}
      connect_timeout_s: {type: double, default: 5.0, unit: s, range: [0.1, 600]}
      nav_max_age_s: {type: double, default: 5.0, unit: s, range: [0.01, 3600]}
      log_rejections: {type: int, default: 20, range: [0, 1000000]}

# pelorus_nmea.so — mirrors the compiled descriptors (src/*_node.cpp); `pelorus plugins --json`
# prints the authoritative version.
library: pelorus_nmea
commands:
  - name: nmea-decode
    summary: decode NMEA 0183 / AIS lines (or a pcap's UDP payloads) to JSON, gpsd field names
plugins:
  - id: org.pelorus.nmea.input
    kind: hardware_driver
    version: 0.1.0
    description: NMEA 0183 + AIS receiver (UDP/TCP/serial/file/pcap) -> NavState and AisTargets. Run with rate_hz.
    outputs:
      - {name: nav, schema: pelorus.msg.NavState/1, description: own ship in NED of the origin}
      - {name: ais, schema: pelorus.msg.AisTargets/1, description: targets with a position, by MMSI}
    params:
      origin_lat_deg: {type: double, required: true, unit: deg, range: [-90, 90]}
      origin_lon_deg: {type: double, required: true, unit: deg, range: [-180, 180]}
      source: {type: string, default: udp, description: udp | tcp | serial | file | pcap}
      host: {type: string, default: 0.0.0.0, description: "udp: bind address; tcp: server"}
      port: {type: int, default: 10110, range: [0, 65535], description: "udp/tcp port; pcap: UDP destination port filter (0 = any)"}
      multicast_group: {type: string, default: "", description: join this IPv4 multicast group}
      interface: {type: string, default: "", description: local interface address for multicast}
      device: {type: string, default: "", description: serial device}
      baud: {type: int, default: 4800, range: [4800, 115200]}
      path: {type: path, default: "", description: file/pcap to replay}
      tcp_init: {type: string, default: "", description: "sent after TCP connect (gpsd: ?WATCH={\"enable\":true,\"nmea\":true})"}
      reconnect_s: {type: double, default: 2.0, unit: s, range: [0.1, 3600]}
      replay: {type: string, default: timestamps, description: timestamps | rate | all}
      speed: {type: double, default: 1.0, range: [0.001, 1e6]}
      lines_per_s: {type: double, default: 10.0, unit: 1/s, range: [0.001, 1e7]}
      loop: {type: bool, default: false}
      stop_at_end: {type: bool, default: true}
      require_checksum: {type: bool, default: true}
      use_magnetic_heading: {type: bool, default: false}
      magnetic_variation_deg: {type: double, default: 0.0, unit: deg, range: [-180, 180]}
      nav_max_age_s: {type: double, default: 5.0, unit: s, range: [0.01, 3600]}
      ais_max_age_s: {type: double, default: 360.0, unit: s, range: [1, 86400]}
      ais_fix_time_from_second: {type: bool, default: false, description: "wall clock only: AIS fix time from the message's UTC second"}
      log_rejections: {type: int, default: 20, range: [0, 1000000]}
  - id: org.pelorus.nmea.output
    kind: hardware_driver
    version: 0.1.0
    description: Tracks (+ nav) -> TTM, TLL, OSD over UDP and/or to a file, on each Tracks message.
    inputs:
      - {name: tracks, schema: pelorus.msg.Tracks/1, required: true}
      - {name: nav, schema: pelorus.msg.NavState/1, required: false}
    params:
      origin_lat_deg: {type: double, required: true, unit: deg, range: [-90, 90]}
      origin_lon_deg: {type: double, required: true, unit: deg, range: [-180, 180]}
      udp_host: {type: string, default: "", description: destination (unicast/broadcast/multicast)}
      udp_port: {type: int, default: 10110, range: [1, 65535]}
      multicast_ttl: {type: int, default: 1, range: [0, 255]}
      file: {type: path, default: "", description: append sentences here}
      talker: {type: string, default: RA}
      send_ttm: {type: bool, default: true}
      send_tll: {type: bool, default: true}
      send_osd: {type: bool, default: true}
      include_preliminary: {type: bool, default: false}
      min_existence: {type: double, default: 0.0, range: [0, 1]}
      utc_time: {type: bool, default: true}
  - id: org.pelorus.nmea.ais_fusion
    kind: sensor_processing
    version: 0.1.0
    description: radar tracks + AIS -> tracks with length_m from AIS, plus AIS-only targets.
    inputs:
      - {name: tracks, schema: pelorus.msg.Tracks/1, required: false}
      - {name: ais, schema: pelorus.msg.AisTargets/1, required: true}
    outputs:
      - {name: tracks, schema: pelorus.msg.Tracks/1}
    params:
      gate_chi2: {type: double, default: 13.8, range: [0.1, 1000]}
      ais_sigma_m: {type: double, default: 10.0, unit: m, range: [0.1, 1000]}
      velocity_gate_mps: {type: double, default: 3.0, unit: m/s, range: [0.01, 100]}
      max_ais_age_s: {type: double, default: 60.0, unit: s, range: [0.1, 3600]}
      max_prediction_s: {type: double, default: 30.0, unit: s, range: [0, 3600]}
      ais_velocity_sigma_mps: {type: double, default: 0.5, unit: m/s, range: [0.01, 100]}
      add_ais_only: {type: bool, default: true}

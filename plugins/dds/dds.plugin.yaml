# Human-readable mirror of the compiled descriptor (src/dds_plugin.cpp).
id: org.pelorus.dds
kind: transport
name: DDS transport (eProsima Fast DDS)
version: 0.1.0
library: pelorus_dds.so
inputs: []
outputs: []
extensions: [pelorus.ext.transport/1]
params:
  domain_id: {type: int, default: 0, range: [0, 232], description: "DDS domain id; participants of other domains never meet"}
  transport: {type: string, default: "default", description: "udp (UDPv4 only) | shm (shared memory only, one host) | default (Fast DDS builtins: shared memory + UDPv4)"}
  peers: {type: string, default: "", description: "comma-separated IPv4 unicast discovery peers, e.g. \"10.0.0.1,10.0.0.2\"; empty = multicast discovery only"}
  interface: {type: string, default: "", description: "IPv4 address of the only interface to use; empty = all"}
  participant_name: {type: string, default: "", description: "DDS participant name; empty = pelorus-<node name>"}
  participant_lease_s: {type: double, default: 10.0, unit: s, range: [1, 3600], description: "a remote participant not heard of for this long is dropped; it announces itself every lease/10"}
scheduling: "none (the host calls the transport table)"

# Generated from the descriptors compiled into pelorus_dds.so by `pelorus plugins --manifest`
# (scripts/manifests.sh); do not edit: change the plugin's descriptor and regenerate.
# CTest's manifest check fails when this file and the library disagree.
library: pelorus_dds
plugins:
  - id: org.pelorus.dds
    kind: transport
    name: DDS transport (eProsima Fast DDS)
    vendor: Pelorus
    version: 0.1.0
    description: Carries connections between processes of one graph over DDS topics (Fast DDS).
    inputs:
      []
    outputs:
      []
    params:
      - name: domain_id
        type: int
        default: 0
        min: 0
        max: 232
        description: DDS domain id; participants of other domains never meet
      - name: transport
        type: string
        default: default
        choices: [udp, shm, default]
        description: "udp (UDPv4 only), shm (shared memory only, one host), default (Fast DDS builtins: shared memory and UDPv4)"
      - name: peers
        type: string
        default: ""
        description: comma-separated IPv4 unicast discovery peers, e.g. "10.0.0.1,10.0.0.2"; empty = multicast discovery only
      - name: interface
        type: string
        default: ""
        description: IPv4 address of the only interface to use; empty = all
      - name: participant_name
        type: string
        default: ""
        description: DDS participant name; empty = pelorus-<node name>
      - name: participant_lease_s
        type: double
        default: 10
        min: 1
        max: 3600
        unit: s
        description: a remote participant not heard of for this long is dropped (its endpoints unmatch); it announces itself every lease/10
commands:
  []

// org.pelorus.dds: the Fast DDS transport as a Pelorus plugin. The node has
// no ports; the host reaches it through extension(PEL_EXT_TRANSPORT).
#include <cstring>
#include <pelorus/sdk/plugin.hpp>

#include "dds_transport.hpp"

namespace pelorus::dds {
namespace {

// The parameters as the graph gives them; Config is what the transport takes.
struct Params {
  int64_t domain_id = 0;
  TransportKind transport = TransportKind::Default;
  std::string peers;
  std::string interface;
  std::string participant_name;
  double participant_lease_s = 10.0;
};

class DdsNode : public Node {
 public:
  static PluginSpec spec() {
    return PluginSpec("org.pelorus.dds", PEL_KIND_TRANSPORT)
        .name("DDS transport (eProsima Fast DDS)")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Carries connections between processes of one graph over DDS topics (Fast DDS).")
        .param("domain_id", &Params::domain_id, 0, 232, "",
               "DDS domain id; participants of other domains never meet")
        .choice("transport", &Params::transport,
                {{"udp", TransportKind::Udp},
                 {"shm", TransportKind::Shm},
                 {"default", TransportKind::Default}},
                "udp (UDPv4 only), shm (shared memory only, one host), default (Fast DDS "
                "builtins: shared memory and UDPv4)")
        .param("peers", &Params::peers,
               "comma-separated IPv4 unicast discovery peers, e.g. \"10.0.0.1,10.0.0.2\"; "
               "empty = multicast discovery only")
        .param("interface", &Params::interface,
               "IPv4 address of the only interface to use; empty = all")
        .param("participant_name", &Params::participant_name,
               "DDS participant name; empty = pelorus-<node name>")
        .param("participant_lease_s", &Params::participant_lease_s, 1.0, 3600.0, "s",
               "a remote participant not heard of for this long is dropped (its "
               "endpoints unmatch); it announces itself every lease/10");
  }

  explicit DdsNode(const pel_host_t* host)
      : Node(host),
        transport_(Config{}, [this](pel_log_level_t l, const std::string& m) { log(l, m); }) {}

  void configure() override {
    const Params p = params<Params>();
    Config c;
    if (p.domain_id < 0 || p.domain_id > 232)
      throw ConfigError("parameter 'domain_id': " + std::to_string(p.domain_id) +
                        " is outside 0..232 (the range DDS maps to UDP ports)");
    c.domain_id = static_cast<int>(p.domain_id);
    c.transport = p.transport;
    c.peers = parse_peers(p.peers);
    c.interface = p.interface;
    check_interface(c.interface);
    if (c.transport == TransportKind::Shm && (!c.peers.empty() || !c.interface.empty()))
      throw ConfigError(
          "parameters 'peers' and 'interface' apply to UDP; transport 'shm' does not use them");
    c.participant_name = p.participant_name;
    if (c.participant_name.empty()) c.participant_name = "pelorus-" + node_name();
    c.participant_lease_s = p.participant_lease_s;
    if (!(c.participant_lease_s >= 1.0 && c.participant_lease_s <= 3600.0))
      throw ConfigError("parameter 'participant_lease_s' must be within 1..3600 s");
    transport_.set_config(std::move(c));
  }
  void activate() override { transport_.start(); }
  void deactivate() override { transport_.stop(); }
  const void* extension(const char* id) noexcept override {
    if (id && std::strcmp(id, PEL_EXT_TRANSPORT) == 0) return transport_.table();
    return nullptr;
  }

 private:
  Transport transport_;
};

PEL_REGISTER_NODE(DdsNode);

}  // namespace
}  // namespace pelorus::dds

PEL_PLUGIN_LIBRARY();

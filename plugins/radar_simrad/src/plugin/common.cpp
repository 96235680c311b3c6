#include "common.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#ifdef PELORUS_RADAR_HAVE_SCENARIO
#include <pelorus/scenario/loader.hpp>
#endif

namespace pelorus::radar_simrad {

void SpokesBuilder::add(const Spoke& s, int64_t stamp_ns, DopplerMode doppler,
                        uint16_t doppler_speed_cms) {
  pel_radar_spoke_t o{};
  sample_bits = s.sample_bits;
  if (doppler != DopplerMode::kOff && s.sample_bits == 4) {
    o.flags |= kSpokeFlagDoppler | speed_bits(doppler_speed_cms);
    if (doppler == DopplerMode::kApproaching) o.flags |= kSpokeFlagDopplerApproachingOnly;
  }
  o.stamp_ns = stamp_ns;
  o.angle_index = s.spoke_index();
  o.angle_rad = o.angle_index * 2 * std::numbers::pi / kSpokesPerRev;
  if (s.heading_valid) {
    o.flags |= PEL_SPOKE_HEADING_VALID;
    o.bearing_rad = s.bearing_index() * 2 * std::numbers::pi / kSpokesPerRev;
  } else {
    o.bearing_rad = o.angle_rad;
  }
  o.range_m = s.range_m;
  o.sample_offset = uint32_t(samples_.size());
  o.sample_count = kSamplesPerSpoke;
  samples_.resize(samples_.size() + kSamplesPerSpoke);
  unpack_spoke(s, samples_.data() + o.sample_offset, 17);
  spokes_.push_back(o);
}

pel_radar_spokes_t SpokesBuilder::message(int64_t stamp_ns, RadarType type,
                                          uint32_t revolution) const {
  auto m = make_message<pel_radar_spokes_t>(stamp_ns);
  m.radar_type = uint32_t(type);
  m.spokes_per_revolution = kSpokesPerRev;
  m.sample_bits = sample_bits;
  m.revolution = revolution;
  m.spokes = make_span(spokes_);
  m.samples = make_span(samples_);
  return m;
}

pel_radar_plots_t plots_message(int64_t stamp_ns, uint32_t scan, double period_s,
                                double max_range_m, const std::vector<Plot>& plots,
                                std::vector<pel_radar_plot_t>& storage) {
  storage.clear();
  for (const Plot& p : plots) {
    pel_radar_plot_t o{};
    o.stamp_ns = p.stamp_ns;
    o.range_m = p.range_m;
    o.bearing_rad = p.bearing_rad;
    o.sigma_range_m = p.sigma_range_m;
    o.sigma_bearing_rad = p.sigma_bearing_rad;
    o.north_m = p.north_m;
    o.east_m = p.east_m;
    std::memcpy(o.cov_ne, p.cov_ne, sizeof o.cov_ne);
    o.sensor_north_m = p.sensor_north_m;
    o.sensor_east_m = p.sensor_east_m;
    o.extent_range_m = p.extent_range_m;
    o.extent_cross_m = p.extent_cross_m;
    o.amplitude = p.amplitude;
    o.cells = p.cells;
    o.flags = p.flags;
    storage.push_back(o);
  }
  auto m = make_message<pel_radar_plots_t>(stamp_ns);
  m.scan = scan;
  m.scan_period_s = period_s;
  m.max_range_m = max_range_m;
  m.plots = make_span(storage);
  return m;
}

// ---- navigation history -------------------------------------------------------------------

void NavHistory::add(const pel_nav_state_t& n) {
  if (!(n.valid & PEL_NAV_VALID_POSITION)) return;
  if (!std::isfinite(n.north_m) || !std::isfinite(n.east_m) || !std::isfinite(n.heading_rad))
    return;
  Entry e{n.header.stamp_ns, n.north_m, n.east_m, n.heading_rad, 0, 0, 0};
  if ((n.valid & PEL_NAV_VALID_VELOCITY) && std::isfinite(n.speed_mps) &&
      std::isfinite(n.course_rad)) {
    e.vn = n.speed_mps * std::cos(n.course_rad);
    e.ve = n.speed_mps * std::sin(n.course_rad);
  }
  if (std::isfinite(n.yaw_rate_radps)) e.r = n.yaw_rate_radps;
  while (!h_.empty() && h_.back().t >= e.t) h_.pop_back();  // time went backwards: keep newest
  h_.push_back(e);
  // 60 s is more than a revolution plus any realistic spoke latency.
  while (h_.size() > 2 && h_.back().t - h_.front().t > 60'000'000'000) h_.pop_front();
}

bool NavHistory::pose_at(int64_t t, Pose& out) const {
  if (h_.empty()) return false;
  auto it =
      std::lower_bound(h_.begin(), h_.end(), t, [](const Entry& e, int64_t v) { return e.t < v; });
  if (it != h_.end() && it != h_.begin() && it->t != t) {
    const Entry &b = *it, &a = *(it - 1);
    const double f = double(t - a.t) / double(b.t - a.t);
    out.north_m = a.n + f * (b.n - a.n);
    out.east_m = a.e + f * (b.e - a.e);
    out.heading_rad = wrap_pi(a.psi + f * wrap_pi(b.psi - a.psi));
    return true;
  }
  const Entry& e = (it == h_.end()) ? h_.back() : *it;
  const double dt = std::clamp(double(t - e.t) * 1e-9, -max_extrapolation_s_, max_extrapolation_s_);
  out.north_m = e.n + e.vn * dt;
  out.east_m = e.e + e.ve * dt;
  out.heading_rad = wrap_pi(e.psi + e.r * dt);
  return true;
}

OwnMotion NavHistory::motion_at(int64_t t) const {
  OwnMotion m;
  m.stamp_ns = t;
  pose_at(t, m.pose);
  const Entry& e = h_.back();
  m.v_north_mps = e.vn;
  m.v_east_mps = e.ve;
  m.yaw_rate_radps = e.r;
  return m;
}

// ---- parameters ---------------------------------------------------------------------------

Endpoint parse_endpoint(const std::string& text, const std::string& param) {
  const auto colon = text.rfind(':');
  in_addr a{};
  if (colon == std::string::npos || inet_pton(AF_INET, text.substr(0, colon).c_str(), &a) != 1)
    throw ConfigError("parameter '" + param + "': '" + text + "' is not IPv4:port");
  char* end = nullptr;
  const long port = std::strtol(text.c_str() + colon + 1, &end, 10);
  if (!end || *end != 0 || port <= 0 || port > 65535)
    throw ConfigError("parameter '" + param + "': bad port in '" + text + "'");
  return Endpoint{ntohl(a.s_addr), uint16_t(port)};
}

HeaderVariant parse_variant(const std::string& t, const std::string& param) {
  if (t == "auto" || t.empty()) return HeaderVariant::kAuto;
  if (t == "br24" || t == "BR24") return HeaderVariant::kBR24;
  if (t == "4g" || t == "4G" || t == "gen3" || t == "halo") return HeaderVariant::kGen3Plus;
  throw ConfigError("parameter '" + param + "': '" + t + "' is not one of auto, br24, 4g");
}

std::vector<Polygon> load_land(const std::string& scenario, const std::string& land_yaml) {
  std::vector<Polygon> out;
  if (!scenario.empty()) {
#ifdef PELORUS_RADAR_HAVE_SCENARIO
    try {
      auto sc = pelorus::scenario::load_scenario(scenario);
      for (const auto& a : sc.areas) {
        if (a.type != pelorus::scenario::AreaType::kLand) continue;
        Polygon p;
        for (const auto& v : a.vertices) p.pts.push_back({v.north_m, v.east_m});
        p.update_bounds();
        out.push_back(std::move(p));
      }
    } catch (const std::exception& e) {
      throw ConfigError("parameter 'scenario': " + std::string(e.what()));
    }
#else
    throw ConfigError("parameter 'scenario': built without libs/scenario");
#endif
  }
  if (!land_yaml.empty()) {
    try {
      YAML::Node n = YAML::Load(land_yaml);
      if (!n.IsNull()) {
        if (!n.IsSequence()) throw ConfigError("parameter 'land': expected a list of polygons");
        for (size_t i = 0; i < n.size(); ++i) {
          Polygon p;
          for (size_t k = 0; k < n[i].size(); ++k) {
            const auto& v = n[i][k];
            if (!v.IsSequence() || v.size() != 2)
              throw ConfigError("parameter 'land': polygon " + std::to_string(i) + " vertex " +
                                std::to_string(k) + " is not [north_m, east_m]");
            const double pn = v[0].as<double>(), pe = v[1].as<double>();
            if (!std::isfinite(pn) || !std::isfinite(pe))
              throw ConfigError("parameter 'land': polygon " + std::to_string(i) + " vertex " +
                                std::to_string(k) + " is not finite");
            p.pts.push_back({pn, pe});
          }
          if (p.pts.size() < 3)
            throw ConfigError("parameter 'land': polygon " + std::to_string(i) +
                              " has fewer than 3 vertices");
          p.update_bounds();
          out.push_back(std::move(p));
        }
      }
    } catch (const YAML::Exception& e) {
      throw ConfigError("parameter 'land': " + std::string(e.what()));
    }
  }
  return out;
}

std::vector<SimTarget> targets_from_truth(const pel_ground_truth_t& gt, bool* own_found,
                                          OwnMotion* own) {
  std::vector<SimTarget> out;
  if (own_found) *own_found = false;
  for (const pel_vessel_truth_t& v : Span<pel_vessel_truth_t>(gt.vessels)) {
    if (!std::isfinite(v.north_m) || !std::isfinite(v.east_m)) continue;
    if (v.flags & PEL_VESSEL_OWN_SHIP) {
      if (own_found) *own_found = true;
      if (own) {
        own->stamp_ns = gt.header.stamp_ns;
        own->pose = {v.north_m, v.east_m, v.heading_rad};
        own->v_north_mps = v.v_north_mps;
        own->v_east_mps = v.v_east_mps;
        own->yaw_rate_radps = v.yaw_rate_radps;
      }
      continue;
    }
    SimTarget t;
    t.id = v.id;
    t.north_m = v.north_m;
    t.east_m = v.east_m;
    t.heading_rad = std::isfinite(v.heading_rad) ? v.heading_rad : 0.0;
    t.v_north_mps = std::isfinite(v.v_north_mps) ? v.v_north_mps : 0.0;
    t.v_east_mps = std::isfinite(v.v_east_mps) ? v.v_east_mps : 0.0;
    t.length_m = v.length_m > 0 ? v.length_m : 10.0;
    t.width_m = v.width_m > 0 ? v.width_m : 4.0;
    out.push_back(t);
  }
  return out;
}

// ---- sockets ------------------------------------------------------------------------------

Interface resolve_interface(const std::string& text) {
  Interface ifc;
  ifc.text = text;
  if (text.empty() || text == "any") return ifc;
  in_addr a{};
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) throw ConfigError("parameter 'interface': getifaddrs failed");
  const bool numeric = inet_pton(AF_INET, text.c_str(), &a) == 1;
  bool found = false;
  for (ifaddrs* i = list; i; i = i->ifa_next) {
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
    const auto* sin = reinterpret_cast<const sockaddr_in*>(i->ifa_addr);
    if ((numeric && sin->sin_addr.s_addr == a.s_addr) || (!numeric && text == i->ifa_name)) {
      ifc.addr = ntohl(sin->sin_addr.s_addr);
      ifc.index = int(if_nametoindex(i->ifa_name));
      found = true;
      break;
    }
  }
  freeifaddrs(list);
  if (!found)
    throw ConfigError("parameter 'interface': no IPv4 interface named or addressed '" + text + "'");
  return ifc;
}

UdpSocket::~UdpSocket() {
  close();
}

void UdpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

namespace {
std::string sys_error(const std::string& what) {
  return what + ": " + std::strerror(errno);
}
}  // namespace

void UdpSocket::open_receiver(const Endpoint& group, const Interface& ifc) {
  close();
  group_ = group;
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw Error(sys_error("socket"));
  const int one = 1;
  setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  setsockopt(fd_, SOL_SOCKET, SO_REUSEPORT, &one, sizeof one);
  const int rcvbuf = 8 << 20;  // a revolution of 4G spokes is ~1.1 MB
  setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(group.port);
  // Binding to the group address keeps other groups that share the port out (Linux).
  sa.sin_addr.s_addr = htonl(group.ip);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
    const std::string e = sys_error("bind " + group.str());
    close();
    throw Error(e);
  }
  if ((group.ip >> 28) == 0xE) {
    ip_mreqn mr{};
    mr.imr_multiaddr.s_addr = htonl(group.ip);
    mr.imr_address.s_addr = htonl(ifc.addr);
    mr.imr_ifindex = ifc.index;
    if (setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mr, sizeof mr) != 0) {
      const std::string e = sys_error("join " + group.str() + " on '" + ifc.text + "'");
      close();
      throw Error(e);
    }
  }
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

void UdpSocket::open_sender(const Interface& ifc) {
  close();
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) throw Error(sys_error("socket"));
  in_addr a{};
  a.s_addr = htonl(ifc.addr);
  if (ifc.addr != 0 && setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &a, sizeof a) != 0) {
    const std::string e = sys_error("IP_MULTICAST_IF " + ifc.text);
    close();
    throw Error(e);
  }
  const unsigned char loop = 1, ttl = 1;
  setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
  const int sndbuf = 4 << 20;
  setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf);
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

long UdpSocket::receive(uint8_t* buf, size_t cap, uint32_t* src_ip) {
  if (fd_ < 0) return -1;
  sockaddr_in from{};
  socklen_t fl = sizeof from;
  const ssize_t n = ::recvfrom(fd_, buf, cap, 0, reinterpret_cast<sockaddr*>(&from), &fl);
  if (n < 0) return -1;
  if (src_ip) *src_ip = ntohl(from.sin_addr.s_addr);
  return long(n);
}

bool UdpSocket::send(const Endpoint& to, const uint8_t* data, size_t n) {
  if (fd_ < 0) return false;
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(to.port);
  sa.sin_addr.s_addr = htonl(to.ip);
  return ::sendto(fd_, data, n, 0, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == ssize_t(n);
}

PluginSpec& add_robustness_params(PluginSpec& spec) {
  using R = Robustness;
  return spec
      .param("track_loss", &R::track_loss,
             "track loss: no returns of target ID (GroundTruth id, 0 = all) for "
             "DURATION_S from START_S (sim time): 'ID:START_S:DURATION_S[,...]'")
      .param("false_plots_per_scan", &R::false_plots_per_scan, 0.0, 1000.0, "",
             "mean new spurious earth-fixed echoes per scan (Poisson); 0 = off")
      .param("false_plot_scans", &R::false_plot_scans, 1, 10000, "",
             "scans each spurious echo persists at its position (> 1 can form false tracks)")
      .param("false_plot_min_range_m", &R::false_plot_min_range_m, 0.0, 200000.0, "m",
             "spurious echoes lie beyond this range from the own ship")
      .param("false_plot_max_range_m", &R::false_plot_max_range_m, 0.0, 200000.0, "m",
             "... and within this range (0 = the radar's range)");
}

std::vector<TrackLoss> track_loss_param(const Node& node) {
  try {
    return parse_track_loss(node.params<Robustness>().track_loss);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(std::string("parameter 'track_loss': ") + e.what());
  }
}

FalseEchoConfig false_plots_param(const Node& node) {
  const Robustness r = node.params<Robustness>();
  FalseEchoConfig c;
  c.per_scan = r.false_plots_per_scan;
  c.scans = uint32_t(r.false_plot_scans);
  c.min_range_m = r.false_plot_min_range_m;
  c.max_range_m = r.false_plot_max_range_m;
  if (c.max_range_m > 0 && c.max_range_m <= c.min_range_m)
    throw ConfigError(
        "parameter 'false_plot_max_range_m' must exceed 'false_plot_min_range_m' "
        "(or be 0)");
  return c;
}

}  // namespace pelorus::radar_simrad

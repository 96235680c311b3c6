// Pieces the radar_simrad nodes share: building RadarSpokes/RadarPlots messages from the
// framework-independent types, own-ship pose history, parameter parsing, land polygons, and a
// minimal non-blocking UDP multicast socket (POSIX).
#pragma once

#include <cstdint>
#include <deque>
#include <pelorus/sdk/plugin.hpp>
#include <string>
#include <vector>

#include "pelorus/radar_simrad/geometry.hpp"
#include "pelorus/radar_simrad/halo.hpp"
#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"
#include "pelorus/radar_simrad/radar_sim.hpp"

namespace pelorus::radar_simrad {

// Collects decoded spokes (samples scaled to 0..255) into one RadarSpokes message.
class SpokesBuilder {
 public:
  void clear() {
    spokes_.clear();
    samples_.clear();
  }
  // `doppler`: the channel's Doppler mode (HALO); marks the spoke kSpokeFlagDoppler (4-bit
  // lines only) with the speed threshold in the flag word.
  void add(const Spoke& s, int64_t stamp_ns, DopplerMode doppler = DopplerMode::kOff,
           uint16_t doppler_speed_cms = 0);
  bool empty() const { return spokes_.empty(); }
  // Valid until the next add/clear.
  pel_radar_spokes_t message(int64_t stamp_ns, RadarType type, uint32_t revolution) const;
  uint8_t sample_bits = 4;

 private:
  std::vector<pel_radar_spoke_t> spokes_;
  std::vector<uint8_t> samples_;
};

pel_radar_plots_t plots_message(int64_t stamp_ns, uint32_t scan, double period_s,
                                double max_range_m, const std::vector<Plot>& plots,
                                std::vector<pel_radar_plot_t>& storage);

// Own-ship navigation history for per-spoke poses (interpolated; extrapolated with the last
// velocity up to `max_extrapolation_s`).
class NavHistory {
 public:
  void add(const pel_nav_state_t& n);
  bool empty() const { return h_.empty(); }
  bool pose_at(int64_t t_ns, Pose& out) const;
  OwnMotion motion_at(int64_t t_ns) const;  // requires !empty()

 private:
  struct Entry {
    int64_t t;
    double n, e, psi, vn, ve, r;
  };
  std::deque<Entry> h_;
  double max_extrapolation_s_ = 5.0;
};

// "a.b.c.d:port"; throws ConfigError naming the parameter.
Endpoint parse_endpoint(const std::string& text, const std::string& param);
HeaderVariant parse_variant(const std::string& text, const std::string& param);

// Land polygons: kLand areas of a Pelorus scenario file (if `scenario` is not empty) plus a YAML
// list of polygons, each a list of [north_m, east_m] pairs. Throws ConfigError.
std::vector<Polygon> load_land(const std::string& scenario, const std::string& land_yaml);

// The robustness knobs both radar simulators share (track loss, persistent false plots): their
// parameters, bound to this struct, and reading them back. Throws ConfigError naming the
// parameter.
struct Robustness {
  std::string track_loss;
  double false_plots_per_scan = 0.0;
  int64_t false_plot_scans = 1;
  double false_plot_min_range_m = 200.0;
  double false_plot_max_range_m = 0.0;
};
PluginSpec& add_robustness_params(PluginSpec& spec);
std::vector<TrackLoss> track_loss_param(const Node& node);
FalseEchoConfig false_plots_param(const Node& node);

std::vector<SimTarget> targets_from_truth(const pel_ground_truth_t& gt, bool* own_found,
                                          OwnMotion* own);

// Resolves an interface given as IPv4 address or name ("" = any). Throws ConfigError.
struct Interface {
  uint32_t addr = 0;  // host order, 0 = INADDR_ANY
  int index = 0;
  std::string text;
};
Interface resolve_interface(const std::string& text);

class UdpSocket {
 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  UdpSocket(UdpSocket&& o) noexcept : fd_(o.fd_), group_(o.group_) { o.fd_ = -1; }
  // Receiving socket bound to the group's port and joined on `ifc`. Throws Error.
  void open_receiver(const Endpoint& group, const Interface& ifc);
  // Sending socket with the multicast interface set to `ifc` (loopback on for local peers).
  void open_sender(const Interface& ifc);
  // Non-blocking receive; returns bytes or -1 when nothing is waiting.
  long receive(uint8_t* buf, size_t cap, uint32_t* src_ip = nullptr);
  bool send(const Endpoint& to, const uint8_t* data, size_t n);
  const Endpoint& group() const { return group_; }
  bool is_open() const { return fd_ >= 0; }
  void close();

 private:
  int fd_ = -1;
  Endpoint group_;
};

}  // namespace pelorus::radar_simrad

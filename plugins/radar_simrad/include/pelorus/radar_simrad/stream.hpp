// From UDP datagrams to decoded radar traffic: group classification and revolution tracking.
//
// A Navico radar talks on a handful of multicast groups (spokes, reports, commands, locator).
// NavicoStream sorts datagrams by destination into those roles (the well-known groups of both
// channels, plus any a locator beacon announces), runs the right decoder, keeps the reject
// counters, and notices when the traffic comes from a radar this driver does not support
// (HALO: spoke frames on groups outside the BR24/3G/4G set, 03C4 type 0x00, "Halo" 06C4 name).
// The same class serves the live driver, the pcap replay and radar-info, so all three agree.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pelorus/radar_simrad/capture.hpp"
#include "pelorus/radar_simrad/navico.hpp"

namespace pelorus::radar_simrad {

enum class Role : uint8_t { kSpoke, kReport, kCommand, kBeacon, kOther };

// Counts revolutions from the spoke index sequence. A revolution starts where the index jumps
// back by more than half a turn; it is complete when it started at such a wrap and at least
// `min_coverage` of the spoke indices were seen before the next wrap.
class RevolutionTracker {
 public:
  explicit RevolutionTracker(uint32_t spokes_per_rev = kSpokesPerRev, double min_coverage = 0.9);
  // Returns true when this spoke begins a new revolution (the previous one is then closed).
  bool add(uint32_t spoke_index, int64_t stamp_ns);
  uint32_t revolution() const { return revolution_; }
  uint64_t complete() const { return complete_; }
  // Median time between the starts of complete revolutions; 0 if fewer than one.
  double period_s() const;
  const std::vector<double>& periods_s() const { return periods_; }
  // Number of wraps seen, and the mean time between consecutive wraps over all of them
  // (including incomplete revolutions): the naive estimator, kept because it is what the
  // radar_pi data README quotes.
  uint64_t wraps() const { return wraps_; }
  double mean_wrap_interval_s() const;

 private:
  uint32_t n_;
  double min_cov_;
  std::vector<uint8_t> seen_;
  uint32_t seen_count_ = 0;
  bool have_prev_ = false;
  bool started_at_wrap_ = false;
  uint32_t prev_ = 0;
  int64_t start_ns_ = 0;
  uint32_t revolution_ = 0;
  uint64_t complete_ = 0;
  std::vector<double> periods_;
  uint64_t wraps_ = 0;
  int64_t first_wrap_ns_ = 0, last_wrap_ns_ = 0;
};

struct StreamCounters {
  uint64_t spoke_datagrams = 0, spokes = 0, report_datagrams = 0, reports_decoded = 0,
           command_datagrams = 0, beacon_datagrams = 0, other_navico = 0, other = 0;
  uint64_t foreign_spoke_frames = 0;  // spoke-shaped datagrams on non-BR24/3G/4G groups
  RejectCounters rejected_datagrams;  // whole datagrams refused
  RejectCounters rejected_spokes;     // single lines refused inside accepted frames
};

class NavicoStream {
 public:
  struct Handlers {
    std::function<void(const UdpDatagram&, const SpokeFrame&, Channel)> on_frame;
    std::function<void(const UdpDatagram&, const Report&, Channel)> on_report;
    std::function<void(const UdpDatagram&, const Beacon&)> on_beacon;
    std::function<void(const UdpDatagram&, const Command&)> on_command;
    // Called with a reason for every rejected datagram (for logging).
    std::function<void(const UdpDatagram&, Reject, Role)> on_reject;
  };
  explicit NavicoStream(HeaderVariant variant = HeaderVariant::kAuto);
  void set_handlers(Handlers h) { h_ = std::move(h); }
  void feed(const UdpDatagram& d);
  // Adds a channel's groups (the driver's configured or overridden addresses).
  void add_channel(Channel ch, const ChannelAddresses& a);
  // Adds the groups a locator announced (done automatically for beacons fed through feed()).
  void learn(const Beacon& b);
  Role classify(uint32_t ip, uint16_t port, Channel* ch = nullptr) const;

  const StreamCounters& counters() const { return c_; }
  // Best knowledge of the radar model: 03C4 type code, beacon, or header variant.
  RadarType radar_type() const;
  HeaderVariant header_variant_seen() const { return variant_seen_; }
  bool unsupported() const { return halo_evidence_ > 0; }
  const std::string& unsupported_reason() const { return unsupported_reason_; }

 private:
  struct Group {
    Endpoint ep;
    Role role;
    Channel ch;
  };
  void mark_halo(const std::string& why);
  HeaderVariant variant_;
  HeaderVariant variant_seen_ = HeaderVariant::kAuto;
  std::vector<Group> groups_;
  Handlers h_;
  StreamCounters c_;
  SpokeFrame frame_;
  int type_code_ = -1;
  bool beacon_dual_ = false;
  bool beacon_seen_ = false;
  int halo_evidence_ = 0;
  std::string unsupported_reason_;
};

}  // namespace pelorus::radar_simrad

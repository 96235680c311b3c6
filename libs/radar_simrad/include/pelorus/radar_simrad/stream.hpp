// From UDP datagrams to decoded radar traffic: group classification and revolution tracking.
//
// A Navico radar talks on a handful of multicast groups (spokes, reports, commands, locator).
// NavicoStream sorts datagrams by destination into those roles (the well-known groups of both
// channels, plus any a locator beacon announces), runs the right decoder, keeps the reject
// counters, and works out the radar model (03C4 type code, 06C4 name, beacon serial). A HALO
// talks on the groups its beacon announces, adds Doppler marks to its samples (the mode comes
// from its 08C4 report, per channel), and is fed heading/navigation/speed packets by the MFD;
// those are decoded too (Role::kNav). The same class serves the live driver, the pcap replay and
// radar-info, so all three agree.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pelorus/radar_simrad/capture.hpp"
#include "pelorus/radar_simrad/halo.hpp"
#include "pelorus/radar_simrad/navico.hpp"

namespace pelorus::radar_simrad {

enum class Role : uint8_t { kSpoke, kReport, kCommand, kBeacon, kNav, kOther };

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
  uint64_t foreign_spoke_frames = 0;  // spoke-shaped datagrams on groups no beacon announced
  Endpoint first_foreign_group;       // where the first of them went
  uint64_t nav_datagrams = 0;         // HALO heading/navigation (239.238.55.73) and speed packets
  uint64_t halo_heading = 0, halo_navigation = 0, halo_speed = 0;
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
    std::function<void(const UdpDatagram&, const HaloNavPacket&)> on_nav;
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
  bool is_halo() const { return halo_evidence_ > 0; }
  // What identified the radar as a HALO ("beacon serial 1902501034", ...); empty otherwise.
  const std::string& halo_evidence() const { return halo_reason_; }
  // Doppler marks in the samples of a channel: HALO only, from its last 08C4 report.
  DopplerMode doppler_mode(Channel ch) const {
    return is_halo() ? doppler_[int(ch)] : DopplerMode::kOff;
  }
  uint16_t doppler_speed_cms(Channel ch) const { return doppler_speed_[int(ch)]; }

 private:
  struct Group {
    Endpoint ep;
    Role role;
    Channel ch;
  };
  void mark_halo(const std::string& why);
  void count_nav(const HaloNavPacket& nav);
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
  std::string halo_reason_;
  DopplerMode doppler_[2] = {DopplerMode::kOff, DopplerMode::kOff};
  uint16_t doppler_speed_[2] = {0, 0};
};

}  // namespace pelorus::radar_simrad

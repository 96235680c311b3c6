// org.pelorus.nmea.output — radar tracks as ARPA sentences (TTM, TLL) plus
// own-ship data (OSD), sent over UDP and/or appended to a file.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <pelorus/sdk/plugin.hpp>

#include "fusion.hpp"
#include "state.hpp"

namespace pelorus::nmea_plugin {

using namespace pelorus::nmea;

struct OutputConfig {
  double origin_lat_deg = 0.0;
  double origin_lon_deg = 0.0;
  std::string udp_host;
  int udp_port = 10110;
  int multicast_ttl = 1;
  std::string file;
  std::string talker = "RA";
  bool send_ttm = true;
  bool send_tll = true;
  bool send_osd = true;
  bool include_preliminary = false;
  double min_existence = 0.0;
  bool utc_time = true;
};

class NmeaOutput : public Node {
 public:
  static constexpr Input<pel_tracks_t> tracks{"tracks", PEL_PORT_REQUIRED,
                                              "tracker output (NED of the origin)"};
  static constexpr Input<pel_nav_state_t> nav{"nav", 0,
                                              "own ship; without it, distances/bearings are from "
                                              "the origin and CPA assumes a stationary own ship"};
  static PluginSpec spec() {
    using C = OutputConfig;
    return PluginSpec("org.pelorus.nmea.output", PEL_KIND_HARDWARE_DRIVER)
        .name("NMEA 0183 ARPA output")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Sends TTM and TLL for every confirmed track (and a final TTM/TLL with status L when "
            "a track ends) plus OSD for the own ship, on each Tracks message, to UDP and/or a "
            "file. Target numbers 1..99 are assigned per track id and reused only after a track "
            "ends.")
        .input(tracks, &NmeaOutput::on_tracks)
        .input(nav, &NmeaOutput::on_nav)
        .required("origin_lat_deg", &C::origin_lat_deg, -90, 90, "deg",
                  "graph origin latitude (WGS-84)")
        .required("origin_lon_deg", &C::origin_lon_deg, -180, 180, "deg",
                  "graph origin longitude (WGS-84)")
        .param("udp_host", &C::udp_host,
               "destination address (unicast, broadcast or multicast); "
               "empty = no UDP")
        .param("udp_port", &C::udp_port, 1, 65535, "", "destination port")
        .param("multicast_ttl", &C::multicast_ttl, 0, 255, "", "TTL for multicast destinations")
        .path("file", &C::file, false, "append sentences to this file (empty = none)")
        .param("talker", &C::talker, "two-letter talker of the sentences")
        .param("send_ttm", &C::send_ttm, "send TTM")
        .param("send_tll", &C::send_tll, "send TLL")
        .param("send_osd", &C::send_osd, "send OSD (needs nav)")
        .param("include_preliminary", &C::include_preliminary,
               "also send preliminary tracks (status Q)")
        .param("min_existence", &C::min_existence, 0.0, 1.0, "", "skip tracks below this existence")
        .param("utc_time", &C::utc_time,
               "fill the UTC field from the graph clock's time of day (meaningful with the "
               "wall clock)");
  }
  using Node::Node;

  void configure() override {
    const OutputConfig c = params<OutputConfig>();
    frame_ = LocalFrame(c.origin_lat_deg, c.origin_lon_deg);
    host_ = c.udp_host;
    port_ = c.udp_port;
    ttl_ = c.multicast_ttl;
    file_ = c.file;
    talker_ = c.talker;
    if (talker_.size() != 2 || !std::isupper(static_cast<unsigned char>(talker_[0])) ||
        !std::isupper(static_cast<unsigned char>(talker_[1]))) {
      throw ConfigError(node_name() + ": talker '" + talker_ + "' must be two capital letters");
    }
    send_ttm_ = c.send_ttm;
    send_tll_ = c.send_tll;
    send_osd_ = c.send_osd;
    preliminary_ = c.include_preliminary;
    min_existence_ = c.min_existence;
    utc_ = c.utc_time;
    if (host_.empty() && file_.empty()) {
      throw ConfigError(node_name() + ": set udp_host and/or file, otherwise nothing is sent");
    }
    if (!host_.empty() && inet_pton(AF_INET, host_.c_str(), &dest_.sin_addr) != 1) {
      throw ConfigError(node_name() + ": udp_host '" + host_ + "' is not an IPv4 address");
    }
  }

  void activate() override {
    if (!host_.empty()) {
      fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
      if (fd_ < 0) throw Error(std::string("udp socket: ") + std::strerror(errno));
      int one = 1;
      ::setsockopt(fd_, SOL_SOCKET, SO_BROADCAST, &one, sizeof one);
      ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl_, sizeof ttl_);
      dest_.sin_family = AF_INET;
      dest_.sin_port = htons(static_cast<uint16_t>(port_));
    }
    if (!file_.empty()) {
      out_.open(file_, std::ios::app | std::ios::binary);
      if (!out_) throw Error("cannot open '" + file_ + "' for writing");
    }
  }

  void on_nav(const pel_nav_state_t& n) {
    nav_ = n;
    have_nav_ = true;
  }

  void on_tracks(const pel_tracks_t& msg) {
    int64_t stamp = msg.header.stamp_ns;
    std::optional<UtcTime> t;
    if (utc_) {
      int64_t ms = (stamp / 1000000) % 86400000;
      if (ms < 0) ms += 86400000;
      t = UtcTime{static_cast<int>(ms / 3600000), static_cast<int>(ms / 60000 % 60),
                  static_cast<double>(ms % 60000) / 1000.0};
    }
    double own_n = 0, own_e = 0, own_vn = 0, own_ve = 0;
    bool own_pos = have_nav_ && (nav_.valid & PEL_NAV_VALID_POSITION);
    if (own_pos) {
      own_n = nav_.north_m;
      own_e = nav_.east_m;
    }
    if (have_nav_ && (nav_.valid & PEL_NAV_VALID_VELOCITY)) {
      own_vn = nav_.speed_mps * std::cos(nav_.course_rad);
      own_ve = nav_.speed_mps * std::sin(nav_.course_rad);
    }
    std::string batch;
    for (const pel_track_t& tr : Span<pel_track_t>(msg.tracks)) {
      bool terminated = tr.status == PEL_TRACK_TERMINATED;
      if (!terminated) {
        if (tr.status == PEL_TRACK_PRELIMINARY && !preliminary_) continue;
        if (tr.existence < min_existence_) continue;
        if (!std::isfinite(tr.state[0]) || !std::isfinite(tr.state[1]) ||
            !std::isfinite(tr.state[2]) || !std::isfinite(tr.state[3])) {
          ++skipped_nonfinite_;
          continue;
        }
      }
      int number = target_number(tr.id, !terminated);
      if (number == 0) continue;  // terminated and never sent, or table full
      char status = terminated ? 'L' : (tr.status == PEL_TRACK_PRELIMINARY ? 'Q' : 'T');
      double dn = tr.state[0] - own_n, de = tr.state[1] - own_e;
      double vn = tr.state[2], ve = tr.state[3];
      // AIS-only tracks of the fusion node carry the MMSI in their id.
      std::string name = tr.id >= kAisTrackIdBase && tr.id - kAisTrackIdBase < (1ull << 30)
                             ? "AIS" + std::to_string(tr.id - kAisTrackIdBase)
                             : "TRK" + std::to_string(tr.id);
      if (send_ttm_) {
        Ttm m;
        m.talker = talker_;
        m.target_number = number;
        m.distance_nm = std::hypot(dn, de) / 1852.0;
        m.bearing_deg = std::atan2(de, dn) / LocalFrame::kDeg;
        m.speed_kn = std::hypot(vn, ve) / kKnot;
        m.course_deg = std::atan2(ve, vn) / LocalFrame::kDeg;
        double rvn = vn - own_vn, rve = ve - own_ve;
        double v2 = rvn * rvn + rve * rve;
        if (v2 > 1e-6) {
          double tcpa = -(dn * rvn + de * rve) / v2;
          m.tcpa_min = tcpa / 60.0;
          m.cpa_nm = std::hypot(dn + rvn * tcpa, de + rve * tcpa) / 1852.0;
        } else {
          m.cpa_nm = std::hypot(dn, de) / 1852.0;  // no relative motion: CPA is now
          m.tcpa_min = 0.0;
        }
        m.name = name;
        m.status = status;
        m.time = t;
        batch += encode(m);
      }
      if (send_tll_) {
        Tll m;
        m.talker = talker_;
        m.target_number = number;
        frame_.to_latlon(tr.state[0], tr.state[1], m.lat_deg, m.lon_deg);
        m.name = name;
        m.status = status;
        m.time = t;
        batch += encode(m);
      }
      if (terminated) release(tr.id);
    }
    if (send_osd_ && have_nav_) {
      Osd o;
      o.talker = talker_;
      if (nav_.valid & PEL_NAV_VALID_HEADING)
        o.heading_true_deg = nav_.heading_rad / LocalFrame::kDeg;
      if (nav_.valid & PEL_NAV_VALID_VELOCITY) {
        o.course_true_deg = nav_.course_rad / LocalFrame::kDeg;
        o.speed_kn = nav_.speed_mps / kKnot;
      }
      o.valid = (nav_.valid & (PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY)) != 0;
      batch += encode(o);
    }
    send(batch);
  }

  void deactivate() override {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (out_.is_open()) out_.close();
    if (table_full_ || skipped_nonfinite_) {
      log_warn(std::to_string(table_full_) + " track reports dropped (more than 99 targets), " +
               std::to_string(skipped_nonfinite_) + " with non-finite state");
    }
  }

 private:
  int target_number(uint64_t id, bool allocate) {
    auto it = numbers_.find(id);
    if (it != numbers_.end()) return it->second;
    if (!allocate) return 0;
    for (int n = 1; n <= 99; ++n) {
      int cand = (next_ - 1 + n - 1) % 99 + 1;  // round robin: a number is not reused at once
      if (!used_[static_cast<size_t>(cand)]) {
        used_[static_cast<size_t>(cand)] = true;
        numbers_[id] = cand;
        next_ = cand % 99 + 1;
        return cand;
      }
    }
    ++table_full_;
    return 0;
  }
  void release(uint64_t id) {
    auto it = numbers_.find(id);
    if (it == numbers_.end()) return;
    used_[static_cast<size_t>(it->second)] = false;
    numbers_.erase(it);
  }
  void send(const std::string& batch) {
    if (batch.empty()) return;
    if (out_.is_open()) {
      out_ << batch;
      out_.flush();
    }
    if (fd_ >= 0) {
      // One datagram per sentence: many receivers (OpenCPN included) expect that.
      size_t start = 0;
      while (start < batch.size()) {
        size_t end = batch.find('\n', start);
        end = end == std::string::npos ? batch.size() : end + 1;
        if (::sendto(fd_, batch.data() + start, end - start, 0,
                     reinterpret_cast<const sockaddr*>(&dest_), sizeof dest_) < 0) {
          if (!send_error_logged_) {
            send_error_logged_ = true;
            log_warn("udp send to " + host_ + ":" + std::to_string(port_) + ": " +
                     std::strerror(errno));
          }
        }
        start = end;
      }
    }
  }

  LocalFrame frame_;
  std::string host_, file_, talker_;
  int port_ = 10110;
  int ttl_ = 1;
  bool send_ttm_ = true, send_tll_ = true, send_osd_ = true, preliminary_ = false, utc_ = true;
  double min_existence_ = 0;
  int fd_ = -1;
  sockaddr_in dest_{};
  std::ofstream out_;
  pel_nav_state_t nav_{};
  bool have_nav_ = false;
  std::map<uint64_t, int> numbers_;
  bool used_[100] = {};
  int next_ = 1;
  uint64_t table_full_ = 0, skipped_nonfinite_ = 0;
  bool send_error_logged_ = false;
};

PEL_REGISTER_NODE(NmeaOutput);

}  // namespace pelorus::nmea_plugin

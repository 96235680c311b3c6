// org.pelorus.radar_simrad.simulator: spoke-level 4G simulator, in-process and/or on the wire.
#include <cmath>

#include "common.hpp"
#include "pelorus/radar_simrad/stream.hpp"

namespace pelorus::radar_simrad {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct SimulatorParams {
  double range_m = 22224.0;
  double period_s = 2.8;
  double rpm = 0.0;
  double sea_state = 2.0;
  bool k_distributed = true;
  bool auto_sea = true;
  double p_d = 0.95;
  double beamwidth_deg = 5.2;
  double range_jitter_m = 0.0;
  double bearing_jitter_deg = 0.0;
  double target_snr_db = 75.0;
  double land_snr_db = 60.0;
  std::string scenario, land;
  bool send_heading = true;
  bool publish = true;
  bool send_udp = false;
  std::string udp_interface = "127.0.0.1";
  std::string udp_data_group = "236.6.7.8:6678";
  std::string udp_report_group = "236.6.7.9:6679";
  int64_t noise_table_size = 1 << 20;
  double false_plot_rcs_m2 = 20.0;
  RadarType radar_type = RadarType::k4G;
  DopplerMode doppler = DopplerMode::kBoth;
  double doppler_speed_mps = 0.5;
};

class SimulatorNode : public Node {
 public:
  static constexpr Input<pel_nav_state_t> nav{"nav", 0,
                                              "own ship (antenna) pose; else the truth's own ship"};
  static constexpr Input<pel_ground_truth_t> truth{"truth", PEL_PORT_REQUIRED, "vessels to render"};
  static constexpr Output<pel_radar_spokes_t> spokes{"spokes", "one message per 32-spoke frame"};

  static PluginSpec spec() {
    using P = SimulatorParams;
    PluginSpec s =
        PluginSpec("org.pelorus.radar_simrad.simulator", PEL_KIND_SIMULATOR)
            .name("Simrad Broadband 4G spoke-level simulator")
            .vendor("Pelorus")
            .version("0.1.0")
            .description(
                "Renders ground truth (extended vessels), land, sea clutter and noise into real 4G "
                "spoke frames, published as RadarSpokes and optionally sent as UDP multicast "
                "(loopback) to a driver. Step at >= 10 Hz; frames are emitted when due.")
            .input(nav, &SimulatorNode::on_nav)
            .input(truth, &SimulatorNode::on_truth)
            .output(spokes)
            .param("range_m", &P::range_m, 50.0, 72704.0, "m", "range setting (nearest 4G code)")
            .param("period_s", &P::period_s, 0.5, 10.0, "s", "revolution time (paper Table II)")
            .param("rpm", &P::rpm, 0.0, 120.0, "", "if > 0, overrides period_s = 60/rpm")
            .param("sea_state", &P::sea_state, 0.0, 9.0, "", "Douglas sea state; 0 = no clutter")
            .param("k_distributed", &P::k_distributed, "K-distributed clutter (false: Rayleigh)")
            .param("auto_sea", &P::auto_sea,
                   "radar's automatic sea-clutter gain control (STC-like)")
            .param("p_d", &P::p_d, 0.0, 1.0, "", "probability a target shows in a revolution")
            .param("beamwidth_deg", &P::beamwidth_deg, 0.5, 30.0, "deg",
                   "horizontal -3 dB beam width")
            .param("range_jitter_m", &P::range_jitter_m, 0.0, 1000.0, "m",
                   "per target and revolution range offset sigma (paper noise: 20)")
            .param("bearing_jitter_deg", &P::bearing_jitter_deg, 0.0, 45.0, "deg",
                   "per target and revolution bearing offset sigma (paper noise: 2.3)")
            .param("target_snr_db", &P::target_snr_db, 0.0, 150.0, "dB", "SNR of 20 m^2 at 1 km")
            .param("land_snr_db", &P::land_snr_db, 0.0, 150.0, "dB", "land SNR at 1 km")
            .path("scenario", &P::scenario, false, "scenario file: its land areas are rendered")
            .yaml("land", &P::land, false,
                  "extra land polygons: [[[n, e], [n, e], ...], ...] (m, NED)")
            .param("send_heading", &P::send_heading, "fill the spoke heading field (true heading)")
            .param("publish", &P::publish, "publish spokes in-process")
            .param("send_udp", &P::send_udp,
                   "also send the frames (and 1 Hz reports) as UDP multicast")
            .param("udp_interface", &P::udp_interface, "interface for send_udp")
            .param("udp_data_group", &P::udp_data_group, "spoke group for send_udp")
            .param("udp_report_group", &P::udp_report_group, "report group for send_udp")
            .param("noise_table_size", &P::noise_table_size, 0, 1 << 26, "",
                   "receiver noise of signal-free cells copied from a table of this many i.i.d. "
                   "levels at a random offset per spoke (fast); 0 = one draw per cell")
            .param("false_plot_rcs_m2", &P::false_plot_rcs_m2, 0.1, 1e5, "m^2",
                   "radar cross-section of each spurious echo (a point scatterer)")
            .choice("radar_type", &P::radar_type,
                    {{"4G", RadarType::k4G}, {"HALO", RadarType::kHalo}},
                    "4G, or HALO: HALO spoke frames (header, range form) with Doppler marks")
            .choice("doppler", &P::doppler,
                    {{"off", DopplerMode::kOff},
                     {"both", DopplerMode::kBoth},
                     {"approaching", DopplerMode::kApproaching}},
                    "HALO only: off, both (approaching 15 / receding 14) or approaching")
            .param("doppler_speed_mps", &P::doppler_speed_mps, 0.0, 15.94, "m/s",
                   "HALO only: radial speed over ground above which echoes are marked");
    return add_robustness_params(s);
  }
  using Node::Node;

  void configure() override {
    const SimulatorParams p = params<SimulatorParams>();
    SpokeSimConfig c;
    c.range_m = p.range_m;
    c.period_s = p.rpm > 0 ? 60.0 / p.rpm : p.period_s;
    c.sea_state = p.sea_state;
    c.k_distributed = p.k_distributed;
    c.auto_sea = p.auto_sea;
    c.p_d = p.p_d;
    c.beamwidth_rad = p.beamwidth_deg * kDeg;
    c.range_jitter_m = p.range_jitter_m;
    c.bearing_jitter_rad = p.bearing_jitter_deg * kDeg;
    c.target_snr_db_1km = p.target_snr_db;
    c.land_snr_db_1km = p.land_snr_db;
    c.send_heading = p.send_heading;
    c.land = load_land(p.scenario, p.land);
    c.track_loss = track_loss_param(*this);
    c.false_echoes = false_plots_param(*this);
    c.false_echo_rcs_m2 = p.false_plot_rcs_m2;
    c.noise_table_size = uint32_t(p.noise_table_size);
    if (c.noise_table_size > 0 && c.noise_table_size < 65536)
      throw ConfigError(
          "parameter 'noise_table_size' must be 0 or >= 65536 (a short table would "
          "repeat noise patterns between spokes)");
    halo_ = p.radar_type == RadarType::kHalo;
    if (halo_) {
      c.doppler = p.doppler;
      c.doppler_speed_mps = p.doppler_speed_mps;
      doppler_speed_cms_ = uint16_t(std::lround(c.doppler_speed_mps * 100.0));
    }
    c.seed = seed();
    sim_ = std::make_unique<SpokeSimulator>(c);
    publish_ = p.publish;
    udp_ = p.send_udp;
    if (udp_) {
      ifc_ = resolve_interface(p.udp_interface);
      data_group_ = parse_endpoint(p.udp_data_group, "udp_data_group");
      report_group_ = parse_endpoint(p.udp_report_group, "udp_report_group");
    }
    log_info(std::string(halo_ ? "HALO" : "4G") + " simulator: range " +
             std::to_string(sim_->encoded_range_m()) + " m, " + std::to_string(c.period_s) +
             " s/rev, " + std::to_string(c.land.size()) + " land polygons");
  }

  void activate() override {
    if (udp_) sender_.open_sender(ifc_);
  }

  void on_nav(const pel_nav_state_t& n) { nav_.add(n); }
  void on_truth(const pel_ground_truth_t& gt) {
    bool own_found = false;
    OwnMotion own;
    sim_->set_targets(gt.header.stamp_ns, targets_from_truth(gt, &own_found, &own));
    if (own_found) truth_own_ = own, have_truth_own_ = true;
  }

  void step(int64_t now) override {
    if (nav_.empty() && !have_truth_own_) return;  // nothing to place the antenna yet
    sim_->set_own(nav_.empty() ? truth_own_ : nav_.motion_at(now));
    sim_->render_until(now, [&](std::span<const SpokeIn> lines, std::span<const int64_t> stamps) {
      bytes_.clear();
      if (halo_)
        encode_halo_spoke_frame(lines, 4, uint16_t(stamps.back() / 1'000'000), bytes_);
      else
        encode_spoke_frame(lines, HeaderVariant::kGen3Plus, bytes_);
      if (udp_ && !sender_.send(data_group_, bytes_.data(), bytes_.size()) && send_errors_++ < 5)
        log_warn("sending a spoke frame to " + data_group_.str() + " failed");
      if (!publish_) return;
      // Publish exactly what went on the wire: decode our own datagram.
      if (auto r = decode_spoke_frame(bytes_, HeaderVariant::kGen3Plus, frame_, rejects_))
        throw Error(std::string("simulator produced an undecodable frame: ") + reject_name(*r));
      builder_.clear();
      for (uint32_t i = 0; i < frame_.count; ++i) {
        if (revs_.add(frame_.spokes[i].spoke_index(), stamps[i])) ++revolution_;
        builder_.add(frame_.spokes[i], stamps[i], sim_->config().doppler, doppler_speed_cms_);
      }
      publish(spokes, builder_.message(stamps.back(), halo_ ? RadarType::kHalo : RadarType::k4G,
                                       revolution_));
    });
    if (udp_ && now - last_report_ns_ >= 1'000'000'000) {
      auto st = encode_status_report(PowerState::kTransmit);
      auto se = encode_settings_report(uint32_t(std::lround(sim_->encoded_range_m() * 10)), true,
                                       128, 1, 64, 0, 0);
      sender_.send(report_group_, st.data(), st.size());
      sender_.send(report_group_, se.data(), se.size());
      if (halo_) {
        // What makes a driver recognise a HALO and read its Doppler marks.
        for (const Datagram& d :
             {encode_model_report(0x00),
              encode_halo_name_report("Halo", std::span<const Report::Sector>{}),
              encode_halo_advanced_report(sim_->config().doppler, doppler_speed_cms_, 0)})
          sender_.send(report_group_, d.data(), d.size());
      }
      last_report_ns_ = now;
    }
  }

  void deactivate() override { sender_.close(); }

 private:
  std::unique_ptr<SpokeSimulator> sim_;
  NavHistory nav_;
  OwnMotion truth_own_;
  bool have_truth_own_ = false;
  bool publish_ = true, udp_ = false, halo_ = false;
  uint16_t doppler_speed_cms_ = 0;
  Interface ifc_;
  Endpoint data_group_, report_group_;
  UdpSocket sender_;
  std::vector<uint8_t> bytes_;
  SpokeFrame frame_;
  RejectCounters rejects_;
  SpokesBuilder builder_;
  RevolutionTracker revs_;
  uint32_t revolution_ = 0;
  int64_t last_report_ns_ = INT64_MIN / 2;
  uint64_t send_errors_ = 0;
};

}  // namespace
PEL_REGISTER_NODE(SimulatorNode);
}  // namespace pelorus::radar_simrad

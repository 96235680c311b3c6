// org.pelorus.radar_simrad.plot_simulator: the fast plot-level radar model.
#include <cmath>

#include "common.hpp"

namespace pelorus::radar_simrad {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class PlotSimNode : public Node {
 public:
  static PluginSpec spec() {
    PluginSpec s =
        PluginSpec("org.pelorus.radar_simrad.plot_simulator", PEL_KIND_SIMULATOR)
            .name("Plot-level radar model")
            .vendor("Pelorus")
            .version("0.1.0")
            .description(
                "Once per scan period: each other vessel within range is detected with P_D and "
                "measured with polar noise; Poisson clutter uniform over the covered annulus. "
                "Plots "
                "carry the converted NED covariance. Step at >= 1/period_s.")
            .input<pel_nav_state_t>("nav", 0, "own ship; else the truth's own ship")
            .input<pel_ground_truth_t>("truth", PEL_PORT_REQUIRED, "vessels")
            .output<pel_radar_plots_t>("plots", "one message per scan")
            .param_double("period_s", 2.8, 0.1, 60.0, "s", "scan period (paper T_r = 2.8 s)")
            .param_double("p_d", 0.9, 0.0, 1.0, "", "detection probability")
            .param_double("sigma_range_m", 20.0, 0.0, 1000.0, "m", "range noise (paper 20 m)")
            .param_double("sigma_bearing_deg", 2.3, 0.0, 45.0, "deg", "bearing noise (paper 2.3)")
            .param_double("clutter_per_km2", 0.01, 0.0, 100.0, "1/km^2",
                          "false plots per km^2 per scan")
            .param_double("min_range_m", 50.0, 0.0, 10000.0, "m", "blind zone")
            .param_double("max_range_m", 22224.0, 10.0, 200000.0, "m", "range limit (12 NM)")
            .param_double("cov_floor_m2", 0.0, 0.0, 1e6, "m^2",
                          "added to the converted covariance diagonal")
            .param_double(
                "noise_scale", 1.0, 0.0, 100.0, "",
                "true measurement noise = noise_scale x sigma (plots still report sigma)");
    return add_robustness_params(s);
  }
  using Node::Node;

  void configure() override {
    PlotSimConfig c;
    c.p_d = param_double("p_d");
    c.sigma_range_m = param_double("sigma_range_m");
    c.sigma_bearing_rad = param_double("sigma_bearing_deg") * kDeg;
    c.clutter_per_km2 = param_double("clutter_per_km2");
    c.min_range_m = param_double("min_range_m");
    c.max_range_m = param_double("max_range_m");
    c.cov_floor_m2 = param_double("cov_floor_m2");
    c.noise_scale = param_double("noise_scale");
    c.track_loss = track_loss_param(*this);
    c.false_echoes = false_plots_param(*this);
    if (c.max_range_m <= c.min_range_m)
      throw ConfigError("parameter 'max_range_m' must exceed 'min_range_m'");
    c.seed = seed();
    period_ns_ = int64_t(param_double("period_s") * 1e9);
    sim_ = std::make_unique<PlotSimulator>(c);
  }

  void on_input(uint32_t port, const void* msg) override {
    if (port == 0) {
      nav_.add(*static_cast<const pel_nav_state_t*>(msg));
      return;
    }
    const auto& gt = *static_cast<const pel_ground_truth_t*>(msg);
    truth_ns_ = gt.header.stamp_ns;
    bool own_found = false;
    targets_ = targets_from_truth(gt, &own_found, &truth_own_);
    have_truth_ = true;
    have_truth_own_ |= own_found;
  }

  void step(int64_t now) override {
    if (!started_) {
      next_scan_ = now + period_ns_;  // the first scan needs a full revolution
      started_ = true;
    }
    if (now < next_scan_ || !have_truth_) return;
    next_scan_ += period_ns_ * (1 + (now - next_scan_) / period_ns_);
    Pose own;
    if (!nav_.pose_at(now, own)) {
      if (!have_truth_own_) return;
      own = truth_own_.at(now);
    }
    // Bring the truth to the scan time (it may be up to one sim tick old).
    std::vector<SimTarget> at_now = targets_;
    const double dt = double(now - truth_ns_) * 1e-9;
    for (auto& t : at_now) t.north_m += t.v_north_mps * dt, t.east_m += t.v_east_mps * dt;
    auto plots = sim_->scan(now, own, at_now);
    publish(0, plots_message(now, scan_++, double(period_ns_) * 1e-9, sim_->config().max_range_m,
                             plots, storage_));
  }

 private:
  std::unique_ptr<PlotSimulator> sim_;
  NavHistory nav_;
  std::vector<SimTarget> targets_;
  OwnMotion truth_own_;
  bool have_truth_ = false, have_truth_own_ = false, started_ = false;
  int64_t truth_ns_ = 0, next_scan_ = 0, period_ns_ = 2'800'000'000;
  uint32_t scan_ = 0;
  std::vector<pel_radar_plot_t> storage_;
};

}  // namespace
PEL_REGISTER_NODE(PlotSimNode);
}  // namespace pelorus::radar_simrad

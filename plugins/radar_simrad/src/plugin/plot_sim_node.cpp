// org.pelorus.radar_simrad.plot_simulator: the fast plot-level radar model.
#include <cmath>

#include "common.hpp"

namespace pelorus::radar_simrad {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

struct PlotSimParams {
  double period_s = 2.8;
  double p_d = 0.9;
  double sigma_range_m = 20.0;
  double sigma_bearing_deg = 2.3;
  double clutter_per_km2 = 0.01;
  double min_range_m = 50.0;
  double max_range_m = 22224.0;
  double cov_floor_m2 = 0.0;
  double noise_scale = 1.0;
};

class PlotSimNode : public Node {
 public:
  static constexpr Input<pel_nav_state_t> nav{"nav", 0, "own ship; else the truth's own ship"};
  static constexpr Input<pel_ground_truth_t> truth{"truth", PEL_PORT_REQUIRED, "vessels"};
  static constexpr Output<pel_radar_plots_t> plots{"plots", "one message per scan"};

  static PluginSpec spec() {
    using P = PlotSimParams;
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
            .input(nav, &PlotSimNode::on_nav)
            .input(truth, &PlotSimNode::on_truth)
            .output(plots)
            .param("period_s", &P::period_s, 0.1, 60.0, "s", "scan period (paper T_r = 2.8 s)")
            .param("p_d", &P::p_d, 0.0, 1.0, "", "detection probability")
            .param("sigma_range_m", &P::sigma_range_m, 0.0, 1000.0, "m", "range noise (paper 20 m)")
            .param("sigma_bearing_deg", &P::sigma_bearing_deg, 0.0, 45.0, "deg",
                   "bearing noise (paper 2.3)")
            .param("clutter_per_km2", &P::clutter_per_km2, 0.0, 100.0, "1/km^2",
                   "false plots per km^2 per scan")
            .param("min_range_m", &P::min_range_m, 0.0, 10000.0, "m", "blind zone")
            .param("max_range_m", &P::max_range_m, 10.0, 200000.0, "m", "range limit (12 NM)")
            .param("cov_floor_m2", &P::cov_floor_m2, 0.0, 1e6, "m^2",
                   "added to the converted covariance diagonal")
            .param("noise_scale", &P::noise_scale, 0.0, 100.0, "",
                   "true measurement noise = noise_scale x sigma (plots still report sigma)");
    return add_robustness_params(s);
  }
  using Node::Node;

  void configure() override {
    const PlotSimParams p = params<PlotSimParams>();
    PlotSimConfig c;
    c.p_d = p.p_d;
    c.sigma_range_m = p.sigma_range_m;
    c.sigma_bearing_rad = p.sigma_bearing_deg * kDeg;
    c.clutter_per_km2 = p.clutter_per_km2;
    c.min_range_m = p.min_range_m;
    c.max_range_m = p.max_range_m;
    c.cov_floor_m2 = p.cov_floor_m2;
    c.noise_scale = p.noise_scale;
    c.track_loss = track_loss_param(*this);
    c.false_echoes = false_plots_param(*this);
    if (c.max_range_m <= c.min_range_m)
      throw ConfigError("parameter 'max_range_m' must exceed 'min_range_m'");
    c.seed = seed();
    period_ns_ = int64_t(p.period_s * 1e9);
    sim_ = std::make_unique<PlotSimulator>(c);
  }

  void on_nav(const pel_nav_state_t& n) { nav_.add(n); }
  void on_truth(const pel_ground_truth_t& gt) {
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
    auto detections = sim_->scan(now, own, at_now);
    publish(plots, plots_message(now, scan_++, double(period_ns_) * 1e-9,
                                 sim_->config().max_range_m, detections, storage_));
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

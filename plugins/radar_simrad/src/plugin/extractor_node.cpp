// org.pelorus.radar_simrad.plot_extractor: RadarSpokes -> RadarPlots once per revolution.
#include <cmath>
#include <stdexcept>

#include "common.hpp"
#include "pelorus/radar_simrad/stream.hpp"
#include "pelorus/radar_simrad/zones.hpp"

namespace pelorus::radar_simrad {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

using Detector = ExtractorConfig::Detector;
using DopplerKeep = ExtractorConfig::DopplerKeep;

struct ExtractorParams {
  Detector detector = Detector::kCaCfar;
  int64_t threshold_level = 8;
  double cfar_guard_m = 60.0;
  double cfar_train_m = 200.0;
  double cfar_offset_levels = 5.0;
  double os_rank = 0.75;
  double min_range_m = 40.0;
  int64_t min_cells = 3;
  double max_extent_range_m = 500.0;
  double sigma_range_m = 20.0;
  double sigma_bearing_deg = 2.3;
  double cov_floor_m2 = 0.0;
  bool use_radar_heading = false;
  std::string scenario, land;
  double land_margin_m = 30.0;
  double land_margin_deg = 3.0;
  double scan_period_s = 2.8;
  bool doppler_split = false;
  DopplerKeep doppler_keep = DopplerKeep::kAll;
  double doppler_min_fraction = 0.3;
  std::string guard_zones, exclusion_zones;
};

class ExtractorNode : public Node {
 public:
  static constexpr Input<pel_radar_spokes_t> spokes{"spokes", PEL_PORT_REQUIRED, "radar video"};
  static constexpr Input<pel_nav_state_t> nav{"nav", 0,
                                              "own-ship pose at each spoke's time (else origin)"};
  static constexpr Output<pel_radar_plots_t> plots{"plots",
                                                   "plots of the last complete revolution"};
  static constexpr Output<pel_radar_plots_t> guard{
      "guard", "guard-zone alarm: the plots inside guard zones, each scan while any is inside"};

  static PluginSpec spec() {
    using P = ExtractorParams;
    return PluginSpec("org.pelorus.radar_simrad.plot_extractor", PEL_KIND_SENSOR_PROCESSING)
        .name("Radar plot extraction")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "CFAR/threshold detection, main-bang and land masking, connected components across "
            "spokes, centroid plots with the paper's polar noise converted to NED. Publishes "
            "once per revolution (trigger: spokes).")
        .input(spokes, &ExtractorNode::on_spokes)
        .input(nav, &ExtractorNode::on_nav)
        .output(plots)
        .output(guard)
        .choice("detector", &P::detector,
                {{"ca_cfar", Detector::kCaCfar},
                 {"os_cfar", Detector::kOsCfar},
                 {"threshold", Detector::kThreshold}},
                "ca_cfar, os_cfar or threshold")
        .param("threshold_level", &P::threshold_level, 1, 15, "",
               "4-bit level a cell must reach (also CFAR floor)")
        .param("cfar_guard_m", &P::cfar_guard_m, 0.0, 5000.0, "m", "guard window each side")
        .param("cfar_train_m", &P::cfar_train_m, 1.0, 10000.0, "m", "training window each side")
        .param("cfar_offset_levels", &P::cfar_offset_levels, 0.0, 15.0, "",
               "log-CFAR margin over the noise estimate")
        .param("os_rank", &P::os_rank, 0.0, 1.0, "", "OS-CFAR quantile")
        .param("min_range_m", &P::min_range_m, 0.0, 5000.0, "m", "main-bang blanking")
        .param("min_cells", &P::min_cells, 1, 1000000, "", "smallest blob")
        .param("max_extent_range_m", &P::max_extent_range_m, 1.0, 1e6, "m",
               "longest blob along the beam")
        .param("sigma_range_m", &P::sigma_range_m, 0.1, 1000.0, "m",
               "plot range noise (paper 20 m)")
        .param("sigma_bearing_deg", &P::sigma_bearing_deg, 0.01, 45.0, "deg",
               "plot bearing noise (paper 2.3)")
        .param("cov_floor_m2", &P::cov_floor_m2, 0.0, 1e6, "m^2",
               "added to the converted covariance diagonal")
        .param("use_radar_heading", &P::use_radar_heading,
               "bearing from the spoke's heading field when valid (else nav heading + angle)")
        .path("scenario", &P::scenario, false, "scenario file: its land areas are masked")
        .yaml("land", &P::land, false, "extra land polygons to mask: [[[n, e], ...], ...]")
        .param("land_margin_m", &P::land_margin_m, 0.0, 10000.0, "m", "mask this close to land too")
        .param("land_margin_deg", &P::land_margin_deg, 0.0, 30.0, "deg",
               "mask this far in bearing from land too (beam smear)")
        .param("scan_period_s", &P::scan_period_s, 0.1, 60.0, "s",
               "nominal revolution time (for the message)")
        .param("doppler_split", &P::doppler_split,
               "HALO Doppler: never join Doppler-marked and unmarked cells into one plot")
        .choice("doppler_keep", &P::doppler_keep,
                {{"all", DopplerKeep::kAll},
                 {"moving", DopplerKeep::kMoving},
                 {"static", DopplerKeep::kStatic}},
                "HALO Doppler: all, moving (drop static plots) or static (drop moving)")
        .param("doppler_min_fraction", &P::doppler_min_fraction, 0.0, 1.0, "",
               "share of a plot's cells that must be Doppler-marked for a moving class")
        .yaml("guard_zones", &P::guard_zones, false,
              "alarm sectors: [{name, range_m: [min, max], bearing_deg: [from, to], "
              "bearing: relative|true, acquire: bool}, ...]")
        .yaml("exclusion_zones", &P::exclusion_zones, false,
              "plots dropped inside: sectors as guard_zones, or {rect_ned: [n0, n1, e0, "
              "e1]} / {rect_ship: [x0, x1, y0, y1]} (m)");
  }
  using Node::Node;

  void configure() override {
    const ExtractorParams p = params<ExtractorParams>();
    ExtractorConfig c;
    c.detector = p.detector;
    c.threshold = int(p.threshold_level) * 17;
    c.cfar_guard_m = p.cfar_guard_m;
    c.cfar_train_m = p.cfar_train_m;
    c.cfar_offset = p.cfar_offset_levels * 17;
    c.os_rank = p.os_rank;
    c.min_range_m = p.min_range_m;
    c.min_cells = uint32_t(p.min_cells);
    c.max_extent_range_m = p.max_extent_range_m;
    c.sigma_range_m = p.sigma_range_m;
    c.sigma_bearing_rad = p.sigma_bearing_deg * kDeg;
    c.cov_floor_m2 = p.cov_floor_m2;
    c.land = load_land(p.scenario, p.land);
    c.land_margin_m = p.land_margin_m;
    c.land_margin_rad = p.land_margin_deg * kDeg;
    c.doppler_keep = p.doppler_keep;
    c.doppler_split = p.doppler_split;
    c.doppler_min_fraction = p.doppler_min_fraction;
    try {
      guard_ = parse_zones(p.guard_zones, true);
    } catch (const std::exception& e) {
      throw ConfigError(std::string("parameter 'guard_zones': ") + e.what());
    }
    try {
      exclusion_ = parse_zones(p.exclusion_zones, false);
    } catch (const std::exception& e) {
      throw ConfigError(std::string("parameter 'exclusion_zones': ") + e.what());
    }
    alarm_.assign(guard_.size(), false);
    use_radar_heading_ = p.use_radar_heading;
    period_ = p.scan_period_s;
    ex_ = std::make_unique<PlotExtractor>(c);
  }

  void on_nav(const pel_nav_state_t& n) { nav_.add(n); }

  void on_spokes(const pel_radar_spokes_t& m) {
    const uint32_t n_rev = m.spokes_per_revolution ? m.spokes_per_revolution : 2048;
    if (!revs_ || n_rev != n_rev_) {
      if (revs_) pending_.clear();
      n_rev_ = n_rev;
      revs_ = std::make_unique<RevolutionTracker>(n_rev);
      ex_ = std::make_unique<PlotExtractor>(ex_->config(), n_rev);
    }
    const auto* samples = static_cast<const uint8_t*>(m.samples.data);
    const uint32_t n_samples = m.samples.data ? m.samples.count : 0;
    if (m.samples.data && m.samples.stride != 1)
      throw Error("RadarSpokes samples stride must be 1");
    for (const pel_radar_spoke_t& s : Span<pel_radar_spoke_t>(m.spokes)) {
      // A spoke whose samples lie outside the span is a producer bug: skip, count, say so.
      if (uint64_t(s.sample_offset) + s.sample_count > n_samples || !std::isfinite(s.range_m)) {
        if (bad_spokes_++ < 5)
          log_warn("spoke with samples outside the message or bad range skipped");
        continue;
      }
      if (revs_->add(s.angle_index, s.stamp_ns) && seen_) flush();
      seen_ = true;
      last_stamp_ = s.stamp_ns;
      SpokeData d;
      d.stamp_ns = s.stamp_ns;
      d.index = s.angle_index;
      d.range_m = s.range_m;
      d.samples = samples + s.sample_offset;
      d.count = s.sample_count;
      if (s.flags & kSpokeFlagDoppler) {
        d.doppler = (s.flags & kSpokeFlagDopplerApproachingOnly) ? DopplerMode::kApproaching
                                                                 : DopplerMode::kBoth;
        d.doppler_speed_cms = speed_from_flags(s.flags);
      }
      Pose pose;
      const bool have_nav = nav_.pose_at(s.stamp_ns, pose);
      if (!have_nav && !warned_nav_) {
        warned_nav_ = true;
        log_warn("no navigation yet: plots are relative to the origin");
      }
      d.pose = pose;
      if ((use_radar_heading_ || !have_nav) && (s.flags & PEL_SPOKE_HEADING_VALID))
        d.bearing_rad = s.bearing_rad;
      else
        d.bearing_rad = wrap_2pi(pose.heading_rad + s.angle_rad);
      max_range_ = s.range_m;
      ex_->add_spoke(d);
    }
  }

  void step(int64_t) override {
    // Publishing happens in step so that a triggered node publishes right after its input.
    for (auto& p : pending_) {
      auto m = plots_message(p.stamp, p.scan, period_, p.max_range, p.plots, storage_);
      publish(plots, m);
      if (!p.guard.empty()) {
        auto g = plots_message(p.stamp, p.scan, period_, p.max_range, p.guard, storage_);
        publish(guard, g);
      }
    }
    pending_.clear();
  }

 private:
  void flush() {
    Pending p;
    p.plots = ex_->finish_revolution();
    if (!guard_.empty() || !exclusion_.empty()) apply_zones(p);
    p.stamp = last_stamp_;
    p.scan = scan_++;
    p.max_range = max_range_;
    pending_.push_back(std::move(p));
  }
  struct Pending {
    std::vector<Plot> plots, guard;
    int64_t stamp = 0;
    uint32_t scan = 0;
    double max_range = 0;
  };
  double heading_at(int64_t t) const {
    Pose pose;
    return nav_.pose_at(t, pose) ? pose.heading_rad : 0.0;
  }
  void apply_zones(Pending& p) {
    std::vector<Plot> kept;
    std::vector<bool> inside(guard_.size(), false);
    for (Plot& q : p.plots) {
      const double h = heading_at(q.stamp_ns);
      bool drop = false;
      for (const Zone& z : exclusion_) drop = drop || zone_contains(z, q, h);
      if (drop) {
        ++excluded_;
        continue;
      }
      bool in_guard = false;
      for (size_t i = 0; i < guard_.size(); ++i) {
        if (!zone_contains(guard_[i], q, h)) continue;
        inside[i] = true;
        in_guard = true;
        if (guard_[i].acquire) q.flags |= kPlotFlagGuardZone;
      }
      if (in_guard) p.guard.push_back(q);
      kept.push_back(q);
    }
    p.plots = std::move(kept);
    for (size_t i = 0; i < guard_.size(); ++i) {
      if (inside[i] && !alarm_[i])
        log_warn("guard zone '" + guard_[i].name + "': alarm, target inside (scan " +
                 std::to_string(p.scan) + ")");
      if (!inside[i] && alarm_[i])
        log_info("guard zone '" + guard_[i].name + "': clear (scan " + std::to_string(p.scan) +
                 ")");
      alarm_[i] = inside[i];
    }
  }
  std::vector<Zone> guard_, exclusion_;
  std::vector<bool> alarm_;
  uint64_t excluded_ = 0;
  std::unique_ptr<PlotExtractor> ex_;
  std::unique_ptr<RevolutionTracker> revs_;
  uint32_t n_rev_ = 0;
  NavHistory nav_;
  bool use_radar_heading_ = false, warned_nav_ = false, seen_ = false;
  double period_ = 2.8, max_range_ = 0;
  int64_t last_stamp_ = 0;
  uint32_t scan_ = 0;
  uint64_t bad_spokes_ = 0;
  std::vector<Pending> pending_;
  std::vector<pel_radar_plot_t> storage_;
};

}  // namespace
PEL_REGISTER_NODE(ExtractorNode);
}  // namespace pelorus::radar_simrad

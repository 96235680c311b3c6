// Closed-loop-free simulation harness: the plot-level Simrad 4G model of plugins/radar_simrad
// (PlotSimulator) feeding the IPDA core directly, without the host, so that simulation tests,
// the IMO MSC.192(79) accuracy tool and the capacity benchmark share one definition of "own
// ship + constant-velocity targets seen by the simulated radar". Own ship and targets move on
// straight lines (NED, m, m/s); the radar scans every `period_s`.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "pelorus/ipda/eval_config.hpp"
#include "pelorus/ipda/tracker.hpp"
#include "pelorus/radar_simrad/radar_sim.hpp"

namespace pelorus::ipda::sim {

struct Mover {
  double north = 0, east = 0, vn = 0, ve = 0;
  double length = 20, width = 6;
  Mover at(double t) const {
    Mover m = *this;
    m.north += vn * t;
    m.east += ve * t;
    return m;
  }
};

// The committed parameter set for the simulated radar (configs/tracking/simrad4g-sim.yaml).
inline TrackerParams simrad4g_params(const std::string& path) {
  EvalConfig cfg;
  std::string err;
  if (!load_eval_config(path, true, &cfg, &err)) throw std::runtime_error(err);
  return cfg.tracker;
}

// Converts a radar_simrad plot (its own struct) into the tracker's plot.
inline Plot to_tracker_plot(const radar_simrad::Plot& p) {
  Plot q;
  q.north = p.north_m;
  q.east = p.east_m;
  q.sensor_north = p.sensor_north_m;
  q.sensor_east = p.sensor_east_m;
  q.sigma_range = p.sigma_range_m;
  q.sigma_bearing = p.sigma_bearing_rad;
  for (int i = 0; i < 4; ++i) q.cov_ne[i] = p.cov_ne[i];
  return q;
}

class Runner {
 public:
  Runner(const TrackerParams& tp, const radar_simrad::PlotSimConfig& rc, Mover own,
         std::vector<Mover> targets, double period_s = 2.8)
      : tracker_(tp), radar_(rc), own_(own), targets_(std::move(targets)), period_(period_s) {}

  // Runs one scan (scan k at t = (k + 1) * period) and returns the tracker's answer.
  const ScanResult& step() {
    const double t = static_cast<double>(++k_) * period_;
    now_s_ = t;
    const Mover o = own_.at(t);
    radar_simrad::Pose pose{o.north, o.east, std::atan2(o.ve, o.vn)};
    sim_targets_.clear();
    for (size_t i = 0; i < targets_.size(); ++i) {
      const Mover m = targets_[i].at(t);
      radar_simrad::SimTarget st;
      st.id = static_cast<uint32_t>(i + 1);
      st.north_m = m.north;
      st.east_m = m.east;
      st.heading_rad = std::atan2(m.ve, m.vn);
      st.v_north_mps = m.vn;
      st.v_east_mps = m.ve;
      st.length_m = m.length;
      st.width_m = m.width;
      sim_targets_.push_back(st);
    }
    const auto stamp = static_cast<int64_t>(std::llround(t * 1e9));
    Scan scan;
    scan.stamp_ns = stamp;
    for (const auto& p : radar_.scan(stamp, pose, sim_targets_)) {
      scan.plots.push_back(to_tracker_plot(p));
    }
    last_plots_ = scan.plots.size();
    result_ = tracker_.process(scan);
    return result_;
  }
  double now_s() const { return now_s_; }
  Mover own_now() const { return own_.at(now_s_); }
  Mover target_now(size_t i) const { return targets_[i].at(now_s_); }
  size_t last_plots() const { return last_plots_; }

 private:
  Tracker tracker_;
  radar_simrad::PlotSimulator radar_;
  Mover own_;
  std::vector<Mover> targets_;
  double period_;
  uint64_t k_ = 0;
  double now_s_ = 0;
  size_t last_plots_ = 0;
  std::vector<radar_simrad::SimTarget> sim_targets_;
  ScanResult result_;
};

// The confirmed track nearest to `at` within `max_m`, or nullptr.
inline const TrackEstimate* nearest(const std::vector<TrackEstimate>& v, const Mover& at,
                                    double max_m) {
  const TrackEstimate* best = nullptr;
  double bd = max_m;
  for (const auto& e : v) {
    const double d = std::hypot(e.x(0) - at.north, e.x(2) - at.east);
    if (d <= bd) {
      bd = d;
      best = &e;
    }
  }
  return best;
}

}  // namespace pelorus::ipda::sim

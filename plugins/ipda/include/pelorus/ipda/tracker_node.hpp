// The tracker node of the IPDA family, shared by the plugins whose core
// derives from pelorus::ipda::Tracker (org.pelorus.ipda, org.pelorus.jipda):
// the same ports, message conversion, parameters and logging, so that one
// tracker replaces the other by its `plugin:` line. Traits name the plugin,
// add its own parameters and build its core. Include only from plugin sources
// (it needs the SDK).
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <pelorus/sdk/kinds.hpp>
#include <string>
#include <vector>

#include "pelorus/ipda/params.hpp"
#include "pelorus/ipda/tracker.hpp"

namespace pelorus::ipda {

inline std::string tracker_num_text(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Tracks message order (north, east, v_north, v_east) from the paper's
// (p_N, v_N, p_E, v_E).
constexpr int kOutIndex[4] = {0, 2, 1, 3};

inline pel_track_t to_abi(const TrackEstimate& e) {
  pel_track_t t{};
  t.id = e.id;
  t.status = e.status == TrackStatus::kConfirmed    ? PEL_TRACK_CONFIRMED
             : e.status == TrackStatus::kTerminated ? PEL_TRACK_TERMINATED
                                                    : PEL_TRACK_PRELIMINARY;
  for (int i = 0; i < 4; ++i) {
    t.state[i] = e.x(kOutIndex[i]);
    for (int j = 0; j < 4; ++j) t.cov[i * 4 + j] = e.P(kOutIndex[i], kOutIndex[j]);
  }
  t.existence = e.existence;
  t.speed_mps = std::hypot(e.x(1), e.x(3));
  t.course_rad = std::atan2(e.x(3), e.x(1));
  t.first_stamp_ns = e.first_stamp_ns;
  t.last_update_ns = e.last_update_ns;
  t.length_m = 0.0;
  return t;
}

// The '|'-separated allowed values of a string parameter of the table.
inline std::vector<std::string> tracker_param_choices(const char* choices) {
  std::vector<std::string> out;
  const std::string c = choices ? choices : "";
  for (size_t start = 0; start <= c.size();) {
    size_t end = c.find('|', start);
    if (end == std::string::npos) end = c.size();
    out.push_back(c.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

// A string parameter of the table as a choice. PluginSpec::param_choice takes the values
// as an initializer list; the table's lists are short.
inline void add_choice(PluginSpec& s, const ParamInfo& p) {
  const std::vector<std::string> c = tracker_param_choices(p.choices);
  const std::string what = std::string(p.description) + " (one of " + p.choices + ")";
  switch (c.size()) {
    case 2:
      s.param_choice(p.name, p.default_text, {c[0].c_str(), c[1].c_str()}, what);
      return;
    case 3:
      s.param_choice(p.name, p.default_text, {c[0].c_str(), c[1].c_str(), c[2].c_str()}, what);
      return;
    default:
      throw Error(std::string("tracker parameter '") + p.name + "': 2 or 3 choices expected");
  }
}

// The node's own parameters (the tracker's come from tracker_param_table()).
struct TrackerNodeConfig {
  bool sensor_from_nav = false;
  int64_t max_logged_rejections = 20;
};

template <class Traits>
class TrackerNode : public pelorus::Tracker {
 public:
  static constexpr Output<pel_tracks_t> preliminary{"preliminary", "preliminary tracks (debug)"};

  static PluginSpec spec() {
    PluginSpec s = base_spec(Traits::kId);
    s.name(Traits::kName);
    s.vendor("Pelorus").version("1.0.0");
    s.description(Traits::kDescription);
    s.describe("plots", "radar plots of one scan (trigger this node on it)")
        .describe("nav", "own ship; used as antenna position if sensor_from_nav")
        .describe("tracks",
                  "confirmed tracks, plus one TERMINATED entry per confirmed track "
                  "that ended in this scan")
        .output(preliminary);
    // The table is the tracker's one definition of its parameters (also read by the
    // tracking YAML loader), so they are declared from it rather than bound one by one.
    for (const ParamInfo& p : tracker_param_table()) {
      switch (p.type) {
        case ParamType::kDouble:
          s.param_double(p.name, std::strtod(p.default_text, nullptr), p.min, p.max, p.unit,
                         p.description);
          break;
        case ParamType::kInt:
          s.param_int(p.name, std::strtoll(p.default_text, nullptr, 10),
                      static_cast<int64_t>(p.min), static_cast<int64_t>(p.max), p.description);
          break;
        case ParamType::kBool:
          s.param_bool(p.name, std::string(p.default_text) == "true", p.description);
          break;
        case ParamType::kString:
          add_choice(s, p);
          break;
      }
    }
    s.param("sensor_from_nav", &TrackerNodeConfig::sensor_from_nav,
            "replace each plot's antenna position by the latest NavState position");
    s.param("max_logged_rejections", &TrackerNodeConfig::max_logged_rejections, 0, 1000000, "",
            "rejection messages logged per scan before they are only counted");
    Traits::extra_params(s);
    return s;
  }
  using pelorus::Tracker::Tracker;

  void configure() override {
    TrackerParams p;
    for (const ParamInfo& info : tracker_param_table()) {
      std::string text;
      switch (info.type) {
        case ParamType::kDouble:
          text = tracker_num_text(param_double(info.name));
          break;
        case ParamType::kInt:
          text = std::to_string(param_int(info.name));
          break;
        case ParamType::kBool:
          text = param_bool(info.name) ? "true" : "false";
          break;
        case ParamType::kString:
          text = param_string(info.name);
          break;
      }
      const std::string err = set_tracker_param(p, info.name, text);
      if (!err.empty()) throw ConfigError(err);
    }
    const std::string err = validate_tracker_params(p);
    if (!err.empty()) throw ConfigError(err);
    tracker_ = Traits::make(p, *this);
    const TrackerNodeConfig c = params<TrackerNodeConfig>();
    sensor_from_nav_ = c.sensor_from_nav;
    max_logged_ = static_cast<size_t>(c.max_logged_rejections);
  }

  void on_nav(const pel_nav_state_t& nav) override {
    if ((nav.valid & PEL_NAV_VALID_POSITION) && std::isfinite(nav.north_m) &&
        std::isfinite(nav.east_m)) {
      nav_north_ = nav.north_m;
      nav_east_ = nav.east_m;
      have_nav_ = true;
    }
  }

  void on_plots(const pel_radar_plots_t& msg) override {
    pending_.stamp_ns = msg.header.stamp_ns;
    pending_scan_ = msg.scan;
    pending_.plots.clear();
    const Span<pel_radar_plot_t> plots(msg.plots);
    pending_.plots.reserve(plots.size());
    for (uint32_t i = 0; i < plots.size(); ++i) {
      const pel_radar_plot_t rp = plots[i];
      Plot p;
      p.north = rp.north_m;
      p.east = rp.east_m;
      p.sensor_north = rp.sensor_north_m;
      p.sensor_east = rp.sensor_east_m;
      if (sensor_from_nav_ && have_nav_) {
        p.sensor_north = nav_north_;
        p.sensor_east = nav_east_;
      }
      p.sigma_range = rp.sigma_range_m;
      p.sigma_bearing = rp.sigma_bearing_rad;
      for (int k = 0; k < 4; ++k) p.cov_ne[k] = rp.cov_ne[k];
      pending_.plots.push_back(p);
    }
    have_pending_ = true;
  }

  void step(int64_t) override {
    if (!have_pending_) return;
    have_pending_ = false;
    const ScanResult r = tracker_->process(pending_);
    size_t logged = 0;
    for (const std::string& why : r.rejections) {
      if (logged++ < max_logged_) log_warn("scan " + std::to_string(pending_scan_) + ": " + why);
    }
    if (r.rejections.size() > max_logged_) {
      log_warn("scan " + std::to_string(pending_scan_) + ": " +
               std::to_string(r.rejections.size() - max_logged_) + " more rejections not logged");
    }
    out_.clear();
    for (const auto& t : r.confirmed) out_.push_back(to_abi(t));
    for (const auto& t : r.terminated) out_.push_back(to_abi(t));
    auto msg = make_message<pel_tracks_t>(pending_.stamp_ns);
    msg.scan = pending_scan_;
    msg.tracks = make_span(out_);
    publish(out::tracks, msg);
    prelim_.clear();
    for (const auto& t : r.preliminary) prelim_.push_back(to_abi(t));
    auto pm = make_message<pel_tracks_t>(pending_.stamp_ns);
    pm.scan = pending_scan_;
    pm.tracks = make_span(prelim_);
    publish(preliminary, pm);
  }

 private:
  std::unique_ptr<ipda::Tracker> tracker_;
  Scan pending_;
  uint32_t pending_scan_ = 0;
  bool have_pending_ = false;
  bool sensor_from_nav_ = false;
  bool have_nav_ = false;
  double nav_north_ = 0.0, nav_east_ = 0.0;
  size_t max_logged_ = 20;
  std::vector<pel_track_t> out_, prelim_;
};

}  // namespace pelorus::ipda

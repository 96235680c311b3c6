// org.pelorus.obstacle_manager: the SDK face of the obstacle manager core.
//
// Converts Tracks / GroundTruth messages into measurements, keeps the own
// position from NavState for optional range gating, and publishes the managed
// list on every step (periodic or triggered by the tracks input). Optionally
// (`scenario`), tracks on the scenario's charted land are not obstacles: a
// track there is a land echo or static clutter the chart explains, not a vessel.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <pelorus/scenario/geometry.hpp>
#include <pelorus/scenario/loader.hpp>
#include <pelorus/sdk/kinds.hpp>
#include <set>
#include <stdexcept>
#include <vector>

#include "pelorus/obstacle_manager/obstacle_manager.hpp"

namespace pelorus::obstacle_manager {
namespace {

// Parameters of the plugin beyond the core's Config (which is bound as it is).
struct LandMask {
  std::string scenario;  // empty: no land mask
  double land_margin_m = 0.0;
};

class ObstacleManagerNode : public ::pelorus::ObstacleManager {
 public:
  static PluginSpec spec() {
    return base_spec("org.pelorus.obstacle_manager")
        .name("Obstacle manager (Kufoalor et al. 2019, Sec. III-E)")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Keeps its own obstacle list keyed by track id, Kalman-smoothed, predicted open loop "
            "while lost, with the track-loss factor l_i = T_s / t_lost^q_l")
        .describe("tracks", "tracker output (confirmed + terminated tracks)")
        .describe("truth", "simulator ground truth; every vessel but the own ship")
        .describe("nav", "own ship, only for max_range_m gating")
        .describe("obstacles", "managed obstacle list, sorted by (source, id)")
        .param("t_min_track_s", &Config::t_min_track_s, 0, 3600, "s",
               "terminated tracks younger than this are dropped at once")
        .param("t_lost_max_s", &Config::t_lost_max_s, 0, 3600, "s",
               "lost obstacles are dropped after this long")
        .param("sample_time_s", &Config::sample_time_s, 0.01, 600, "s", "T_s of eq. (4)")
        .param("q_l", &Config::q_l, 1, 10, "", "exponent q_l of eq. (4)")
        .param("max_position_sigma_m", &Config::max_position_sigma_m, 0.1, 1e5, "m",
               "lost obstacles are dropped once their position sigma exceeds this")
        .param("default_length_m", &Config::default_length_m, 0.1, 1000, "m",
               "L_i when the source has no length")
        .param("default_width_m", &Config::default_width_m, 0.1, 1000, "m", "width default")
        .param("use_source_length", &Config::use_source_length,
               "take L_i from the track/truth length when positive")
        .param("meas_sigma_pos_m", &Config::meas_sigma_pos_m, 0.01, 1e4, "m",
               "KF measurement sigma, position (deliberately high)")
        .param("meas_sigma_vel_mps", &Config::meas_sigma_vel_mps, 0.001, 100, "m/s",
               "KF measurement sigma, velocity (deliberately high)")
        .param("accel_sigma_mps2", &Config::accel_sigma_mps2, 1e-4, 10, "m/s^2",
               "KF white-acceleration process noise")
        .param("init_sigma_pos_m", &Config::init_sigma_pos_m, 0.01, 1e4, "m", "initial P")
        .param("init_sigma_vel_mps", &Config::init_sigma_vel_mps, 0.001, 100, "m/s", "initial P")
        .param("max_speed_mps", &Config::max_speed_mps, 0.1, 1000, "m/s",
               "faster measurements are rejected")
        .param("jump_gate_m", &Config::jump_gate_m, 1, 1e5, "m",
               "a larger position jump restarts the obstacle (id reused)")
        .param("jump_gate_sigmas", &Config::jump_gate_sigmas, 0.1, 100, "",
               "... or this many innovation sigmas, whichever is larger")
        .param("max_range_m", &Config::max_range_m, 0, 1e6, "m",
               "ignore measurements farther from the own ship (0 = off)")
        .path("scenario", &LandMask::scenario, false,
              "scenario file: tracks on its land polygons (graph frame) are ignored")
        .param("land_margin_m", &LandMask::land_margin_m, 0, 1e4, "m",
               "ignore tracks this close to land too (with `scenario`)");
  }

  using ::pelorus::ObstacleManager::ObstacleManager;

  void configure() override {
    const Config c = params<Config>();
    const LandMask mask = params<LandMask>();
    land_margin_m_ = mask.land_margin_m;
    land_.clear();
    if (!mask.scenario.empty()) {
      try {
        for (auto& a : scenario::load_scenario(mask.scenario).areas)
          if (a.type == scenario::AreaType::kLand) land_.push_back(std::move(a.vertices));
      } catch (const std::exception& e) {
        throw ConfigError("parameter 'scenario': " + std::string(e.what()));
      }
    }
    try {
      mgr_ = std::make_unique<obstacle_manager::ObstacleManager>(
          c, [this](Severity s, const std::string& m) {
            if (s == Severity::kWarn)
              log_warn(m);
            else
              log_debug(m);
          });
    } catch (const std::invalid_argument& e) {
      throw ConfigError(e.what());
    }
  }

  bool on_land(double n, double e) const {
    const scenario::PointNE p{n, e};
    for (const auto& poly : land_) {
      if (scenario::point_in_polygon(poly, p)) return true;
      if (land_margin_m_ > 0)
        for (size_t i = 0; i < poly.size(); ++i)
          if (scenario::distance_to_segment(p, poly[i], poly[(i + 1) % poly.size()]) <=
              land_margin_m_)
            return true;
    }
    return false;
  }

  void activate() override { tracks_were_up_ = input_connected(in::tracks); }

  void on_tracks(const pel_tracks_t& t) override {
    Span<pel_track_t> tracks(t.tracks);
    scan_.clear();
    for (uint32_t i = 0; i < tracks.size(); ++i) {
      const pel_track_t tr = tracks[i];
      // Preliminary tracks are internal to the tracker (paper Sec. II-A).
      if (tr.status == PEL_TRACK_PRELIMINARY) continue;
      if (tr.status != PEL_TRACK_CONFIRMED && tr.status != PEL_TRACK_TERMINATED) {
        log_warn("track " + std::to_string(tr.id) + " has unknown status " +
                 std::to_string(tr.status) + ": ignored");
        continue;
      }
      if (on_land(tr.state[0], tr.state[1])) {
        if (masked_ids_.insert(tr.id).second)
          log_debug("track " + std::to_string(tr.id) + " is on charted land: ignored");
        continue;
      }
      Measurement m;
      m.id = tr.id;
      m.north_m = tr.state[0];
      m.east_m = tr.state[1];
      m.v_north_mps = tr.state[2];
      m.v_east_mps = tr.state[3];
      m.length_m = tr.length_m;
      m.first_stamp_ns = tr.first_stamp_ns;
      m.stamp_ns = t.header.stamp_ns;
      m.terminated = tr.status == PEL_TRACK_TERMINATED;
      scan_.push_back(m);
    }
    mgr_->update(Source::kTrack, t.header.stamp_ns, scan_, true);
  }

  void on_truth(const pel_ground_truth_t& g) override {
    Span<pel_vessel_truth_t> vessels(g.vessels);
    scan_.clear();
    for (uint32_t i = 0; i < vessels.size(); ++i) {
      const pel_vessel_truth_t v = vessels[i];
      if (v.flags & PEL_VESSEL_OWN_SHIP) continue;
      Measurement m;
      m.id = v.id;
      m.north_m = v.north_m;
      m.east_m = v.east_m;
      m.v_north_mps = v.v_north_mps;
      m.v_east_mps = v.v_east_mps;
      m.length_m = v.length_m;
      m.width_m = v.width_m;
      m.stamp_ns = g.header.stamp_ns;
      scan_.push_back(m);
    }
    mgr_->update(Source::kTruth, g.header.stamp_ns, scan_, true);
  }

  void on_nav(const pel_nav_state_t& n) override {
    if (n.valid & PEL_NAV_VALID_POSITION) mgr_->set_own_position(n.north_m, n.east_m);
  }

  void step(int64_t now_ns) override {
    // A tracker in another process can vanish (link cut, process died): the
    // host then reports the input as disconnected. Its tracks are treated as
    // lost once (predicted open loop, loss factor, dropped after t_lost_max_s);
    // the next scan from a returning tracker regains them.
    const bool tracks_up = input_connected(in::tracks);
    if (tracks_were_up_ && !tracks_up) {
      log_warn("tracker link lost: treating its tracks as lost");
      mgr_->update(Source::kTrack, now_ns, {}, true);
    }
    tracks_were_up_ = tracks_up;
    const auto list = mgr_->obstacles(now_ns);
    out_.clear();
    for (const Obstacle& o : list) {
      pel_obstacle_t p{};
      p.id = o.id;
      p.status = o.lost ? PEL_OBSTACLE_LOST : PEL_OBSTACLE_TRACKED;
      p.source = o.source == Source::kTrack ? PEL_OBSTACLE_SRC_TRACK : PEL_OBSTACLE_SRC_TRUTH;
      p.north_m = o.north_m;
      p.east_m = o.east_m;
      p.v_north_mps = o.v_north_mps;
      p.v_east_mps = o.v_east_mps;
      p.speed_mps = o.speed_mps;
      p.course_rad = o.course_rad;
      p.sigma_speed_mps = o.sigma_speed_mps;
      p.sigma_course_rad = o.sigma_course_rad;
      for (int k = 0; k < 16; ++k) p.cov[k] = o.cov[k];
      p.length_m = o.length_m;
      p.width_m = o.width_m;
      p.age_s = o.age_s;
      p.time_lost_s = o.time_lost_s;
      p.loss_factor = o.loss_factor;
      out_.push_back(p);
    }
    auto msg = make_message<pel_obstacles_t>(now_ns);
    msg.obstacles = make_span(out_);
    publish(out::obstacles, msg);
  }

 private:
  std::vector<std::vector<scenario::PointNE>> land_;
  double land_margin_m_ = 0;
  std::set<uint64_t> masked_ids_;
  std::unique_ptr<obstacle_manager::ObstacleManager> mgr_;
  bool tracks_were_up_ = false;
  std::vector<Measurement> scan_;
  std::vector<pel_obstacle_t> out_;
};

PEL_REGISTER_NODE(ObstacleManagerNode);

}  // namespace
}  // namespace pelorus::obstacle_manager

PEL_PLUGIN_LIBRARY();

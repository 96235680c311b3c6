// org.pelorus.sim_world: the simulated world as a periodic graph node.
//
// Each step integrates the World (own ship + other vessels) up to the graph
// time with fixed substeps `dt` (independent of the node's rate_hz) and then
// publishes the own ship's NavState and the GroundTruth of every vessel. The
// latest ActuatorCommand is held between messages; without one the own ship
// gets zero force. When the scenario's duration is reached the node asks the
// host to stop; at deactivate it logs (and optionally writes as JSON) a
// summary with the distance sailed and the closest approach to each vessel.
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <pelorus/sdk/plugin.hpp>

#include "pelorus/marine/angles.hpp"
#include "pelorus/scenario/loader.hpp"
#include "world.hpp"

namespace pelorus::sim_world {

// The node's parameters; configure() turns them into a WorldConfig (degrees to radians).
struct Params {
  std::string scenario;
  double dt = 0.05;
  bool nav_noise = true;
  std::string own_vessel, default_own_vessel, vessel_dir, summary_out;
  bool stop_at_end = true;
  int64_t perturb_seed = 0;
  bool perturb_geometry = true;
  double perturb_cross_track_m = 40.0;
  double perturb_timing_s = 10.0;
  double perturb_course_deg = 5.0;
  double perturb_speed_frac = 0.10;
  double perturb_own_heading_deg = 5.0;
  double model_mismatch_frac = 0.0;
  double current_max_mps = 0.0;
  bool default_nav_noise = false;
};

class SimWorldNode : public Node {
 public:
  static constexpr Input<pel_actuator_command_t> actuator{
      "actuator", 0, "forces on the own ship (held; zero until the first one)"};
  static constexpr Output<pel_nav_state_t> nav{"nav",
                                               "own-ship navigation solution (noisy if nav_noise)"};
  static constexpr Output<pel_ground_truth_t> truth{
      "truth", "true state of every vessel, own ship id 0 first"};

  static PluginSpec spec() {
    using P = Params;
    return PluginSpec("org.pelorus.sim_world", PEL_KIND_SIMULATOR)
        .name("Simulated world")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Own ship (3-DOF marine model) driven by actuator forces, other vessels per scenario "
            "behaviour, ocean current, seeded navigation noise; publishes nav and ground truth")
        .input(actuator, &SimWorldNode::on_actuator)
        .output(nav)
        .output(truth)
        .path("scenario", &P::scenario, true,
              "scenario file (pelorus.scenario/1 or colav-simulator YAML)")
        .param("dt", &P::dt, 0.001, 1.0, "s", "integration substep, independent of rate_hz")
        .param("nav_noise", &P::nav_noise, "add the scenario's environment.nav_noise to nav")
        .path("own_vessel", &P::own_vessel, false,
              "vessel parameter file for the own ship; overrides the scenario's")
        .path("default_own_vessel", &P::default_own_vessel, false,
              "vessel parameter file for the own ship of scenarios that name none "
              "(colav-simulator files); the scenario's own choice wins")
        .path("vessel_dir", &P::vessel_dir, false,
              "folder of vessel files for colav-simulator model names (configs/vessels)")
        .path("summary_out", &P::summary_out, false, "write the end-of-run summary as JSON here")
        .param("stop_at_end", &P::stop_at_end, "request_stop when the scenario duration is reached")
        .param("perturb_seed", &P::perturb_seed, 0, 2147483647, "",
               "seed k > 0 varies the world within the bounds below (configs/default.yaml: "
               "${seed}, the run seed); 0 = the nominal scenario")
        .param("perturb_geometry", &P::perturb_geometry,
               "with perturb_seed > 0: vary the other vessels and the own start heading")
        .param("perturb_cross_track_m", &P::perturb_cross_track_m, 0.0, 10000.0, "m",
               "bound of each vessel's shift across its course")
        .param("perturb_timing_s", &P::perturb_timing_s, 0.0, 3600.0, "s",
               "bound of the change of the time each vessel reaches its nominal CPA point")
        .param("perturb_course_deg", &P::perturb_course_deg, 0.0, 90.0, "deg",
               "bound of the rotation of each vessel's plan about its nominal CPA point")
        .param("perturb_speed_frac", &P::perturb_speed_frac, 0.0, 0.9, "",
               "bound of the relative change of each vessel's speeds")
        .param("perturb_own_heading_deg", &P::perturb_own_heading_deg, 0.0, 180.0, "deg",
               "bound of the own ship's start heading (and course) offset")
        .param("model_mismatch_frac", &P::model_mismatch_frac, 0.0, 0.9, "",
               "with perturb_seed > 0: bound of the relative change of the simulated "
               "own hull's mass/inertia, damping and thrust (realistic world: 0.15)")
        .param("current_max_mps", &P::current_max_mps, 0.0, 10.0, "m/s",
               "with perturb_seed > 0: an added current of random direction and a "
               "strength uniform up to this (realistic world: 0.3)")
        .param("default_nav_noise", &P::default_nav_noise,
               "scenarios without environment.nav_noise get the paper's Seapath 330+ "
               "accuracy (0.1 m, 0.1 deg heading, 0.02 m/s, 0.05 deg/s, 0.2 deg course)");
  }
  using Node::Node;

  void configure() override {
    const Params p = params<Params>();
    const std::string& path = p.scenario;
    if (path.empty()) throw ConfigError("parameter 'scenario' is required");
    scenario::LoadOptions opt;
    opt.vessel_dir = p.vessel_dir;
    scenario::Scenario s;
    try {
      s = scenario::load_scenario(path, opt);
    } catch (const scenario::ScenarioError& e) {
      throw ConfigError(e.what());
    }
    WorldConfig cfg;
    cfg.dt = p.dt;
    cfg.nav_noise = p.nav_noise;
    cfg.seed = seed();
    cfg.own_vessel_file = p.own_vessel;
    cfg.default_own_vessel_file = p.default_own_vessel;
    constexpr double kDeg = marine::deg2rad(1.0);
    cfg.perturb.seed = uint64_t(p.perturb_seed);
    cfg.perturb.geometry = p.perturb_geometry;
    cfg.perturb.bounds.cross_track_m = p.perturb_cross_track_m;
    cfg.perturb.bounds.timing_s = p.perturb_timing_s;
    cfg.perturb.bounds.course_rad = p.perturb_course_deg * kDeg;
    cfg.perturb.bounds.speed_frac = p.perturb_speed_frac;
    cfg.perturb.bounds.own_heading_rad = p.perturb_own_heading_deg * kDeg;
    cfg.perturb.bounds.mismatch_frac = p.model_mismatch_frac;
    cfg.perturb.bounds.current_max_mps = p.current_max_mps;
    cfg.default_nav_noise = p.default_nav_noise;
    try {
      world_ = std::make_unique<World>(std::move(s), cfg);
    } catch (const std::exception& e) {
      throw ConfigError(path + ": " + e.what());
    }
    summary_out_ = p.summary_out;
    stop_at_end_ = p.stop_at_end;
  }

  void activate() override {
    const auto& sc = world_->scenario();
    log_info("scenario '" + sc.name + "' (" + sc.source_file +
             "): " + std::to_string(sc.vessels.size()) + " other vessel(s), " +
             std::to_string(sc.duration_s) + " s");
    for (const std::string& w : world_->warnings()) log_warn(w);
    const PerturbDraw& d = world_->perturbation();
    if (d.seed != 0)
      log_info("perturbed world, seed " + std::to_string(d.seed) + ": " + d.to_json().dump());
  }

  void on_actuator(const pel_actuator_command_t& message) {
    // Copy no more than both sides know (an older producer sends a shorter struct).
    pel_actuator_command_t cmd{};
    std::memcpy(&cmd, &message, std::min<size_t>(sizeof cmd, message.header.struct_size));
    if (!std::isfinite(cmd.surge_force_n) || !std::isfinite(cmd.sway_force_n) ||
        !std::isfinite(cmd.yaw_moment_nm)) {
      // Keep sailing on the previous command rather than poisoning the state.
      if (!warned_bad_cmd_) log_error("ignoring ActuatorCommand with non-finite force/moment");
      warned_bad_cmd_ = true;
      return;
    }
    world_->set_actuator({cmd.surge_force_n, cmd.sway_force_n, cmd.yaw_moment_nm});
  }

  void step(int64_t now_ns) override {
    // Scenario time starts at the first step: on the wall clock now_ns counts
    // from the Unix epoch, on the simulated clock from 0 (no change there).
    if (t0_ns_ < 0) t0_ns_ = now_ns;
    const double duration = world_->scenario().duration_s;
    world_->advance_to(std::min(double(now_ns - t0_ns_) * 1e-9, duration));
    publish_nav(now_ns);
    publish_truth(now_ns);
    if (world_->finished() && stop_at_end_ && !stop_requested_) {
      stop_requested_ = true;
      request_stop("scenario '" + world_->scenario().name + "' duration reached");
    }
  }

  void deactivate() override {
    if (!world_) return;
    const Summary s = world_->summary();
    log_info(s.to_text());
    if (!summary_out_.empty()) {
      std::ofstream f(summary_out_);
      f << s.to_json();
      if (!f) throw Error("cannot write summary to " + summary_out_);
    }
  }

 private:
  int64_t t0_ns_ = -1;
  void publish_nav(int64_t now_ns) {
    const NavSolution n = world_->nav();
    auto m = make_message<pel_nav_state_t>(now_ns);
    m.valid = PEL_NAV_VALID_POSITION | PEL_NAV_VALID_HEADING | PEL_NAV_VALID_VELOCITY;
    m.north_m = n.north;
    m.east_m = n.east;
    m.heading_rad = n.heading;
    m.surge_mps = n.surge;
    m.sway_mps = n.sway;
    m.yaw_rate_radps = n.yaw_rate;
    m.course_rad = n.course;
    m.speed_mps = n.speed;
    if (n.has_latlon) {
      m.valid |= PEL_NAV_VALID_LATLON;
      m.lat_rad = n.lat;
      m.lon_rad = n.lon;
    }
    publish(nav, m);
  }

  void publish_truth(int64_t now_ns) {
    const std::vector<Truth> t = world_->truth();
    items_.assign(t.size(), pel_vessel_truth_t{});
    for (size_t i = 0; i < t.size(); ++i) {
      pel_vessel_truth_t& v = items_[i];
      v.id = t[i].id;
      v.flags = (t[i].own_ship ? uint32_t(PEL_VESSEL_OWN_SHIP) : 0u) |
                (t[i].cooperating ? uint32_t(PEL_VESSEL_COOPERATING) : 0u);
      v.north_m = t[i].north;
      v.east_m = t[i].east;
      v.heading_rad = t[i].heading;
      v.course_rad = t[i].course;
      v.speed_mps = t[i].speed;
      v.v_north_mps = t[i].v_north;
      v.v_east_mps = t[i].v_east;
      v.yaw_rate_radps = t[i].yaw_rate;
      v.length_m = t[i].length;
      v.width_m = t[i].width;
      std::snprintf(v.name, sizeof v.name, "%s", t[i].name.c_str());
    }
    auto m = make_message<pel_ground_truth_t>(now_ns);
    m.vessels = make_span(items_);
    publish(truth, m);
  }

  std::unique_ptr<World> world_;
  std::vector<pel_vessel_truth_t> items_;
  std::string summary_out_;
  bool stop_at_end_ = true;
  bool stop_requested_ = false;
  bool warned_bad_cmd_ = false;
};

PEL_REGISTER_NODE(SimWorldNode);

}  // namespace pelorus::sim_world

PEL_PLUGIN_LIBRARY();

// org.pelorus.sbmpc: the SDK face of the SB-MPC core.
//
// Caches NavState, Obstacles and GuidanceReference; on every step (periodic at
// 1/T_s) it decides and publishes a ColavCommand (offset mode) and the
// diagnostics. It always publishes a command: when the inputs are missing or
// stale, or the decision fails, it holds the last command for fallback_hold_s and
// then commands 'stop' (speed factor 0, last course offset), see README.
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <pelorus/sdk/kinds.hpp>
#include <string>
#include <vector>

#include "pelorus/marine/angles.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::sbmpc {
namespace {

std::vector<double> to_deg(const std::vector<double>& r) {
  std::vector<double> d;
  for (double v : r) d.push_back(v / kDeg);
  return d;
}

// The parameters that are not members of the core's Params: angles the graph gives in
// degrees (the core works in radians; defaults are the core's) and the node's own settings.
// Every other parameter is bound to its Params member directly.
struct NodeConfig {
  std::string scenario, vessel;
  std::vector<double> course_offsets_deg = to_deg(Params{}.course_offsets_rad);
  double phi_ah_deg = Params{}.phi_ah_rad / kDeg;
  double phi_ot_deg = Params{}.phi_ot_rad / kDeg;
  double phi_ho_deg = Params{}.phi_ho_rad / kDeg;
  double phi_cr_deg = Params{}.phi_cr_rad / kDeg;
  double abaft_beam_deg = Params{}.abaft_beam_rad / kDeg;
  double min_apparent_offset_deg = Params{}.min_apparent_offset_rad / kDeg;
  double chi_br1_deg = Params{}.chi_br1_rad / kDeg;
  double chi_br2_deg = Params{}.chi_br2_rad / kDeg;
  double sigma_chi_max_deg = Params{}.sigma_chi_max_rad / kDeg;
  double los_lookahead_m = 145.0;
  double los_acceptance_radius_m = 20.0;
  double stale_timeout_s = 10.0;
  double fallback_hold_s = 10.0;
  bool report_compute_time = false;
};

class SbmpcNode : public CollisionAvoidance {
 public:
  static PluginSpec spec() {
    return base_spec("org.pelorus.sbmpc")
        .name("SB-MPC collision avoidance (Kufoalor et al. 2019, Sec. III)")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Scenario-based MPC: 13 course offsets x 3 speed factors over 300 s, obstacle "
            "uncertainty branches, COLREGs, transitional, effort and grounding costs")
        .describe("guidance", "chi_d, u_d and the active leg (optional)")
        .describe("colav", "PEL_COLAV_OFFSETS: chi_m, u_m")
        .describe("diagnostics", "cost of every behaviour, per obstacle")
        .path("scenario", &NodeConfig::scenario, false,
              "scenario file: own-ship waypoints (LOS prediction) and land/no-go polygons")
        .path("vessel", &NodeConfig::vessel, false,
              "vessel parameter file; default: the scenario's own ship, else Telemetron")
        .param("sample_time_s", &Params::sample_time_s, 0.1, 60, "s", "T_s")
        .param("horizon_s", &Params::horizon_s, 1, 3600, "s", "T")
        .param("own_dt_s", &Params::own_dt_s, 0.01, 60, "s", "own-ship integration step")
        .param("own_steady_state", &Params::own_steady_state,
               "own-ship prediction: advance analytically once converged (README bound)")
        .param("own_quasi_steady", &Params::own_quasi_steady,
               "LOS own-ship prediction: cross-track convergence advanced kinematically "
               "once the fast states follow the command (README bound)")
        .param("course_offsets_deg", &NodeConfig::course_offsets_deg, -180, 180, "deg",
               "chi_m grid, positive = starboard")
        .param("speed_factors", &Params::speed_factors, 0, 2, "", "u_m grid")
        .param("d_init_m", &Params::d_init_m, 1, 1e5, "m", "activation range")
        .param("d_init_hysteresis_m", &Params::d_init_hysteresis_m, 0, 1e5, "m",
               "deactivate beyond d_init + this")
        .param("d_close_m", &Params::d_close_m, 1, 1e5, "m", "COLREGs/transitional range")
        .param("d_safe_m", &Params::d_safe_m, 1, 1e5, "m", "safety distance (+ L_i/2)")
        .param("k_coll", &Params::k_coll, 0, 1e6, "", "K_coll")
        .param("p", &Params::p, 0, 10, "", "time exponent of the risk")
        .param("q", &Params::q, 0, 20, "", "distance exponent of the risk")
        .param("risk_time_floor_s", &Params::risk_time_floor_s, 0.01, 600, "s", "t floor")
        .param("kappa", &Params::kappa, 0, 1e6, "", "COLREGs weight")
        .param("kappa_tc", &Params::kappa_tc, 0, 1e6, "", "transitional weight")
        .param("phi_ah_deg", &NodeConfig::phi_ah_deg, 0.1, 179.9, "deg", "ahead sector")
        .param("phi_ot_deg", &NodeConfig::phi_ot_deg, 0.1, 179.9, "deg", "overtaking angle")
        .param("phi_ho_deg", &NodeConfig::phi_ho_deg, 0.1, 179.9, "deg", "head-on angle")
        .param("phi_cr_deg", &NodeConfig::phi_cr_deg, 0.1, 179.9, "deg", "crossing angle")
        .param("abaft_beam_deg", &NodeConfig::abaft_beam_deg, 0.1, 179.9, "deg", "Rule 13 sector")
        .param("stand_on_range_m", &Params::stand_on_range_m, 0, 1e5, "m",
               "stand-on (Rule 17) extension while farther than this (0 = off)")
        .param("stand_on_collision_weight", &Params::stand_on_collision_weight, 0, 1, "",
               "collision-cost weight of a give-way obstacle while standing on")
        .param("kappa_so", &Params::kappa_so, 0, 1e6, "", "cost of manoeuvring while standing on")
        .param("stand_on_tcpa_s", &Params::stand_on_tcpa_s, 0, 3600, "s",
               "Rule 17(a)(ii): stand-on ends when CPA < d_safe, range <= "
               "stand_on_range_m and time to CPA <= this")
        .param("stand_on_time_to_dsafe", &Params::stand_on_time_to_dsafe,
               "Rule 17(a)(ii) / action point: time until the range falls below d_safe "
               "(false: time to CPA)")
        .param("give_way_action_tcpa_s", &Params::give_way_action_tcpa_s, 0, 3600, "s",
               "action point for a head-on / crossing-from-starboard vessel: time "
               "limit instead of stand_on_tcpa_s (Rule 16)")
        .param("successor_gate_m", &Params::successor_gate_m, 0, 1e4, "m",
               "a new track this close to a lost/gone one continues its encounter "
               "(role, commitment, single-vessel filter); 0 = off")
        .param("return_direct", &Params::return_direct,
               "after every vessel of a manoeuvre is passed, return to (0, 1) in one "
               "step when that is clear and costs nothing")
        .param("stand_on_no_port", &Params::stand_on_no_port,
               "Rule 17(c): no port alteration for a stand-on-role vessel on the port side")
        .param("overtaken_doubt_band", &Params::overtaken_doubt_band,
               "Rule 13(c) doubt band also for a faster vessel abaft our beam (it then "
               "overtakes us); false: it is crossing")
        .param("doubt_overtaking_starboard", &Params::doubt_overtaking_starboard,
               "Rule 13(c) doubt band toward a vessel on our starboard side: give way to "
               "starboard as in a crossing (Rules 15, 8(b)) instead of the overtaking side")
        .param("passed_on_path", &Params::passed_on_path,
               "a vessel is passed only when keeping to the path stays clear of d_safe_i "
               "(not while we are only turned away from it)")
        .param("course_change_first", &Params::course_change_first,
               "give-way: replace speed-only / small / port actions by an available "
               "readily apparent course change")
        .param("course_change_no_role", &Params::course_change_no_role,
               "course_change_first also for a vessel without a role that makes "
               "keeping course costly (to starboard), unless standing on")
        .param("course_change_slow", &Params::course_change_slow,
               "course_change_first: before a speed-only action, try the readily "
               "apparent course change with the speed reduced to >= 0.5")
        .param("switch_margin", &Params::switch_margin, 0, 1e6, "",
               "hysteresis: keep the previous manoeuvre unless another is cheaper by more")
        .param("commit", &Params::commit, "hold a chosen manoeuvre until the situation changes")
        .param("emergency", &Params::emergency,
               "inside d_safe with the range closing: hard starboard and/or stop")
        .param("action_required", &Params::action_required,
               "inside the Rule 17 action point of a vessel not stood on: choose a plan "
               "that passes it at d_safe if one exists")
        .param("best_aid", &Params::best_aid,
               "Rule 17(b): at an action point that no plan passes at d_safe, take the "
               "plan with the largest CPA")
        .param("best_aid_margin_m", &Params::best_aid_margin_m, 0, 1e4, "m",
               "keep the cost-best plan when its CPA is within this of the largest")
        .param("gate_obstacles_at_d_init", &Params::gate_obstacles_at_d_init,
               "consider an obstacle only once it has been inside d_init")
        .param("k_p", &Params::k_p, 0, 1e6, "", "K_P")
        .param("k_dp", &Params::k_dp, 0, 1e6, "", "K_DP")
        .param("k_chi_sb", &Params::k_chi_sb, 0, 1e6, "", "K_CHI starboard")
        .param("k_chi_p", &Params::k_chi_p, 0, 1e6, "", "K_CHI port")
        .param("k_dchi_sb", &Params::k_dchi_sb, 0, 1e6, "", "K_DCHI to starboard")
        .param("k_dchi_p", &Params::k_dchi_p, 0, 1e6, "", "K_DCHI to port")
        .param("k_apparent", &Params::k_apparent, 0, 1e6, "",
               "extra cost of a first alteration smaller than min_apparent_offset")
        .param("min_apparent_offset_deg", &NodeConfig::min_apparent_offset_deg, 0, 90, "deg",
               "smallest readily apparent first alteration (Rule 8)")
        .param("k_ground", &Params::k_ground, 0, 1e9, "", "grounding weight G")
        .param("d_ground_m", &Params::d_ground_m, 0.1, 1e5, "m", "land safety distance")
        .param("q_ground", &Params::q_ground, 0, 20, "", "grounding distance exponent")
        .param("branches", &Params::branches, 1, 9, "", "obstacle branches: 9 (U x Psi) or 1")
        .param("u_br1_mps", &Params::u_br1_mps, 0, 20, "m/s", "slower branch offset")
        .param("u_br2_mps", &Params::u_br2_mps, 0, 20, "m/s", "faster branch offset")
        .param("chi_br1_deg", &NodeConfig::chi_br1_deg, 0, 89, "deg", "port branch offset")
        .param("chi_br2_deg", &NodeConfig::chi_br2_deg, 0, 89, "deg", "starboard branch offset")
        .param("sigma_u_max_mps", &Params::sigma_u_max_mps, 0, 20, "m/s", "sigma_u limit")
        .param("sigma_chi_max_deg", &NodeConfig::sigma_chi_max_deg, 0, 89, "deg", "sigma_chi limit")
        .param("min_age_s", &Params::min_age_s, 0, 3600, "s",
               "obstacles with younger source tracks are ignored (false-track guard)")
        .param("threads", &Params::threads, 1, 64, "", "behaviours in parallel (bit-identical)")
        .param("los_lookahead_m", &NodeConfig::los_lookahead_m, 1, 1e5, "m",
               "LOS lookahead in the prediction")
        .param("los_acceptance_radius_m", &NodeConfig::los_acceptance_radius_m, 0, 1e5, "m",
               "waypoint switching radius")
        .param("stale_timeout_s", &NodeConfig::stale_timeout_s, 0.1, 3600, "s",
               "nav/obstacles older than this count as missing")
        .param("fallback_hold_s", &NodeConfig::fallback_hold_s, 0, 3600, "s",
               "hold the last command this long before commanding stop")
        .param("report_compute_time", &NodeConfig::report_compute_time,
               "fill diagnostics.compute_time_s with the wall time of each decision "
               "(off by default: it would make simulated recordings differ run to run)");
  }

  using CollisionAvoidance::CollisionAvoidance;

  void configure() override {
    Params p = params<Params>();
    const NodeConfig c = params<NodeConfig>();
    p.course_offsets_rad.clear();
    for (double v : c.course_offsets_deg) p.course_offsets_rad.push_back(v * kDeg);
    p.phi_ah_rad = c.phi_ah_deg * kDeg;
    p.phi_ot_rad = c.phi_ot_deg * kDeg;
    p.phi_ho_rad = c.phi_ho_deg * kDeg;
    p.phi_cr_rad = c.phi_cr_deg * kDeg;
    p.abaft_beam_rad = c.abaft_beam_deg * kDeg;
    p.min_apparent_offset_rad = c.min_apparent_offset_deg * kDeg;
    p.chi_br1_rad = c.chi_br1_deg * kDeg;
    p.chi_br2_rad = c.chi_br2_deg * kDeg;
    p.sigma_chi_max_rad = c.sigma_chi_max_deg * kDeg;
    stale_ns_ = int64_t(c.stale_timeout_s * 1e9);
    hold_ns_ = int64_t(c.fallback_hold_s * 1e9);
    report_compute_time_ = c.report_compute_time;

    marine::VesselParams vessel = marine::telemetron_params();
    std::vector<std::vector<std::array<double, 2>>> polys;
    const std::string& scen = c.scenario;
    const std::string& vfile = c.vessel;
    try {
      if (!scen.empty()) {
        const scenario::Scenario s = scenario::load_scenario(scen);
        // Scenario speeds belong to the leg that STARTS at a waypoint; marine's to the
        // leg that ENDS at it.
        std::vector<marine::Waypoint> wps;
        for (size_t i = 0; i < s.own_mission.size(); ++i) {
          const auto& w = s.own_mission[i];
          const double sp = i == 0 ? w.speed_mps : s.own_mission[i - 1].speed_mps;
          wps.push_back({w.north_m, w.east_m, sp});
        }
        marine::LosParams lp;
        lp.lookahead_m = c.los_lookahead_m;
        lp.acceptance_radius_m = c.los_acceptance_radius_m;
        if (!wps.empty()) los_.emplace(wps, lp);
        for (const auto& a : s.areas) {
          std::vector<std::array<double, 2>> v;
          for (const auto& q : a.vertices) v.push_back({q.north_m, q.east_m});
          polys.push_back(std::move(v));
        }
        if (vfile.empty() && !s.own_ship.params_file.empty())
          vessel = marine::load_vessel_params(s.own_ship.params_file);
      }
      if (!vfile.empty()) vessel = marine::load_vessel_params(vfile);
      core_ = std::make_unique<Sbmpc>(p, vessel);
      core_->set_grounding(GroundingMap(std::move(polys)));
    } catch (const std::exception& e) {
      throw ConfigError(e.what());
    }
    log_info("sbmpc: " + std::to_string(core_->behaviour_count()) + " behaviours, " +
             std::to_string(core_->sample_count()) + " samples, " +
             (los_ ? std::to_string(los_->waypoints().size()) + " waypoints" : "course hold"));
  }

  void on_nav(const pel_nav_state_t& n) override { nav_ = n; }
  void on_guidance(const pel_guidance_reference_t& g) override { guidance_ = g; }
  void on_obstacles(const pel_obstacles_t& m) override {
    Span<pel_obstacle_t> span(m.obstacles);
    obstacles_.clear();
    for (uint32_t i = 0; i < span.size(); ++i) {
      const pel_obstacle_t o = span[i];
      ObstacleInput in;
      in.id = o.id;
      in.north_m = o.north_m;
      in.east_m = o.east_m;
      in.speed_mps = o.speed_mps;
      in.course_rad = o.course_rad;
      in.sigma_speed_mps = o.sigma_speed_mps;
      in.sigma_course_rad = o.sigma_course_rad;
      in.length_m = o.length_m;
      in.loss_factor = o.loss_factor;
      in.age_s = o.age_s;
      obstacles_.push_back(in);
    }
    obstacles_stamp_ = m.header.stamp_ns;
    have_obstacles_ = true;
  }

  void step(int64_t now_ns) override {
    std::string why;
    bool ok = true;
    if (!nav_) {
      ok = false;
      why = "no nav yet";
    } else if (now_ns - nav_->header.stamp_ns > stale_ns_) {
      ok = false;
      why = "nav stale";
    } else if (!(nav_->valid & PEL_NAV_VALID_POSITION)) {
      ok = false;
      why = "nav position invalid";
    } else if (!have_obstacles_ || now_ns - obstacles_stamp_ > stale_ns_) {
      ok = false;
      why = "obstacles missing or stale";
    }
    if (ok) {
      try {
        decide(now_ns);
        return;
      } catch (const std::exception& e) {
        why = std::string("decision failed: ") + e.what();
      }
    }
    fallback(now_ns, why);
  }

 private:
  void decide(int64_t now_ns) {
    const auto t0 = std::chrono::steady_clock::now();
    DecisionInput in;
    const pel_nav_state_t& n = *nav_;
    in.own.north = n.north_m;
    in.own.east = n.east_m;
    in.own.heading = n.heading_rad;
    in.own.u = n.surge_mps;
    in.own.v = n.sway_mps;
    in.own.r = n.yaw_rate_radps;
    if (los_) {
      if (guidance_) {
        marine::LosState st = los_->state();
        st.leg = guidance_->leg;
        st.finished = guidance_->finished != 0;
        los_->set_state(st);
      } else {
        los_->update(n.north_m, n.east_m);  // track the leg ourselves
      }
      in.los = &*los_;
    } else if (guidance_) {
      in.hold = {guidance_->course_rad, guidance_->speed_mps};
    } else {
      in.hold = {n.course_rad, n.speed_mps};
    }
    in.obstacles = obstacles_;
    const Decision& d = core_->decide(in);
    for (const auto& w : d.warnings) log_warn(w);
    const double dt_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    auto cmd = make_message<pel_colav_command_t>(now_ns);
    cmd.mode = PEL_COLAV_OFFSETS;
    cmd.active = d.active ? 1 : 0;
    cmd.course_offset_rad = d.course_offset_rad;
    cmd.speed_factor = d.speed_factor;
    cmd.behaviour = d.chosen;
    publish(out::colav, cmd);
    last_cmd_ = cmd;
    last_ok_ns_ = now_ns;
    stopped_ = false;

    beh_.clear();
    for (const auto& b : d.behaviours) {
      pel_colav_behaviour_cost_t c{};
      c.course_offset_rad = b.course_offset_rad;
      c.speed_factor = b.speed_factor;
      c.total = b.total;
      c.collision = b.collision;
      c.colregs = b.colregs;
      c.transitional = b.transitional;
      c.effort = b.effort;
      c.grounding = b.grounding;
      c.worst_obstacle = b.worst_obstacle;
      beh_.push_back(c);
    }
    od_.clear();
    for (const auto& o : d.obstacles) {
      pel_colav_obstacle_diag_t c{};
      c.id = o.id;
      c.situation = static_cast<uint32_t>(o.situation);
      c.branches = o.branches;
      c.range_m = o.range_m;
      c.bearing_rad = o.bearing_rad;
      c.cpa_m = std::isfinite(o.cpa_m) ? o.cpa_m : -1.0;
      c.tcpa_s = o.tcpa_s;
      c.cost = o.cost;
      c.loss_factor = o.loss_factor;
      od_.push_back(c);
    }
    auto diag = make_message<pel_colav_diagnostics_t>(now_ns);
    diag.chosen = d.chosen;
    diag.active = cmd.active;
    diag.compute_time_s = report_compute_time_ ? dt_s : 0.0;
    diag.behaviours = make_span(beh_);
    diag.obstacles = make_span(od_);
    publish(out::diagnostics, diag);
  }

  void fallback(int64_t now_ns, const std::string& why) {
    auto cmd = make_message<pel_colav_command_t>(now_ns);
    cmd.mode = PEL_COLAV_OFFSETS;
    cmd.speed_factor = 1.0;
    cmd.behaviour = -1;
    const bool had = last_ok_ns_ >= 0;
    if (had && now_ns - last_ok_ns_ <= hold_ns_) {
      cmd = last_cmd_;
      cmd.header.stamp_ns = now_ns;
      log_warn("sbmpc fallback (" + why + "): holding the last command");
    } else if (had && last_cmd_.active) {
      // Collision avoidance was engaged and we are blind: stop, keep the last offset.
      cmd.active = 1;
      cmd.course_offset_rad = last_cmd_.course_offset_rad;
      cmd.speed_factor = 0.0;
      if (!stopped_) log_warn("sbmpc fallback (" + why + "): commanding stop");
      stopped_ = true;
    } else {
      // Never active: nothing to avoid as far as we know; pass guidance through.
      log_warn("sbmpc fallback (" + why + "): no avoidance active, nominal command");
    }
    publish(out::colav, cmd);
    auto diag = make_message<pel_colav_diagnostics_t>(now_ns);
    diag.chosen = -1;
    diag.active = cmd.active;
    publish(out::diagnostics, diag);
  }

  std::unique_ptr<Sbmpc> core_;
  std::optional<marine::LosGuidance> los_;
  std::optional<pel_nav_state_t> nav_;
  std::optional<pel_guidance_reference_t> guidance_;
  std::vector<ObstacleInput> obstacles_;
  int64_t obstacles_stamp_ = 0;
  bool have_obstacles_ = false;
  int64_t stale_ns_ = 0, hold_ns_ = 0;
  pel_colav_command_t last_cmd_{};
  int64_t last_ok_ns_ = -1;
  bool stopped_ = false;
  bool report_compute_time_ = false;
  std::vector<pel_colav_behaviour_cost_t> beh_;
  std::vector<pel_colav_obstacle_diag_t> od_;
};

PEL_REGISTER_NODE(SbmpcNode);

}  // namespace
}  // namespace pelorus::sbmpc

PEL_PLUGIN_LIBRARY();

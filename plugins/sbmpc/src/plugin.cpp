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
#include <pelorus/sdk/plugin.hpp>
#include <vector>

#include "pelorus/marine/angles.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/sbmpc/sbmpc.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::sbmpc {
namespace {

enum InPort : uint32_t { kNav = 0, kObstacles = 1, kGuidance = 2 };
enum OutPort : uint32_t { kColav = 0, kDiag = 1 };

std::vector<double> to_deg(const std::vector<double>& r) {
  std::vector<double> d;
  for (double v : r) d.push_back(v / kDeg);
  return d;
}

class SbmpcNode : public Node {
 public:
  static PluginSpec spec() {
    const Params d;
    return PluginSpec("org.pelorus.sbmpc", PEL_KIND_COLLISION_AVOIDANCE)
        .name("SB-MPC collision avoidance (Kufoalor et al. 2019, Sec. III)")
        .vendor("Pelorus")
        .version("0.1.0")
        .description(
            "Scenario-based MPC: 13 course offsets x 3 speed factors over 300 s, obstacle "
            "uncertainty branches, COLREGs, transitional, effort and grounding costs")
        .input<pel_nav_state_t>("nav", PEL_PORT_REQUIRED, "own ship")
        .input<pel_obstacles_t>("obstacles", PEL_PORT_REQUIRED, "obstacle manager output")
        .input<pel_guidance_reference_t>("guidance", 0, "chi_d, u_d and the active leg (optional)")
        .output<pel_colav_command_t>("colav", "PEL_COLAV_OFFSETS: chi_m, u_m")
        .output<pel_colav_diagnostics_t>("diagnostics", "cost of every behaviour, per obstacle")
        .param_path("scenario", false,
                    "scenario file: own-ship waypoints (LOS prediction) and land/no-go polygons")
        .param_path("vessel", false,
                    "vessel parameter file; default: the scenario's own ship, else Telemetron")
        .param_double("sample_time_s", d.sample_time_s, 0.1, 60, "s", "T_s")
        .param_double("horizon_s", d.horizon_s, 1, 3600, "s", "T")
        .param_double("own_dt_s", d.own_dt_s, 0.01, 60, "s", "own-ship integration step")
        .param_bool("own_steady_state", d.own_steady_state,
                    "own-ship prediction: advance analytically once converged (README bound)")
        .param_bool("own_quasi_steady", d.own_quasi_steady,
                    "LOS own-ship prediction: cross-track convergence advanced kinematically "
                    "once the fast states follow the command (README bound)")
        .param_array("course_offsets_deg", to_deg(d.course_offsets_rad), -180, 180, "deg",
                     "chi_m grid, positive = starboard")
        .param_array("speed_factors", d.speed_factors, 0, 2, "", "u_m grid")
        .param_double("d_init_m", d.d_init_m, 1, 1e5, "m", "activation range")
        .param_double("d_init_hysteresis_m", d.d_init_hysteresis_m, 0, 1e5, "m",
                      "deactivate beyond d_init + this")
        .param_double("d_close_m", d.d_close_m, 1, 1e5, "m", "COLREGs/transitional range")
        .param_double("d_safe_m", d.d_safe_m, 1, 1e5, "m", "safety distance (+ L_i/2)")
        .param_double("k_coll", d.k_coll, 0, 1e6, "", "K_coll")
        .param_double("p", d.p, 0, 10, "", "time exponent of the risk")
        .param_double("q", d.q, 0, 20, "", "distance exponent of the risk")
        .param_double("risk_time_floor_s", d.risk_time_floor_s, 0.01, 600, "s", "t floor")
        .param_double("kappa", d.kappa, 0, 1e6, "", "COLREGs weight")
        .param_double("kappa_tc", d.kappa_tc, 0, 1e6, "", "transitional weight")
        .param_double("phi_ah_deg", d.phi_ah_rad / kDeg, 0.1, 179.9, "deg", "ahead sector")
        .param_double("phi_ot_deg", d.phi_ot_rad / kDeg, 0.1, 179.9, "deg", "overtaking angle")
        .param_double("phi_ho_deg", d.phi_ho_rad / kDeg, 0.1, 179.9, "deg", "head-on angle")
        .param_double("phi_cr_deg", d.phi_cr_rad / kDeg, 0.1, 179.9, "deg", "crossing angle")
        .param_double("abaft_beam_deg", d.abaft_beam_rad / kDeg, 0.1, 179.9, "deg",
                      "Rule 13 sector")
        .param_double("stand_on_range_m", d.stand_on_range_m, 0, 1e5, "m",
                      "stand-on (Rule 17) extension while farther than this (0 = off)")
        .param_double("stand_on_collision_weight", d.stand_on_collision_weight, 0, 1, "",
                      "collision-cost weight of a give-way obstacle while standing on")
        .param_double("kappa_so", d.kappa_so, 0, 1e6, "", "cost of manoeuvring while standing on")
        .param_double("stand_on_tcpa_s", d.stand_on_tcpa_s, 0, 3600, "s",
                      "Rule 17(a)(ii): stand-on ends when CPA < d_safe, range <= "
                      "stand_on_range_m and time to CPA <= this")
        .param_bool("stand_on_time_to_dsafe", d.stand_on_time_to_dsafe,
                    "Rule 17(a)(ii) / action point: time until the range falls below d_safe "
                    "(false: time to CPA)")
        .param_double("give_way_action_tcpa_s", d.give_way_action_tcpa_s, 0, 3600, "s",
                      "action point for a head-on / crossing-from-starboard vessel: time "
                      "limit instead of stand_on_tcpa_s (Rule 16)")
        .param_double("successor_gate_m", d.successor_gate_m, 0, 1e4, "m",
                      "a new track this close to a lost/gone one continues its encounter "
                      "(role, commitment, single-vessel filter); 0 = off")
        .param_bool("return_direct", d.return_direct,
                    "after every vessel of a manoeuvre is passed, return to (0, 1) in one "
                    "step when that is clear and costs nothing")
        .param_bool("stand_on_no_port", d.stand_on_no_port,
                    "Rule 17(c): no port alteration for a stand-on-role vessel on the port side")
        .param_bool("overtaken_doubt_band", d.overtaken_doubt_band,
                    "Rule 13(c) doubt band also for a faster vessel abaft our beam (it then "
                    "overtakes us); false: it is crossing")
        .param_bool("course_change_first", d.course_change_first,
                    "give-way: replace speed-only / small / port actions by an available "
                    "readily apparent course change")
        .param_bool("course_change_no_role", d.course_change_no_role,
                    "course_change_first also for a vessel without a role that makes "
                    "keeping course costly (to starboard), unless standing on")
        .param_bool("course_change_slow", d.course_change_slow,
                    "course_change_first: before a speed-only action, try the readily "
                    "apparent course change with the speed reduced to >= 0.5")
        .param_double("switch_margin", d.switch_margin, 0, 1e6, "",
                      "hysteresis: keep the previous manoeuvre unless another is cheaper by more")
        .param_bool("commit", d.commit, "hold a chosen manoeuvre until the situation changes")
        .param_bool("emergency", d.emergency,
                    "inside d_safe with the range closing: hard starboard and/or stop")
        .param_bool("action_required", d.action_required,
                    "inside the Rule 17 action point of a vessel not stood on: choose a plan "
                    "that passes it at d_safe if one exists")
        .param_bool("best_aid", d.best_aid,
                    "Rule 17(b): at an action point that no plan passes at d_safe, take the "
                    "plan with the largest CPA")
        .param_double("best_aid_margin_m", d.best_aid_margin_m, 0, 1e4, "m",
                      "keep the cost-best plan when its CPA is within this of the largest")
        .param_bool("gate_obstacles_at_d_init", d.gate_obstacles_at_d_init,
                    "consider an obstacle only once it has been inside d_init")
        .param_double("k_p", d.k_p, 0, 1e6, "", "K_P")
        .param_double("k_dp", d.k_dp, 0, 1e6, "", "K_DP")
        .param_double("k_chi_sb", d.k_chi_sb, 0, 1e6, "", "K_CHI starboard")
        .param_double("k_chi_p", d.k_chi_p, 0, 1e6, "", "K_CHI port")
        .param_double("k_dchi_sb", d.k_dchi_sb, 0, 1e6, "", "K_DCHI to starboard")
        .param_double("k_dchi_p", d.k_dchi_p, 0, 1e6, "", "K_DCHI to port")
        .param_double("k_apparent", d.k_apparent, 0, 1e6, "",
                      "extra cost of a first alteration smaller than min_apparent_offset")
        .param_double("min_apparent_offset_deg", d.min_apparent_offset_rad / kDeg, 0, 90, "deg",
                      "smallest readily apparent first alteration (Rule 8)")
        .param_double("k_ground", d.k_ground, 0, 1e9, "", "grounding weight G")
        .param_double("d_ground_m", d.d_ground_m, 0.1, 1e5, "m", "land safety distance")
        .param_double("q_ground", d.q_ground, 0, 20, "", "grounding distance exponent")
        .param_int("branches", d.branches, 1, 9, "obstacle branches: 9 (U x Psi) or 1")
        .param_double("u_br1_mps", d.u_br1_mps, 0, 20, "m/s", "slower branch offset")
        .param_double("u_br2_mps", d.u_br2_mps, 0, 20, "m/s", "faster branch offset")
        .param_double("chi_br1_deg", d.chi_br1_rad / kDeg, 0, 89, "deg", "port branch offset")
        .param_double("chi_br2_deg", d.chi_br2_rad / kDeg, 0, 89, "deg", "starboard branch offset")
        .param_double("sigma_u_max_mps", d.sigma_u_max_mps, 0, 20, "m/s", "sigma_u limit")
        .param_double("sigma_chi_max_deg", d.sigma_chi_max_rad / kDeg, 0, 89, "deg",
                      "sigma_chi limit")
        .param_double("min_age_s", d.min_age_s, 0, 3600, "s",
                      "obstacles with younger source tracks are ignored (false-track guard)")
        .param_int("threads", d.threads, 1, 64, "behaviours in parallel (bit-identical)")
        .param_double("los_lookahead_m", 145.0, 1, 1e5, "m", "LOS lookahead in the prediction")
        .param_double("los_acceptance_radius_m", 20.0, 0, 1e5, "m", "waypoint switching radius")
        .param_double("stale_timeout_s", 10.0, 0.1, 3600, "s",
                      "nav/obstacles older than this count as missing")
        .param_double("fallback_hold_s", 10.0, 0, 3600, "s",
                      "hold the last command this long before commanding stop")
        .param_bool("report_compute_time", false,
                    "fill diagnostics.compute_time_s with the wall time of each decision "
                    "(off by default: it would make simulated recordings differ run to run)");
  }

  using Node::Node;

  void configure() override {
    Params p;
    p.sample_time_s = param_double("sample_time_s");
    p.horizon_s = param_double("horizon_s");
    p.own_dt_s = param_double("own_dt_s");
    p.own_steady_state = param_bool("own_steady_state");
    p.own_quasi_steady = param_bool("own_quasi_steady");
    p.course_offsets_rad.clear();
    for (double v : param_array("course_offsets_deg")) p.course_offsets_rad.push_back(v * kDeg);
    p.speed_factors = param_array("speed_factors");
    p.d_init_m = param_double("d_init_m");
    p.d_init_hysteresis_m = param_double("d_init_hysteresis_m");
    p.d_close_m = param_double("d_close_m");
    p.d_safe_m = param_double("d_safe_m");
    p.k_coll = param_double("k_coll");
    p.p = param_double("p");
    p.q = param_double("q");
    p.risk_time_floor_s = param_double("risk_time_floor_s");
    p.kappa = param_double("kappa");
    p.kappa_tc = param_double("kappa_tc");
    p.phi_ah_rad = param_double("phi_ah_deg") * kDeg;
    p.phi_ot_rad = param_double("phi_ot_deg") * kDeg;
    p.phi_ho_rad = param_double("phi_ho_deg") * kDeg;
    p.phi_cr_rad = param_double("phi_cr_deg") * kDeg;
    p.abaft_beam_rad = param_double("abaft_beam_deg") * kDeg;
    p.stand_on_range_m = param_double("stand_on_range_m");
    p.stand_on_collision_weight = param_double("stand_on_collision_weight");
    p.kappa_so = param_double("kappa_so");
    p.stand_on_tcpa_s = param_double("stand_on_tcpa_s");
    p.stand_on_time_to_dsafe = param_bool("stand_on_time_to_dsafe");
    p.give_way_action_tcpa_s = param_double("give_way_action_tcpa_s");
    p.successor_gate_m = param_double("successor_gate_m");
    p.return_direct = param_bool("return_direct");
    p.stand_on_no_port = param_bool("stand_on_no_port");
    p.overtaken_doubt_band = param_bool("overtaken_doubt_band");
    p.course_change_first = param_bool("course_change_first");
    p.course_change_no_role = param_bool("course_change_no_role");
    p.course_change_slow = param_bool("course_change_slow");
    p.switch_margin = param_double("switch_margin");
    p.commit = param_bool("commit");
    p.emergency = param_bool("emergency");
    p.action_required = param_bool("action_required");
    p.best_aid = param_bool("best_aid");
    p.best_aid_margin_m = param_double("best_aid_margin_m");
    p.gate_obstacles_at_d_init = param_bool("gate_obstacles_at_d_init");
    p.k_p = param_double("k_p");
    p.k_dp = param_double("k_dp");
    p.k_chi_sb = param_double("k_chi_sb");
    p.k_chi_p = param_double("k_chi_p");
    p.k_dchi_sb = param_double("k_dchi_sb");
    p.k_dchi_p = param_double("k_dchi_p");
    p.k_apparent = param_double("k_apparent");
    p.min_apparent_offset_rad = param_double("min_apparent_offset_deg") * kDeg;
    p.k_ground = param_double("k_ground");
    p.d_ground_m = param_double("d_ground_m");
    p.q_ground = param_double("q_ground");
    p.branches = static_cast<int>(param_int("branches"));
    p.u_br1_mps = param_double("u_br1_mps");
    p.u_br2_mps = param_double("u_br2_mps");
    p.chi_br1_rad = param_double("chi_br1_deg") * kDeg;
    p.chi_br2_rad = param_double("chi_br2_deg") * kDeg;
    p.sigma_u_max_mps = param_double("sigma_u_max_mps");
    p.sigma_chi_max_rad = param_double("sigma_chi_max_deg") * kDeg;
    p.min_age_s = param_double("min_age_s");
    p.threads = static_cast<int>(param_int("threads"));
    stale_ns_ = int64_t(param_double("stale_timeout_s") * 1e9);
    hold_ns_ = int64_t(param_double("fallback_hold_s") * 1e9);
    report_compute_time_ = param_bool("report_compute_time");

    marine::VesselParams vessel = marine::telemetron_params();
    std::vector<std::vector<std::array<double, 2>>> polys;
    const std::string scen = param_string("scenario");
    const std::string vfile = param_string("vessel");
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
        lp.lookahead_m = param_double("los_lookahead_m");
        lp.acceptance_radius_m = param_double("los_acceptance_radius_m");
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

  void on_input(uint32_t port, const void* msg) override {
    if (port == kNav) {
      nav_ = *static_cast<const pel_nav_state_t*>(msg);
    } else if (port == kObstacles) {
      const auto& m = *static_cast<const pel_obstacles_t*>(msg);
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
    } else if (port == kGuidance) {
      guidance_ = *static_cast<const pel_guidance_reference_t*>(msg);
    }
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
    publish(kColav, cmd);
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
    publish(kDiag, diag);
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
    publish(kColav, cmd);
    auto diag = make_message<pel_colav_diagnostics_t>(now_ns);
    diag.chosen = -1;
    diag.active = cmd.active;
    publish(kDiag, diag);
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

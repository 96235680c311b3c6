#include "world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "pelorus/marine/angles.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/scenario/geometry.hpp"

namespace pelorus::sim_world {

using marine::angle_diff;
using marine::wrap_to_pi;
namespace sc = pelorus::scenario;

namespace {

// Sectors of the simple rule-following reaction, as in the SB-MPC COLREGs
// classification (reference/sbmpc.md 1.3): head-on within +-22.5 deg of both
// bows, the stern sector beyond 112.5 deg.
constexpr double kHeadOnSector = 22.5 * sc::kDegToRad;
constexpr double kSternSector = 112.5 * sc::kDegToRad;
constexpr double kStartSpeedMargin = 3.0;  // x the model's top speed: a start beyond is refused

marine::VesselState initial_state(const sc::StartState& s) {
  marine::VesselState st;
  st.north = s.north_m;
  st.east = s.east_m;
  st.heading = s.heading_rad;
  // Body velocities that give the requested course over ground.
  const double crab = angle_diff(s.course_rad, s.heading_rad);
  st.u = s.speed_mps * std::cos(crab);
  st.v = s.speed_mps * std::sin(crab);
  st.r = 0.0;
  return st;
}

marine::VesselParams load_params(const std::string& file, const std::string& who) {
  try {
    return marine::load_vessel_params(file);
  } catch (const std::exception& e) {
    throw std::runtime_error("vessel parameters of " + who + ": " + e.what());
  }
}

}  // namespace

World::World(sc::Scenario s, const WorldConfig& cfg)
    : scenario_(std::move(s)), cfg_(cfg), rng_(cfg.seed) {
  if (!(cfg_.dt > 0.0) || !std::isfinite(cfg_.dt)) throw std::runtime_error("dt must be positive");
  warnings_ = scenario_.warnings;

  // Own ship: always dynamic.
  std::string own_file = cfg_.own_vessel_file;
  if (own_file.empty()) own_file = scenario_.own_ship.params_file;
  if (own_file.empty()) own_file = cfg_.default_own_vessel_file;
  if (own_file.empty())
    throw std::runtime_error("scenario " + scenario_.source_file +
                             " gives no vessel parameter file for the own ship; set the "
                             "simulator's 'own_vessel' or 'default_own_vessel' parameter");
  marine::VesselParams own_params = load_params(own_file, "the own ship");
  if (cfg_.default_nav_noise) {
    sc::NavNoise& z = scenario_.environment.nav_noise;
    if (z.position_m == 0.0 && z.heading_rad == 0.0 && z.speed_mps == 0.0 &&
        z.yaw_rate_radps == 0.0 && z.course_rad == 0.0) {
      // Kongsberg Seapath 330+ with CPOS corrections (paper Sec. IV-A): 0.1 m, 0.1 deg RMS.
      z.position_m = 0.1;
      z.heading_rad = 0.1 * sc::kDegToRad;
      z.speed_mps = 0.02;
      z.yaw_rate_radps = 0.05 * sc::kDegToRad;
      z.course_rad = 0.2 * sc::kDegToRad;
    }
  }
  perturbation_ = perturb(scenario_, own_params, cfg_.perturb);
  thrust_gain_ = 1.0 + perturbation_.thrust_frac;
  current_ = {scenario_.environment.current_north_mps, scenario_.environment.current_east_mps};
  own_.spec = &scenario_.own_ship;
  own_.dynamic = true;
  own_.model = marine::VesselModel(own_params);
  own_.state = initial_state(scenario_.own_ship.start);
  if (scenario_.own_ship.length_m <= 0.0) scenario_.own_ship.length_m = own_params.length_m;
  if (scenario_.own_ship.width_m <= 0.0) scenario_.own_ship.width_m = own_params.width_m;

  // A mission speed the model cannot reach is sailed at full thrust (the
  // autopilot saturates); say so once instead of silently falling short.
  const double vmax = own_.model.max_surge_speed();
  // A start speed far beyond the model's reach makes the integration diverge
  // (NaN from the first step, scored as "no collision"): refuse it. Starts
  // somewhat above the top speed are legitimate (bundled encounters start at
  // 15 m/s with a 9.7 m/s model and slow down), hence the wide margin.
  if (scenario_.own_ship.start.speed_mps > kStartSpeedMargin * vmax) {
    std::ostringstream os;
    os.precision(4);
    os << "own ship start speed " << scenario_.own_ship.start.speed_mps
       << " m/s is beyond what vessel model '" << own_params.name << "' reaches (" << vmax
       << " m/s at full thrust; at most " << kStartSpeedMargin * vmax << " m/s accepted)";
    throw std::runtime_error(os.str());
  }
  double asked = 0.0;
  for (const sc::Waypoint& w : scenario_.own_mission) asked = std::max(asked, w.speed_mps);
  if (asked > vmax + 1e-6) {
    std::ostringstream os;
    os.precision(3);
    os << "own ship's mission asks for " << asked << " m/s but vessel model '" << own_params.name
       << "' reaches at most " << vmax << " m/s at full thrust; sailing as close to it as possible";
    warnings_.push_back(os.str());
  }

  others_.resize(scenario_.vessels.size());
  for (size_t i = 0; i < scenario_.vessels.size(); ++i) {
    const sc::Vessel& v = scenario_.vessels[i];
    Actor& a = others_[i];
    a.spec = &v;
    a.state = initial_state(v.start);
    a.course_ref = v.start.course_rad;
    a.speed_ref = v.start.speed_mps;
    a.encounter = {static_cast<uint32_t>(i + 1), v.name, 1e300, 0.0};
    if (!v.params_file.empty()) {
      const marine::VesselParams p = load_params(v.params_file, "vessel '" + v.name + "'");
      a.dynamic = true;
      a.model = marine::VesselModel(p);
      a.autopilot = marine::Autopilot(p);
      if (v.start.speed_mps > kStartSpeedMargin * a.model.max_surge_speed()) {
        std::ostringstream os;
        os.precision(4);
        os << "vessel '" << v.name << "' start speed " << v.start.speed_mps
           << " m/s is beyond what its model reaches (" << a.model.max_surge_speed()
           << " m/s at full thrust)";
        throw std::runtime_error(os.str());
      }
      double top = v.start.speed_mps;
      for (const sc::Waypoint& w : v.behaviour.waypoints) top = std::max(top, w.speed_mps);
      for (const sc::Manoeuvre& m : v.behaviour.manoeuvres)
        top = std::max(top, m.speed_mps.value_or(0.0));
      if (top > a.model.max_surge_speed() + 1e-6) {
        std::ostringstream os;
        os.precision(3);
        os << "vessel '" << v.name << "' asks for " << top << " m/s but its model reaches at most "
           << a.model.max_surge_speed() << " m/s";
        warnings_.push_back(os.str());
      }
    } else {
      // Kinematic vessels sail over ground as specified: heading = course.
      a.state.heading = v.start.course_rad;
      a.state.u = v.start.speed_mps;
      a.state.v = 0.0;
    }
    if (!v.behaviour.waypoints.empty()) {
      std::vector<marine::Waypoint> wps;
      wps.push_back({v.start.north_m, v.start.east_m, v.start.speed_mps});
      for (const sc::Waypoint& w : v.behaviour.waypoints) {
        // Routes copied from colav-simulator repeat the start as waypoint 0.
        if (std::hypot(w.north_m - wps.back().north, w.east_m - wps.back().east) < 1.0) {
          wps.back().speed = w.speed_mps;
          continue;
        }
        wps.push_back({w.north_m, w.east_m, w.speed_mps});
      }
      if (wps.size() >= 2) {
        marine::LosParams lp;
        // A target steering onto its route should neither weave nor cut
        // corners by kilometres: a few ship lengths, at least 150 m.
        lp.lookahead_m = std::max(150.0, 5.0 * v.length_m);
        lp.acceptance_radius_m = std::max(20.0, 2.0 * v.length_m);
        a.route.emplace(std::move(wps), lp);
      }
    }
  }
  in_area_.assign(scenario_.areas.size(), false);
}

double World::gauss() {
  // Box-Muller on raw 64-bit draws: identical on every standard library
  // (std::normal_distribution is not specified bit-exactly).
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(rng_() >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * marine::kPi * u2);
}

void World::references(Actor& a, double& course, double& speed) {
  const sc::Behaviour& b = a.spec->behaviour;
  if (b.type == sc::BehaviourType::kScheduled) {
    while (a.next_manoeuvre < b.manoeuvres.size() &&
           t_ + 1e-9 >= b.manoeuvres[a.next_manoeuvre].t_s) {
      const sc::Manoeuvre& m = b.manoeuvres[a.next_manoeuvre++];
      if (m.course_rad) a.course_ref = *m.course_rad;
      if (m.speed_mps) a.speed_ref = *m.speed_mps;
    }
  }
  course = a.course_ref;
  speed = a.speed_ref;
  if (a.route) {
    const marine::Reference r = a.route->update(a.state.north, a.state.east);
    course = r.course;
    speed = r.speed;
  }
  if (cfg_.obstacle_reactions &&
      (b.type == sc::BehaviourType::kColregs || b.type == sc::BehaviourType::kNonCooperating))
    colregs_reaction(a, course, course);
}

void World::colregs_reaction(Actor& a, double base_course, double& course) {
  const sc::Behaviour& b = a.spec->behaviour;
  const sc::ColregsParams& p = b.colregs;
  const marine::GroundVelocity va = marine::ground_velocity(a.state);
  const marine::GroundVelocity vo = marine::ground_velocity(own_.state);
  const double dn = own_.state.north - a.state.north, de = own_.state.east - a.state.east;
  const double range = std::hypot(dn, de);
  const double rvn = vo.v_north - va.v_north, rve = vo.v_east - va.v_east;  // own relative to a
  const double rv2 = rvn * rvn + rve * rve;
  const double closing = dn * rvn + de * rve;  // < 0 while the range decreases

  if (a.reaction == Reaction::kGivingWay) {
    if ((range > p.resume_distance_m && closing > 0.0) || range > p.detect_range_m) {
      a.reaction = Reaction::kNone;  // passed and clear: back to the route
    } else {
      course = a.avoid_course;
      return;
    }
  }
  if (range > p.detect_range_m || rv2 < 1e-9) return;
  const double tcpa = -closing / rv2;
  if (tcpa <= 0.0 || tcpa > p.horizon_s) return;
  const double dcpa = std::hypot(dn + rvn * tcpa, de + rve * tcpa);
  if (dcpa >= p.safe_distance_m) return;

  // beta: where the own ship is seen from this vessel's bow; alpha: where
  // this vessel is seen from the own ship's bow (positive = starboard).
  const double beta = angle_diff(std::atan2(de, dn), va.course);
  const double alpha = angle_diff(std::atan2(-de, -dn), vo.course);
  const bool head_on = std::abs(beta) < kHeadOnSector && std::abs(alpha) < kHeadOnSector;
  const bool overtaking = std::abs(alpha) > kSternSector && va.speed > vo.speed;
  const bool own_on_starboard = beta > 0.0 && beta < kSternSector;
  const bool give_way = head_on || overtaking || own_on_starboard;

  if (b.type == sc::BehaviourType::kColregs && give_way) {
    a.reaction = Reaction::kGivingWay;
    a.avoid_course = wrap_to_pi(base_course + p.turn_rad);  // Rules 14-16: starboard
  } else if (b.type == sc::BehaviourType::kNonCooperating && b.wrong_way_turn) {
    a.reaction = Reaction::kGivingWay;
    a.avoid_course = wrap_to_pi(base_course - p.turn_rad);  // the dangerous port turn
  }
  if (a.reaction == Reaction::kGivingWay) course = a.avoid_course;
}

void World::substep(double h) {
  const double n0 = own_.state.north, e0 = own_.state.east;
  // Obstacles decide on the state at the start of the substep (all of them
  // see the same own-ship state, so their order does not matter).
  for (Actor& a : others_) {
    double course = 0.0, speed = 0.0;
    references(a, course, speed);
    if (a.dynamic) {
      const marine::Tau tau = a.autopilot.compute(a.state, course, speed, h);
      a.model.step(a.state, tau, h, current_);
    } else {
      const double max_turn = a.spec->kinematic.max_turn_rate_radps * h;
      const double dchi = std::clamp(angle_diff(course, a.state.heading), -max_turn, max_turn);
      const double max_dv = a.spec->kinematic.max_accel_mps2 * h;
      const double du = std::clamp(speed - a.state.u, -max_dv, max_dv);
      // Midpoint course and speed: exact for steady turns at this order.
      const double chi_mid = a.state.heading + 0.5 * dchi;
      const double u_mid = a.state.u + 0.5 * du;
      a.state.north += u_mid * std::cos(chi_mid) * h;
      a.state.east += u_mid * std::sin(chi_mid) * h;
      a.state.heading = wrap_to_pi(a.state.heading + dchi);
      a.state.u += du;
      a.state.r = dchi / h;
    }
  }
  marine::Tau tau = tau_;
  if (thrust_gain_ != 1.0) {
    // The hull makes more or less force than the controller's model assumes; the limits
    // were scaled by the same gain, so full command is still full thrust.
    tau.surge_n *= thrust_gain_;
    tau.sway_n *= thrust_gain_;
    tau.yaw_nm *= thrust_gain_;
  }
  own_.model.step(own_.state, tau, h, current_);
  distance_ += std::hypot(own_.state.north - n0, own_.state.east - e0);
}

void World::advance_to(double t) {
  if (!(t > t_)) return;
  auto after_step = [&] {
    for (Actor& a : others_) {
      const double d = std::hypot(a.state.north - own_.state.north, a.state.east - own_.state.east);
      if (d < a.encounter.closest_m) {
        a.encounter.closest_m = d;
        a.encounter.t_closest_s = t_;
      }
    }
    for (size_t i = 0; i < scenario_.areas.size(); ++i) {
      if (in_area_[i]) continue;
      if (sc::point_in_polygon(scenario_.areas[i].vertices, {own_.state.north, own_.state.east})) {
        in_area_[i] = true;
        area_entries_.push_back({scenario_.areas[i].name, t_});
      }
    }
  };
  if (t_ == 0.0) after_step();  // closest approach may be at the start
  // Whole substeps, then a short one to land exactly on t: the integration
  // grid depends only on dt and the requested times.
  const double n = std::floor((t - t_) / cfg_.dt + 1e-9);
  for (double k = 0; k < n; ++k) {
    substep(cfg_.dt);
    t_ += cfg_.dt;
    after_step();
  }
  const double rest = t - t_;
  if (rest > 1e-9) {
    substep(rest);
    after_step();
  }
  t_ = t;
}

NavSolution World::nav() {
  const marine::VesselState& s = own_.state;
  const marine::GroundVelocity g = marine::ground_velocity(s);
  NavSolution n;
  n.t = t_;
  n.north = s.north;
  n.east = s.east;
  n.heading = s.heading;
  n.surge = s.u;
  n.sway = s.v;
  n.yaw_rate = s.r;
  n.course = g.course;
  n.speed = g.speed;
  if (cfg_.nav_noise) {
    const sc::NavNoise& z = scenario_.environment.nav_noise;
    // Always draw the same number of samples, so enabling one channel does
    // not reshuffle the others.
    n.north += z.position_m * gauss();
    n.east += z.position_m * gauss();
    n.heading = wrap_to_pi(n.heading + z.heading_rad * gauss());
    n.surge += z.speed_mps * gauss();
    n.sway += z.speed_mps * gauss();
    n.yaw_rate += z.yaw_rate_radps * gauss();
    n.course = wrap_to_pi(n.course + z.course_rad * gauss());
    n.speed = std::max(0.0, n.speed + z.speed_mps * gauss());
  }
  if (scenario_.origin.has_latlon) {
    const auto [lat, lon] =
        sc::ne_to_latlon(scenario_.origin.lat_rad, scenario_.origin.lon_rad, {n.north, n.east});
    n.has_latlon = true;
    n.lat = lat;
    n.lon = lon;
  }
  return n;
}

Truth World::truth_of(const Actor& a, uint32_t id) {
  const marine::GroundVelocity g = marine::ground_velocity(a.state);
  Truth t;
  t.id = id;
  t.own_ship = id == 0;
  t.cooperating = id != 0 && a.spec->cooperating;  // the flag describes obstacles
  t.name = a.spec->name;
  t.north = a.state.north;
  t.east = a.state.east;
  t.heading = a.state.heading;
  t.course = g.course;
  t.speed = g.speed;
  t.v_north = g.v_north;
  t.v_east = g.v_east;
  t.yaw_rate = a.state.r;
  t.length = a.spec->length_m;
  t.width = a.spec->width_m;
  return t;
}

std::vector<Truth> World::truth() const {
  std::vector<Truth> out;
  out.reserve(others_.size() + 1);
  out.push_back(truth_of(own_, 0));
  for (size_t i = 0; i < others_.size(); ++i) out.push_back(truth_of(others_[i], uint32_t(i + 1)));
  return out;
}

Summary World::summary() const {
  Summary s;
  s.scenario = scenario_.name;
  s.duration_s = t_;
  s.distance_sailed_m = distance_;
  for (const Actor& a : others_) s.encounters.push_back(a.encounter);
  s.area_entries = area_entries_;
  s.warnings = warnings_;
  s.perturbation = perturbation_;
  return s;
}

std::string Summary::to_text() const {
  std::ostringstream os;
  os.precision(1);
  os << std::fixed << "scenario '" << scenario << "': " << duration_s
     << " s simulated, own ship sailed " << distance_sailed_m << " m";
  for (const Encounter& e : encounters)
    os << "; closest approach to '" << e.name << "' (id " << e.id << ") " << e.closest_m
       << " m at t=" << e.t_closest_s << " s";
  for (const AreaEntry& a : area_entries)
    os << "; ENTERED area '" << a.area << "' at t=" << a.t_s << " s";
  return os.str();
}

std::string Summary::to_json() const {
  nlohmann::ordered_json o;
  o["scenario"] = scenario;
  o["duration_s"] = duration_s;
  o["distance_sailed_m"] = distance_sailed_m;
  o["vessels"] = nlohmann::ordered_json::array();
  for (const Encounter& e : encounters) {
    // No closest approach yet (the distance is still the initial "infinity").
    o["vessels"].push_back(
        {{"id", e.id},
         {"name", e.name},
         {"closest_approach_m", e.closest_m > 1e299 ? nlohmann::ordered_json(nullptr)
                                                    : nlohmann::ordered_json(e.closest_m)},
         {"t_closest_s", e.t_closest_s}});
  }
  o["area_entries"] = nlohmann::ordered_json::array();
  for (const AreaEntry& a : area_entries)
    o["area_entries"].push_back({{"area", a.area}, {"t_s", a.t_s}});
  o["warnings"] = warnings;
  o["perturbation"] = perturbation.to_json();
  // Names come from scenario files: a byte that is not UTF-8 is replaced, not fatal.
  return o.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace pelorus::sim_world

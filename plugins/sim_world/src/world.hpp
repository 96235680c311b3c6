// The simulated world behind the sim_world plugin, framework independent so
// that tests and tools can drive it directly.
//
// It integrates the own ship with pelorus::marine's 3-DOF model from the
// latest actuator force, moves every other vessel of a Scenario according to
// its behaviour (kinematically, or with the marine model + autopilot when the
// scenario gives a vessel parameter file), applies the ocean current to the
// dynamic vessels, and produces the navigation solution (with seeded white
// noise) and the ground truth. Time advances only through advance_to(), in
// fixed substeps of `dt`, so the result depends on the step times and the
// seed only, never on the wall clock.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/vessel_model.hpp"
#include "pelorus/scenario/scenario.hpp"
#include "perturb.hpp"

namespace pelorus::sim_world {

struct WorldConfig {
  double dt = 0.05;       // integration substep [s]
  bool nav_noise = true;  // add the scenario's nav noise to nav()
  uint64_t seed = 1;      // noise seed
  // Replaces the own ship's vessel parameter file of the scenario if non-empty
  // (needed for colav-simulator files without a vessel_dir mapping).
  std::string own_vessel_file;
  // Used only when neither own_vessel_file nor the scenario names a file, so
  // that colav-simulator files run unchanged on the graph's own ship.
  std::string default_own_vessel_file;
  // false: colregs / non_cooperating vessels never react (route and schedule
  // only), to check what happens "if nobody manoeuvres".
  bool obstacle_reactions = true;
  // Seed k > 0 of a suite varies the world (perturb.hpp); 0 = the nominal scenario.
  PerturbConfig perturb;
  // Scenarios without environment.nav_noise get the paper's Seapath 330+ accuracy.
  bool default_nav_noise = false;
};

/// Navigation solution as published (frames as pelorus.msg.NavState/1).
struct NavSolution {
  double t = 0.0;
  double north = 0.0, east = 0.0, heading = 0.0;
  double surge = 0.0, sway = 0.0, yaw_rate = 0.0;
  double course = 0.0, speed = 0.0;
  bool has_latlon = false;
  double lat = 0.0, lon = 0.0;
};

/// True state of one vessel (frames as pelorus.msg.GroundTruth/1).
struct Truth {
  uint32_t id = 0;
  bool own_ship = false;
  bool cooperating = false;
  std::string name;
  double north = 0.0, east = 0.0, heading = 0.0, course = 0.0, speed = 0.0;
  double v_north = 0.0, v_east = 0.0, yaw_rate = 0.0;
  double length = 0.0, width = 0.0;
};

struct Encounter {
  uint32_t id = 0;
  std::string name;
  double closest_m = 0.0;  // centre-to-centre distance at the closest approach
  double t_closest_s = 0.0;
};

struct AreaEntry {
  std::string area;
  double t_s = 0.0;  // first time the own ship's centre was inside
};

struct Summary {
  std::string scenario;
  double duration_s = 0.0;
  double distance_sailed_m = 0.0;
  std::vector<Encounter> encounters;
  std::vector<AreaEntry> area_entries;
  std::vector<std::string> warnings;
  PerturbDraw perturbation;
  std::string to_json() const;
  std::string to_text() const;
};

class World {
 public:
  /// Throws std::runtime_error (with the file named) if a vessel file is
  /// missing or invalid. Warnings (unreachable speeds, ...) go to warnings().
  World(scenario::Scenario s, const WorldConfig& cfg);
  World(const World&) = delete;  // actors point into the owned scenario
  World& operator=(const World&) = delete;

  /// Force on the own ship from now on (held until the next call).
  void set_actuator(const marine::Tau& tau) { tau_ = tau; }

  /// Integrates up to time t [s] (no-op if t <= time()).
  void advance_to(double t);

  double time() const { return t_; }
  bool finished() const { return t_ >= scenario_.duration_s - 1e-9; }

  /// Navigation solution at the current time; draws fresh noise on every call.
  NavSolution nav();
  /// Ground truth of all vessels, own ship first (id 0), then ids 1..N.
  std::vector<Truth> truth() const;
  const marine::VesselState& own_state() const { return own_.state; }

  Summary summary() const;
  const std::vector<std::string>& warnings() const { return warnings_; }
  const scenario::Scenario& scenario() const { return scenario_; }
  const marine::VesselModel& own_model() const { return own_.model; }
  const PerturbDraw& perturbation() const { return perturbation_; }

 private:
  enum class Reaction { kNone, kGivingWay };

  struct Actor {
    const scenario::Vessel* spec = nullptr;
    bool dynamic = false;
    marine::VesselModel model;
    marine::Autopilot autopilot;
    marine::VesselState state;  // also used by kinematic actors (heading = course, v = 0)
    double yaw_rate = 0.0;      // kinematic only
    std::optional<marine::LosGuidance> route;
    size_t next_manoeuvre = 0;
    double course_ref = 0.0, speed_ref = 0.0;  // scheduled / constant references
    Reaction reaction = Reaction::kNone;
    double avoid_course = 0.0;
    Encounter encounter;
  };

  void substep(double h);
  void references(Actor& a, double& course, double& speed);
  void colregs_reaction(Actor& a, double base_course, double& course);
  static Truth truth_of(const Actor& a, uint32_t id);
  double gauss();

  scenario::Scenario scenario_;
  WorldConfig cfg_;
  Actor own_;
  std::vector<Actor> others_;
  marine::Tau tau_{};
  marine::Current current_{};
  double t_ = 0.0;
  double distance_ = 0.0;
  std::vector<AreaEntry> area_entries_;
  std::vector<bool> in_area_;
  std::vector<std::string> warnings_;
  std::mt19937_64 rng_;
  PerturbDraw perturbation_;
  double thrust_gain_ = 1.0;  // model mismatch: the hull's thrust per commanded force
};

}  // namespace pelorus::sim_world

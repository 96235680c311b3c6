// Seeded variations of a scenario, so that seed k of a suite is another world and not
// another noise draw of the same one (scenarios/README.md, "Seeds: perturbed worlds").
//
// Seed 0 is the nominal scenario and leaves everything untouched. Seed k > 0 draws, from its
// own generator and always in the same order and number (so switching one part off never
// reshuffles the others):
//   * per other vessel: a rotation of its whole plan (start, route, scheduled courses) about
//     its nominal closest point of approach to the own ship, a speed factor, a cross-track
//     shift and a change of the time at which it reaches that point;
//   * the own ship's initial heading (and course) offset;
//   * the own ship's model mismatch: factors on mass/inertia, damping and thrust of the
//     SIMULATED hull (the vessel file that SB-MPC and the autopilot read stays nominal);
//   * an ocean current of random direction and a strength up to a bound.
// Every draw is uniform within its bound; bounds of 0 switch that part off.
// Frames: NED, angles clockwise from north, positive = starboard.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/scenario/scenario.hpp"

namespace pelorus::sim_world {

struct PerturbBounds {
  double cross_track_m = 40.0;            // shift across the vessel's (rotated) course
  double timing_s = 10.0;                 // change of the time it reaches its nominal CPA point
  double course_rad = 0.0872664626;       // 5 deg rotation of its plan about that point
  double speed_frac = 0.10;               // relative change of every speed of its plan
  double own_heading_rad = 0.0872664626;  // 5 deg on the own ship's start heading and course
  double mismatch_frac = 0.0;    // relative change of mass/inertia, damping, thrust (0.15 real.)
  double current_max_mps = 0.0;  // strength bound of the added current (0.3 realistic)
};

struct PerturbConfig {
  uint64_t seed = 0;     // 0 = nominal: nothing is changed
  bool geometry = true;  // other vessels + own heading
  PerturbBounds bounds;
};

/// What was drawn (zeros for seed 0 or parts switched off), for the summary JSON.
struct PerturbDraw {
  struct VesselDraw {
    std::string name;
    double course_rad = 0.0, speed_frac = 0.0, cross_track_m = 0.0, timing_s = 0.0;
    double pivot_north_m = 0.0, pivot_east_m = 0.0, pivot_t_s = 0.0;
  };
  uint64_t seed = 0;
  std::vector<VesselDraw> vessels;
  double own_heading_rad = 0.0;
  double mass_frac = 0.0, damping_frac = 0.0, thrust_frac = 0.0;
  double current_north_mps = 0.0, current_east_mps = 0.0;  // added to the scenario's current
  nlohmann::ordered_json to_json() const;
};

/// Applies seed `cfg.seed` to the scenario (vessels, own start, current) and to the own
/// ship's simulated parameters. Deterministic: same inputs, same result, bit for bit.
PerturbDraw perturb(scenario::Scenario& s, marine::VesselParams& own, const PerturbConfig& cfg);

}  // namespace pelorus::sim_world

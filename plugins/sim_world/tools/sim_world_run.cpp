// sim_world_run SCENARIO [--seed N] [--perturb-seed K [--realistic]] [--no-reactions]
//               [--no-noise] [--vessel-dir DIR]
//                        [--own-vessel FILE] [--csv FILE]
// Sails a scenario headless with the own ship on LOS guidance + the marine
// autopilot and no collision avoidance (what the graph does before SB-MPC is
// connected), then prints the summary as JSON. --csv writes the ground truth
// of every vessel at 1 Hz (t, id, name, north, east, course_deg, speed).
// Useful to check a new scenario's geometry: the closest approaches show
// whether avoidance is needed at all.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/vessel_params.hpp"
#include "pelorus/scenario/loader.hpp"
#include "world.hpp"

int main(int argc, char** argv) {
  using namespace pelorus;
  if (argc < 2) {
    std::cerr << "usage: " << argv[0]
              << " SCENARIO [--seed N] [--perturb-seed K [--realistic]] [--no-reactions] "
                 "[--no-noise] [--vessel-dir DIR] "
                 "[--own-vessel FILE] [--csv FILE]\n";
    return 2;
  }
  sim_world::WorldConfig cfg;
  scenario::LoadOptions opt;
  std::string csv;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seed")
      cfg.seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--no-reactions")
      cfg.obstacle_reactions = false;
    else if (a == "--no-noise")
      cfg.nav_noise = false;
    else if (a == "--perturb-seed")
      cfg.perturb.seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (a == "--realistic") {
      // The realistic world's bounds of configs/default.yaml.
      cfg.perturb.bounds.mismatch_frac = 0.15;
      cfg.perturb.bounds.current_max_mps = 0.3;
      cfg.default_nav_noise = true;
    } else if (a == "--vessel-dir")
      opt.vessel_dir = value();
    else if (a == "--own-vessel")
      cfg.own_vessel_file = value();
    else if (a == "--csv")
      csv = value();
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  try {
    scenario::Scenario s = scenario::load_scenario(argv[1], opt);
    sim_world::World w(s, cfg);
    for (const auto& m : w.warnings()) std::cerr << "warning: " << m << "\n";
    const std::string vessel =
        cfg.own_vessel_file.empty() ? s.own_ship.params_file : cfg.own_vessel_file;
    marine::Autopilot ap(marine::load_vessel_params(vessel));
    std::vector<marine::Waypoint> wps;
    for (const auto& p : s.own_mission) wps.push_back({p.north_m, p.east_m, p.speed_mps});
    marine::LosGuidance los(wps);
    std::ofstream out;
    if (!csv.empty()) {
      out.open(csv);
      out << "t,id,name,north,east,course_deg,speed\n";
    }
    const double dt = 0.1;
    for (long k = 0; !w.finished(); ++k) {
      const sim_world::NavSolution n = w.nav();
      const marine::Reference r = los.update(n.north, n.east);
      w.set_actuator(ap.compute({n.north, n.east, n.heading, n.surge, n.sway, n.yaw_rate}, r.course,
                                r.speed, dt));
      if (out.is_open() && k % 10 == 0)
        for (const auto& t : w.truth())
          out << w.time() << "," << t.id << ",\"" << t.name << "\"," << t.north << "," << t.east
              << "," << t.course * 180.0 / 3.14159265358979 << "," << t.speed << "\n";
      w.advance_to(w.time() + dt);
    }
    std::cout << w.summary().to_json();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}

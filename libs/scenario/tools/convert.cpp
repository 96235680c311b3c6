// pelorus_scenario_convert IN OUT [--vessel-dir DIR] [--description TEXT] [--recenter]
// Reads a scenario of either supported format and writes it in the Pelorus
// format, printing the loader's warnings. --recenter puts the own ship's start
// at the local origin (0, 0). Paths in OUT are relative to OUT's folder.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "pelorus/scenario/loader.hpp"

int main(int argc, char** argv) {
  using namespace pelorus::scenario;
  if (argc < 3) {
    std::cerr << "usage: " << argv[0]
              << " IN OUT [--vessel-dir DIR] [--description TEXT] [--recenter]\n";
    return 2;
  }
  LoadOptions opt;
  std::string description;
  bool recentre = false;
  for (int i = 3; i < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--recenter") {
      recentre = true;
      --i;
      continue;
    }
    if (i + 1 >= argc) {
      std::cerr << "option " << k << " needs a value\n";
      return 2;
    }
    if (k == "--vessel-dir")
      opt.vessel_dir = std::filesystem::absolute(argv[i + 1]).string();
    else if (k == "--description")
      description = argv[i + 1];
    else {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
  }
  try {
    Scenario s = load_scenario(argv[1], opt);
    for (const auto& w : s.warnings) std::cerr << argv[1] << ": warning: " << w << "\n";
    if (!description.empty()) s.description = description;
    if (recentre) recenter(s, {s.own_ship.start.north_m, s.own_ship.start.east_m});
    const auto out = std::filesystem::absolute(argv[2]);
    std::ofstream f(out);
    f << "# Converted by pelorus_scenario_convert from "
      << std::filesystem::path(argv[1]).filename().string() << "\n";
    f << write_scenario(s, out.parent_path().string());
    if (!f) {
      std::cerr << "cannot write " << out << "\n";
      return 1;
    }
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}

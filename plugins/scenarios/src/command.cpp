#include "command.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <pelorus/marine/vessel_model.hpp>
#include <pelorus/marine/vessel_params.hpp>
#include <pelorus/sdk/args.hpp>
#include <sstream>
#include <stdexcept>

#include "pelorus/scenario/loader.hpp"

namespace pelorus::scenarios {

namespace fs = std::filesystem;
namespace sc = pelorus::scenario;

const char* kUsage =
    "usage: pelorus scenarios generate --types T[,T...] --count N --seed S --out DIR\n"
    "                 [--vessel FILE] [--own-speed MIN:MAX] [--d-safe M] [--cpa-max-factor F]\n"
    "                 [--tcpa MIN:MAX] [--non-cooperating SHARE] [--force]\n"
    "  --types     situation types: HO, CR_GW, CR_SO, OT_ing, OT_en, MS (2-4 other vessels);\n"
    "              scenario i gets the (i mod #types)-th type\n"
    "  --count     number of scenarios          --seed  random seed (same seed = same files)\n"
    "  --out       folder for <type>_<index>.yaml files and labels.json\n"
    "  --vessel    own-ship vessel file (default configs/vessels/telemetron.yaml); speeds\n"
    "              above its full-thrust speed are refused\n"
    "  --own-speed own-ship speed range in m/s (default 3:8)\n"
    "  --d-safe    safety distance in m (default 185.2); CPA distances are drawn in\n"
    "              [0, F d_safe], F = --cpa-max-factor (default 1.5)\n"
    "  --tcpa      time to CPA range in s (default 300:900; overtaking up to 1500)\n"
    "  --non-cooperating  share of other vessels that never give way (default 0.3)\n"
    "  --force     write into a folder that already holds *.yaml files\n";

namespace {

std::pair<double, double> parse_range(const std::string& opt, const std::string& v, double lo,
                                      double hi) {
  const auto c = v.find(':');
  if (c == std::string::npos)
    throw std::invalid_argument(opt + " expects MIN:MAX, got '" + v + "'");
  const double a = parse_number_arg(opt, v.substr(0, c), lo, hi);
  const double b = parse_number_arg(opt, v.substr(c + 1), lo, hi);
  if (b < a) throw std::invalid_argument(opt + ": MAX is below MIN in '" + v + "'");
  return {a, b};
}

}  // namespace

GenerateOptions parse_generate_args(const std::vector<std::string>& args, bool& help) {
  GenerateOptions o;
  help = false;
  bool have_count = false, have_seed = false;
  for (ArgReader r(args); r.next();) {
    const std::string& a = r.arg();
    if (a == "--help" || a == "-h") {
      help = true;
    } else if (a == "--types") {
      std::stringstream ss(r.value());
      std::string t;
      while (std::getline(ss, t, ',')) {
        auto e = sc::parse_encounter_type(t);
        if (!e)
          throw std::invalid_argument("--types: unknown type '" + t +
                                      "' (HO, CR_GW, CR_SO, OT_ing, OT_en, MS)");
        o.params.types.push_back(*e);
      }
    } else if (a == "--count") {
      o.params.count = int(parse_number_arg(a, r.value(), 1, 100000));
      have_count = true;
    } else if (a == "--seed") {
      const std::string v = r.value();
      const double d = parse_number_arg(a, v, 0, 9007199254740992.0);
      if (d != std::floor(d))
        throw std::invalid_argument("--seed expects an integer, got '" + v + "'");
      o.params.seed = uint64_t(d);
      have_seed = true;
    } else if (a == "--out") {
      o.out_dir = r.value();
    } else if (a == "--vessel") {
      o.vessel = r.value();
    } else if (a == "--own-speed") {
      auto [lo, hi] = parse_range(a, r.value(), 0.1, 100);
      o.params.own_speed_min_mps = lo;
      o.params.own_speed_max_mps = hi;
    } else if (a == "--d-safe") {
      o.params.d_safe_m = parse_number_arg(a, r.value(), 1, 10000);
    } else if (a == "--cpa-max-factor") {
      o.params.cpa_max_factor = parse_number_arg(a, r.value(), 0, 5);
    } else if (a == "--tcpa") {
      auto [lo, hi] = parse_range(a, r.value(), 1, 1e5);
      o.params.tcpa_min_s = lo;
      o.params.tcpa_max_s = hi;
      o.params.overtaking_tcpa_max_s = std::max(hi, o.params.overtaking_tcpa_max_s);
    } else if (a == "--non-cooperating") {
      o.params.non_cooperating_share = parse_number_arg(a, r.value(), 0, 1);
    } else if (a == "--force") {
      o.force = true;
    } else {
      throw std::invalid_argument("unknown argument '" + a + "'");
    }
  }
  if (help) return o;
  if (o.params.types.empty()) throw std::invalid_argument("--types is required");
  if (!have_count) throw std::invalid_argument("--count is required");
  if (!have_seed) throw std::invalid_argument("--seed is required");
  if (o.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  return o;
}

void resolve_vessel(GenerateOptions& o) {
  std::error_code ec;
  const fs::path v = fs::absolute(o.vessel, ec).lexically_normal();
  if (!fs::exists(v, ec))
    throw std::runtime_error("vessel file '" + o.vessel +
                             "' does not exist (run from the repository root or give --vessel)");
  marine::VesselParams vp;
  try {
    vp = marine::load_vessel_params(v.string());
  } catch (const std::exception& e) {
    throw std::runtime_error(v.string() + ": " + e.what());
  }
  const marine::VesselModel model(vp);
  if (o.params.own_speed_max_mps > model.max_surge_speed()) {
    std::ostringstream s;
    s << "--own-speed: " << o.params.own_speed_max_mps << " m/s is above what " << v.string()
      << " reaches at full thrust (" << model.max_surge_speed() << " m/s)";
    throw std::runtime_error(s.str());
  }
  o.params.own_vessel_file = v.string();
  if (vp.length_m > 0) o.params.own_length_m = vp.length_m;
  if (vp.width_m > 0) o.params.own_width_m = vp.width_m;
  if (!vp.name.empty()) {
    o.params.own_name = vp.name;
    o.params.own_name[0] = char(std::toupper(static_cast<unsigned char>(o.params.own_name[0])));
  }
}

int scenarios_main(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? 1 : 0;
  }
  if (args[0] != "generate") {
    std::cerr << "error: unknown subcommand '" << args[0] << "'\n" << kUsage;
    return 1;
  }
  GenerateOptions o;
  try {
    bool help = false;
    o = parse_generate_args({args.begin() + 1, args.end()}, help);
    if (help) {
      std::cout << kUsage;
      return 0;
    }
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n" << kUsage;
    return 1;
  }
  try {
    resolve_vessel(o);
    std::error_code ec;
    if (!o.force && fs::is_directory(o.out_dir, ec))
      for (const auto& f : fs::directory_iterator(o.out_dir, ec))
        if (f.path().extension() == ".yaml")
          throw std::runtime_error(o.out_dir + " already holds scenarios (" +
                                   f.path().filename().string() +
                                   "); use another folder or --force");
    auto suite = sc::generate_encounters(o.params);
    auto files = sc::write_suite(suite, o.out_dir);
    // What was written must load: the generator and the loader agree on the format.
    for (const auto& f : files)
      if (fs::path(f).extension() == ".yaml") sc::load_scenario(f);
    std::cout << "scenarios: " << suite.size() << " scenarios (seed " << o.params.seed << ") and "
              << "labels.json in " << fs::absolute(o.out_dir).lexically_normal().string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace pelorus::scenarios

// YAML loader and validation for VesselParams. Every error names the file, the
// line/column of the offending node and the dotted key path.
#include "pelorus/marine/vessel_params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>
#include <string_view>

#include "pelorus/marine/angles.hpp"

namespace pelorus::marine {
namespace {

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& path,
                         const std::string& why) const {
    std::ostringstream os;
    os << origin_;
    const YAML::Mark m = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
    if (m.line >= 0) os << ':' << (m.line + 1) << ':' << (m.column + 1);
    os << ": ";
    if (!path.empty()) os << "'" << path << "': ";
    os << why;
    throw ParamError(os.str());
  }

  /// Rejects unknown and duplicate keys in a mapping (yaml-cpp silently keeps duplicates).
  void check_keys(const YAML::Node& map, const std::string& path,
                  std::initializer_list<std::string_view> allowed) const {
    if (!map.IsMap()) fail(map, path, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>("");
      bool ok = false;
      for (auto a : allowed) ok = ok || a == key;
      const std::string full = path.empty() ? key : path + "." + key;
      if (!ok) {
        std::string list;
        for (auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(kv.first, full, "unknown key (allowed: " + list + ")");
      }
      if (!seen.insert(key).second) fail(kv.first, full, "duplicate key");
    }
  }

  double number(const YAML::Node& n, const std::string& path) const {
    if (!n.IsScalar()) fail(n, path, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, path, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(n, path, "must be finite (got " + n.Scalar() + ")");
    return v;
  }

  /// Optional number: leaves `out` unchanged if absent.
  void opt(const YAML::Node& map, const std::string& path, const char* key, double& out) const {
    const YAML::Node n = map[key];
    if (n) out = number(n, join(path, key));
  }
  void req(const YAML::Node& map, const std::string& path, const char* key, double& out) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, join(path, key), "required key missing");
    out = number(n, join(path, key));
  }
  void opt_bool(const YAML::Node& map, const std::string& path, const char* key, bool& out) const {
    const YAML::Node n = map[key];
    if (!n) return;
    try {
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, join(path, key), "expected true/false");
    }
  }
  /// [min, max] pair.
  void range(const YAML::Node& map, const std::string& path, const char* key, bool required,
             double& lo, double& hi) const {
    const YAML::Node n = map[key];
    const std::string p = join(path, key);
    if (!n) {
      if (required) fail(map, p, "required key missing");
      return;
    }
    if (!n.IsSequence() || n.size() != 2) fail(n, p, "expected [min, max]");
    lo = number(n[0], p + "[0]");
    hi = number(n[1], p + "[1]");
    if (lo > hi) fail(n, p, "min > max");
  }

  static std::string join(const std::string& a, const char* b) {
    return a.empty() ? std::string(b) : a + "." + b;
  }
  const std::string& origin() const { return origin_; }

 private:
  std::string origin_;
};

VesselParams parse_node(const YAML::Node& root, const Reader& rd) {
  VesselParams p;
  if (!root || root.IsNull()) rd.fail(root, "", "empty vessel file");
  rd.check_keys(root, "",
                {"name", "description", "length_m", "width_m", "max_speed_mps", "max_speed_kn",
                 "rigid_body", "added_mass", "linear_damping", "quadratic_damping", "cubic_damping",
                 "actuators", "autopilot"});
  if (!root["name"] || !root["name"].IsScalar()) rd.fail(root, "name", "required string missing");
  p.name = root["name"].Scalar();
  if (root["description"] && !root["description"].IsScalar())
    rd.fail(root["description"], "description", "expected a string");
  rd.req(root, "", "length_m", p.length_m);
  rd.req(root, "", "width_m", p.width_m);
  if (root["max_speed_mps"] && root["max_speed_kn"])
    rd.fail(root["max_speed_kn"], "max_speed_kn", "give max_speed_mps or max_speed_kn, not both");
  rd.opt(root, "", "max_speed_mps", p.max_speed_mps);
  if (root["max_speed_kn"]) {
    double kn = 0.0;
    rd.opt(root, "", "max_speed_kn", kn);
    p.max_speed_mps = knots2mps(kn);
  }

  const YAML::Node rb = root["rigid_body"];
  if (!rb) rd.fail(root, "rigid_body", "required section missing");
  rd.check_keys(rb, "rigid_body", {"mass_kg", "inertia_z_kgm2", "cg_x_m"});
  rd.req(rb, "rigid_body", "mass_kg", p.mass_kg);
  rd.req(rb, "rigid_body", "inertia_z_kgm2", p.inertia_z_kgm2);
  rd.opt(rb, "rigid_body", "cg_x_m", p.cg_x_m);
  if (!(p.mass_kg > 0.0)) rd.fail(rb["mass_kg"], "rigid_body.mass_kg", "must be > 0");
  if (!(p.inertia_z_kgm2 > 0.0))
    rd.fail(rb["inertia_z_kgm2"], "rigid_body.inertia_z_kgm2", "must be > 0");
  if (!(p.length_m > 0.0)) rd.fail(root["length_m"], "length_m", "must be > 0");
  if (!(p.width_m > 0.0)) rd.fail(root["width_m"], "width_m", "must be > 0");
  if (p.max_speed_mps < 0.0) rd.fail(root, "max_speed", "must be >= 0");

  // Dissipative coefficients must be <= 0 (Fossen signs); check at the node so the
  // message points at the line.
  auto nonpos = [&](const YAML::Node& sec, const std::string& path, const char* key, double& out) {
    rd.opt(sec, path, key, out);
    if (out > 0.0)
      rd.fail(sec[key], Reader::join(path, key),
              "must be <= 0 (Fossen sign convention: negative = dissipative/added mass)");
  };

  if (const YAML::Node am = root["added_mass"]) {
    rd.check_keys(am, "added_mass", {"X_udot", "Y_vdot", "Y_rdot", "N_vdot", "N_rdot"});
    nonpos(am, "added_mass", "X_udot", p.X_udot);
    nonpos(am, "added_mass", "Y_vdot", p.Y_vdot);
    rd.opt(am, "added_mass", "Y_rdot", p.Y_rdot);
    rd.opt(am, "added_mass", "N_vdot", p.N_vdot);
    nonpos(am, "added_mass", "N_rdot", p.N_rdot);
  }
  const YAML::Node ld = root["linear_damping"];
  if (!ld) rd.fail(root, "linear_damping", "required section missing");
  rd.check_keys(ld, "linear_damping", {"X_u", "Y_v", "Y_r", "N_v", "N_r"});
  nonpos(ld, "linear_damping", "X_u", p.X_u);
  nonpos(ld, "linear_damping", "Y_v", p.Y_v);
  rd.opt(ld, "linear_damping", "Y_r", p.Y_r);
  rd.opt(ld, "linear_damping", "N_v", p.N_v);
  nonpos(ld, "linear_damping", "N_r", p.N_r);
  if (const YAML::Node qd = root["quadratic_damping"]) {
    rd.check_keys(qd, "quadratic_damping", {"X_uu", "Y_vv", "N_rr"});
    nonpos(qd, "quadratic_damping", "X_uu", p.X_uu);
    nonpos(qd, "quadratic_damping", "Y_vv", p.Y_vv);
    nonpos(qd, "quadratic_damping", "N_rr", p.N_rr);
  }
  if (const YAML::Node cd = root["cubic_damping"]) {
    rd.check_keys(cd, "cubic_damping", {"X_uuu", "Y_vvv", "N_rrr"});
    nonpos(cd, "cubic_damping", "X_uuu", p.X_uuu);
    nonpos(cd, "cubic_damping", "Y_vvv", p.Y_vvv);
    nonpos(cd, "cubic_damping", "N_rrr", p.N_rrr);
  }

  const YAML::Node act = root["actuators"];
  if (!act) rd.fail(root, "actuators", "required section missing");
  rd.check_keys(act, "actuators",
                {"surge_force_n", "sway_force_n", "yaw", "rudder_lever_m", "yaw_moment_nm"});
  rd.range(act, "actuators", "surge_force_n", true, p.surge_force_min_n, p.surge_force_max_n);
  rd.range(act, "actuators", "sway_force_n", true, p.sway_force_min_n, p.sway_force_max_n);
  std::string yaw = "rudder_lever";
  if (act["yaw"]) {
    if (!act["yaw"].IsScalar()) rd.fail(act["yaw"], "actuators.yaw", "expected a string");
    yaw = act["yaw"].Scalar();
  }
  if (yaw == "rudder_lever") {
    p.yaw_actuation = YawActuation::kRudderLever;
    rd.req(act, "actuators", "rudder_lever_m", p.rudder_lever_m);
    if (!(p.rudder_lever_m > 0.0))
      rd.fail(act["rudder_lever_m"], "actuators.rudder_lever_m", "must be > 0");
    if (act["yaw_moment_nm"])
      rd.fail(act["yaw_moment_nm"], "actuators.yaw_moment_nm",
              "only used with yaw: independent (rudder_lever derives it from sway_force_n)");
  } else if (yaw == "independent") {
    p.yaw_actuation = YawActuation::kIndependent;
    rd.range(act, "actuators", "yaw_moment_nm", true, p.yaw_moment_min_nm, p.yaw_moment_max_nm);
    rd.opt(act, "actuators", "rudder_lever_m", p.rudder_lever_m);
  } else {
    rd.fail(act["yaw"], "actuators.yaw",
            "unknown value '" + yaw + "' (allowed: rudder_lever, independent)");
  }
  if (!(p.surge_force_max_n > 0.0))
    rd.fail(act["surge_force_n"], "actuators.surge_force_n", "max must be > 0");

  if (const YAML::Node ap = root["autopilot"]) {
    rd.check_keys(ap, "autopilot",
                  {"kp_u", "ki_u", "kp_psi", "kd_psi", "ki_psi", "crab_compensation",
                   "yaw_rate_max_deg_s", "crab_min_speed_mps", "crab_max_deg", "crab_filter_time_s",
                   "crab_freeze_yaw_rate_deg_s", "integral_limit_u", "integral_limit_psi"});
    AutopilotGains& g = p.autopilot;
    auto nonneg = [&](const char* key, double& out) {
      rd.opt(ap, "autopilot", key, out);
      if (out < 0.0) rd.fail(ap[key], Reader::join("autopilot", key), "must be >= 0");
    };
    nonneg("kp_u", g.kp_u);
    nonneg("ki_u", g.ki_u);
    nonneg("kp_psi", g.kp_psi);
    nonneg("kd_psi", g.kd_psi);
    nonneg("ki_psi", g.ki_psi);
    double rmax_deg = rad2deg(g.yaw_rate_max_radps);
    rd.opt(ap, "autopilot", "yaw_rate_max_deg_s", rmax_deg);
    if (rmax_deg < 0.0)
      rd.fail(ap["yaw_rate_max_deg_s"], "autopilot.yaw_rate_max_deg_s", "must be >= 0");
    g.yaw_rate_max_radps = deg2rad(rmax_deg);
    rd.opt_bool(ap, "autopilot", "crab_compensation", g.crab_compensation);
    nonneg("crab_min_speed_mps", g.crab_min_speed_mps);
    double crab_deg = rad2deg(g.crab_max_rad);
    rd.opt(ap, "autopilot", "crab_max_deg", crab_deg);
    if (crab_deg < 0.0 || crab_deg > 90.0)
      rd.fail(ap["crab_max_deg"], "autopilot.crab_max_deg", "must be in [0, 90]");
    g.crab_max_rad = deg2rad(crab_deg);
    nonneg("crab_filter_time_s", g.crab_filter_time_s);
    double frz_deg = rad2deg(g.crab_freeze_yaw_rate_radps);
    rd.opt(ap, "autopilot", "crab_freeze_yaw_rate_deg_s", frz_deg);
    if (frz_deg < 0.0)
      rd.fail(ap["crab_freeze_yaw_rate_deg_s"], "autopilot.crab_freeze_yaw_rate_deg_s",
              "must be >= 0");
    g.crab_freeze_yaw_rate_radps = deg2rad(frz_deg);
    nonneg("integral_limit_u", g.integral_limit_u);
    nonneg("integral_limit_psi", g.integral_limit_psi);
  }
  p.source = rd.origin();
  validate_vessel_params(p, rd.origin());
  return p;
}

}  // namespace

VesselParams parse_vessel_params(const std::string& yaml_text, const std::string& origin) {
  Reader rd(origin);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    std::ostringstream os;
    os << origin << ':' << (e.mark.line + 1) << ':' << (e.mark.column + 1)
       << ": YAML syntax error: " << e.msg;
    throw ParamError(os.str());
  }
  try {
    return parse_node(root, rd);
  } catch (const ParamError&) {
    throw;
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp throws during conversion still gets the file name.
    std::ostringstream os;
    os << origin << ':' << (e.mark.line + 1) << ": " << e.msg;
    throw ParamError(os.str());
  }
}

VesselParams load_vessel_params(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ParamError(path + ": cannot open vessel parameter file");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw ParamError(path + ": read error");
  return parse_vessel_params(ss.str(), path);
}

void validate_vessel_params(const VesselParams& p, const std::string& origin) {
  auto bad = [&](const std::string& field, const std::string& why) {
    throw ParamError(origin + ": '" + field + "': " + why);
  };
  const std::pair<const char*, double> all[] = {
      {"length_m", p.length_m},
      {"width_m", p.width_m},
      {"max_speed_mps", p.max_speed_mps},
      {"mass_kg", p.mass_kg},
      {"inertia_z_kgm2", p.inertia_z_kgm2},
      {"cg_x_m", p.cg_x_m},
      {"X_udot", p.X_udot},
      {"Y_vdot", p.Y_vdot},
      {"Y_rdot", p.Y_rdot},
      {"N_vdot", p.N_vdot},
      {"N_rdot", p.N_rdot},
      {"X_u", p.X_u},
      {"Y_v", p.Y_v},
      {"Y_r", p.Y_r},
      {"N_v", p.N_v},
      {"N_r", p.N_r},
      {"X_uu", p.X_uu},
      {"Y_vv", p.Y_vv},
      {"N_rr", p.N_rr},
      {"X_uuu", p.X_uuu},
      {"Y_vvv", p.Y_vvv},
      {"N_rrr", p.N_rrr},
      {"surge_force_min_n", p.surge_force_min_n},
      {"surge_force_max_n", p.surge_force_max_n},
      {"sway_force_min_n", p.sway_force_min_n},
      {"sway_force_max_n", p.sway_force_max_n},
      {"rudder_lever_m", p.rudder_lever_m},
      {"yaw_moment_min_nm", p.yaw_moment_min_nm},
      {"yaw_moment_max_nm", p.yaw_moment_max_nm},
      {"autopilot.kp_u", p.autopilot.kp_u},
      {"autopilot.ki_u", p.autopilot.ki_u},
      {"autopilot.kp_psi", p.autopilot.kp_psi},
      {"autopilot.kd_psi", p.autopilot.kd_psi},
      {"autopilot.ki_psi", p.autopilot.ki_psi},
      {"autopilot.crab_min_speed_mps", p.autopilot.crab_min_speed_mps},
      {"autopilot.crab_max_rad", p.autopilot.crab_max_rad},
      {"autopilot.crab_filter_time_s", p.autopilot.crab_filter_time_s},
      {"autopilot.yaw_rate_max_radps", p.autopilot.yaw_rate_max_radps},
      {"autopilot.crab_freeze_yaw_rate_radps", p.autopilot.crab_freeze_yaw_rate_radps},
      {"autopilot.integral_limit_u", p.autopilot.integral_limit_u},
      {"autopilot.integral_limit_psi", p.autopilot.integral_limit_psi},
  };
  for (const auto& [name, v] : all)
    if (!std::isfinite(v)) bad(name, "must be finite");
  if (!(p.mass_kg > 0.0)) bad("mass_kg", "must be > 0");
  if (!(p.inertia_z_kgm2 > 0.0)) bad("inertia_z_kgm2", "must be > 0");
  if (!(p.length_m > 0.0)) bad("length_m", "must be > 0");
  if (!(p.width_m > 0.0)) bad("width_m", "must be > 0");
  for (const auto& [name, v] : {std::pair{"X_udot", p.X_udot},
                                {"Y_vdot", p.Y_vdot},
                                {"N_rdot", p.N_rdot},
                                {"X_u", p.X_u},
                                {"Y_v", p.Y_v},
                                {"N_r", p.N_r},
                                {"X_uu", p.X_uu},
                                {"Y_vv", p.Y_vv},
                                {"N_rr", p.N_rr},
                                {"X_uuu", p.X_uuu},
                                {"Y_vvv", p.Y_vvv},
                                {"N_rrr", p.N_rrr}})
    if (v > 0.0) bad(name, "must be <= 0 (Fossen sign convention)");
  const double m22 = p.mass_kg - p.Y_vdot;
  const double m33 = p.inertia_z_kgm2 - p.N_rdot;
  const double m23 = p.mass_kg * p.cg_x_m - 0.5 * (p.Y_rdot + p.N_vdot);
  if (!(m22 * m33 - m23 * m23 > 0.0))
    bad("rigid_body/added_mass", "mass matrix is not positive definite");
  // Without any surge damping full thrust would accelerate forever.
  if (!(p.X_u < 0.0 || p.X_uu < 0.0 || p.X_uuu < 0.0))
    bad("linear_damping.X_u", "at least one surge damping term must be < 0");
  if (!(p.Y_v < 0.0 || p.Y_vv < 0.0 || p.Y_vvv < 0.0))
    bad("linear_damping.Y_v", "at least one sway damping term must be < 0");
  if (!(p.N_r < 0.0 || p.N_rr < 0.0 || p.N_rrr < 0.0))
    bad("linear_damping.N_r", "at least one yaw damping term must be < 0");
  if (p.surge_force_min_n > p.surge_force_max_n) bad("surge_force_n", "min > max");
  if (p.sway_force_min_n > p.sway_force_max_n) bad("sway_force_n", "min > max");
  if (!(p.surge_force_max_n > 0.0)) bad("surge_force_n", "max must be > 0");
  if (p.yaw_actuation == YawActuation::kRudderLever) {
    if (!(p.rudder_lever_m > 0.0)) bad("rudder_lever_m", "must be > 0");
    if (!(p.sway_force_max_n > 0.0)) bad("sway_force_n", "max must be > 0");
  } else {
    if (p.yaw_moment_min_nm > p.yaw_moment_max_nm) bad("yaw_moment_nm", "min > max");
    if (!(p.yaw_moment_max_nm > 0.0)) bad("yaw_moment_nm", "max must be > 0");
  }
  const AutopilotGains& g = p.autopilot;
  for (const auto& [name, v] :
       {std::pair{"autopilot.kp_u", g.kp_u},
        {"autopilot.ki_u", g.ki_u},
        {"autopilot.kp_psi", g.kp_psi},
        {"autopilot.kd_psi", g.kd_psi},
        {"autopilot.ki_psi", g.ki_psi},
        {"autopilot.crab_min_speed_mps", g.crab_min_speed_mps},
        {"autopilot.crab_max_rad", g.crab_max_rad},
        {"autopilot.crab_filter_time_s", g.crab_filter_time_s},
        {"autopilot.yaw_rate_max_radps", g.yaw_rate_max_radps},
        {"autopilot.crab_freeze_yaw_rate_radps", g.crab_freeze_yaw_rate_radps},
        {"autopilot.integral_limit_u", g.integral_limit_u},
        {"autopilot.integral_limit_psi", g.integral_limit_psi}})
    if (v < 0.0) bad(name, "must be >= 0");
}

VesselParams telemetron_params() {
  VesselParams p;
  p.name = "telemetron";
  p.length_m = 8.0;
  p.width_m = 3.0;
  p.max_speed_mps = knots2mps(34.0);
  p.mass_kg = 3980.0;
  p.inertia_z_kgm2 = 19703.0;
  p.X_u = -50.0;
  p.Y_v = -200.0;
  p.N_r = -1281.0;
  p.X_uu = -135.0;
  p.Y_vv = -2000.0;
  p.N_rrr = -3224.0;
  p.surge_force_min_n = -6550.0;
  p.surge_force_max_n = 13100.0;
  p.sway_force_min_n = -645.0;
  p.sway_force_max_n = 645.0;
  p.yaw_actuation = YawActuation::kRudderLever;
  p.rudder_lever_m = 4.0;
  return p;
}

}  // namespace pelorus::marine

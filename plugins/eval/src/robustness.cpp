#include "pelorus/eval/robustness.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pelorus/scenario/loader.hpp"

namespace pelorus::eval {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t p = 0;
  for (;;) {
    size_t q = s.find(sep, p);
    out.push_back(s.substr(p, q == std::string::npos ? std::string::npos : q - p));
    if (q == std::string::npos) return out;
    p = q + 1;
  }
}

bool to_num(const std::string& s, double& d) {
  char* end = nullptr;
  d = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == 0 && std::isfinite(d);
}

std::string g(double d) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", d);
  return b;
}

}  // namespace

TrackLossWindow parse_track_loss_option(const std::string& v) {
  auto f = split(v, ':');
  double id = 0, t0 = 0, dt = 0;
  if (f.size() != 3 || !to_num(f[0], id) || !to_num(f[1], t0) || !to_num(f[2], dt) || id < 0 ||
      id != std::floor(id) || id > 4294967295.0 || t0 < 0 || dt <= 0)
    throw std::invalid_argument(
        "--track-loss expects TARGET_ID:START_S:DURATION_S (target id an "
        "integer >= 0, 0 = every obstacle; start >= 0; duration > 0), "
        "got '" +
        v + "'");
  return {uint32_t(id), t0, dt};
}

void parse_false_plots_option(const std::string& v, RobustnessOptions& o) {
  auto f = split(v, ':');
  double rate = 0, scans = 1, r = 0;
  bool ok = !f.empty() && f.size() <= 3 && to_num(f[0], rate) && rate >= 0 && rate <= 1000;
  if (ok && f.size() >= 2)
    ok = to_num(f[1], scans) && scans >= 1 && scans <= 10000 && scans == std::floor(scans);
  if (ok && f.size() == 3) ok = to_num(f[2], r) && r > 200 && r <= 200000;
  if (!ok)
    throw std::invalid_argument(
        "--false-plots expects RATE_PER_SCAN[:SCANS[:MAX_RANGE_M]] (rate in [0, 1000], scans an "
        "integer in [1, 10000], max range in (200, 200000] m), got '" +
        v + "'");
  o.false_plots_per_scan = rate;
  o.false_plot_scans = int(scans);
  o.false_plot_max_range_m = r;
}

std::vector<std::string> robustness_sets(const RobustnessOptions& o) {
  std::vector<std::string> s;
  std::string loss;
  for (const auto& w : o.track_loss)
    loss += (loss.empty() ? "" : ",") + std::to_string(w.target) + ":" + g(w.start_s) + ":" +
            g(w.duration_s);
  for (const auto& n : o.radar_nodes) {
    if (!loss.empty()) s.push_back(n + ".track_loss=" + loss);
    if (o.false_plots_per_scan) {
      s.push_back(n + ".false_plots_per_scan=" + g(*o.false_plots_per_scan));
      s.push_back(n + ".false_plot_scans=" + std::to_string(o.false_plot_scans));
      if (o.false_plot_max_range_m > 0)
        s.push_back(n + ".false_plot_max_range_m=" + g(o.false_plot_max_range_m));
    }
  }
  if (o.radar_noise_scale) {
    // The two radar models express noise differently (see the header); the default node names
    // tell which is which, other names get the plot-model parameter.
    for (const auto& n : o.radar_nodes) {
      if (n == "radar_sim") {
        s.push_back(n + ".range_jitter_m=" + g(20.0 * *o.radar_noise_scale));
        s.push_back(n + ".bearing_jitter_deg=" + g(2.3 * *o.radar_noise_scale));
      } else {
        s.push_back(n + ".noise_scale=" + g(*o.radar_noise_scale));
      }
    }
  }
  return s;
}

Json robustness_json(const RobustnessOptions& o) {
  Json j = Json::object();
  Json tl = Json::array();
  for (const auto& w : o.track_loss) {
    Json x = Json::object();
    x.set("target", w.target);
    x.set("start_s", w.start_s);
    x.set("duration_s", w.duration_s);
    tl.push(std::move(x));
  }
  j.set("track_loss", tl);
  j.set("false_plots_per_scan", o.false_plots_per_scan ? Json(*o.false_plots_per_scan) : Json());
  j.set("false_plot_scans", o.false_plot_scans);
  j.set("false_plot_max_range_m",
        o.false_plot_max_range_m > 0 ? Json(o.false_plot_max_range_m) : Json());
  j.set("radar_noise_scale", o.radar_noise_scale ? Json(*o.radar_noise_scale) : Json());
  j.set("non_cooperating", o.non_cooperating);
  Json nodes = Json::array();
  for (const auto& n : o.radar_nodes) nodes.push(n);
  j.set("radar_nodes", nodes);
  return j;
}

Json track_loss_effects(const Json& robustness, const std::vector<Trajectory>& vessels,
                        const std::vector<ColavSample>& cmds) {
  Json out = robustness;
  const Json* tl = robustness.find("track_loss");
  if (!tl || !tl->is_array()) return out;
  const Trajectory* own = find_own_ship(vessels);
  Json res = Json::array();
  for (const auto& w : tl->items()) {
    const double t0 = w.num_or("start_s", 0), t1 = t0 + w.num_or("duration_s", 0);
    const uint32_t target = uint32_t(w.num_or("target", 0));
    Json r = Json::object();
    r.set("target", target);
    r.set("start_s", t0);
    r.set("end_s", t1);
    double dchi = NAN, rate = NAN, doff = NAN, dmin = NAN;
    if (own) {
      double chi0 = NAN, prev_t = NAN, prev_h = NAN;
      for (size_t i = 0; i < own->t_s.size(); ++i) {
        const double t = own->t_s[i];
        if (t < t0 || t > t1) continue;
        const auto& s = own->states[i];
        if (std::isnan(chi0)) chi0 = s.course_rad, dchi = 0, rate = 0;
        dchi = std::max(dchi, std::abs(wrap_pi(s.course_rad - chi0)));
        if (!std::isnan(prev_t) && t > prev_t)
          rate = std::max(rate, std::abs(wrap_pi(s.heading_rad - prev_h)) / (t - prev_t));
        prev_t = t, prev_h = s.heading_rad;
        for (const auto& v : vessels) {
          if (&v == own || (target != 0 && v.info.id != target)) continue;
          auto it = std::lower_bound(v.t_s.begin(), v.t_s.end(), t);
          if (it == v.t_s.end() || *it != t) continue;
          const auto& o = v.states[size_t(it - v.t_s.begin())];
          const double d = std::hypot(o.north_m - s.north_m, o.east_m - s.east_m);
          dmin = std::isnan(dmin) ? d : std::min(dmin, d);
        }
      }
    }
    // The command in effect at the window start, then every command inside the window.
    double off0 = 0;
    bool have0 = false;
    for (const auto& c : cmds) {
      if (c.t_s <= t0) off0 = c.course_offset_rad, have0 = true;
      if (c.t_s > t1) break;
      if (c.t_s < t0) continue;
      if (!have0) off0 = c.course_offset_rad, have0 = true;
      doff = std::max(std::isnan(doff) ? 0.0 : doff, std::abs(c.course_offset_rad - off0));
    }
    if (have0 && std::isnan(doff)) doff = 0;
    auto num = [](double d, double k) { return std::isnan(d) ? Json() : Json(d * k); };
    r.set("course_change_deg", num(dchi, 1 / kDeg));
    r.set("max_yaw_rate_degps", num(rate, 1 / kDeg));
    r.set("commanded_offset_change_deg", num(doff, 1 / kDeg));
    r.set("min_distance_m", num(dmin, 1));
    res.push(std::move(r));
  }
  out.set("track_loss_windows", res);
  return out;
}

std::string write_non_cooperating(const std::string& scenario, const std::string& dir,
                                  const std::string& name, int* changed) {
  namespace sc = pelorus::scenario;
  sc::Scenario s = sc::load_scenario(scenario);
  int n = 0;
  for (auto& v : s.vessels) {
    if (v.behaviour.type == sc::BehaviourType::kColregs) {
      v.behaviour.type = sc::BehaviourType::kNonCooperating;
      ++n;
    }
    v.cooperating = false;
  }
  if (changed) *changed = n;
  fs::create_directories(dir);
  fs::path out = fs::path(dir) / (name + ".yaml");
  std::string text = sc::write_scenario(s, dir);
  // Per host and process: the shards of a campaign write the same copies into one folder.
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  fs::path tmp = out;
  tmp += ".tmp." + std::string(host) + "." + std::to_string(getpid());
  {
    std::ofstream f(tmp);
    f << "# " << scenario << " with every colregs vessel non_cooperating (pelorus eval "
      << "--non-cooperating)\n"
      << text;
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, out);
  return out.string();
}

}  // namespace pelorus::eval

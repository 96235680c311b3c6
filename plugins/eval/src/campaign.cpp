#include "pelorus/eval/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "pelorus/eval/report.hpp"

namespace pelorus::eval {

namespace fs = std::filesystem;

std::map<std::string, ScenarioLabel> load_labels(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  Json j;
  try {
    j = Json::parse(ss.str());
  } catch (const JsonError& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(path + ": expected an object {name: label}");
  std::map<std::string, ScenarioLabel> out;
  for (const auto& [name, v] : j.members()) {
    auto bad = [&](const std::string& why) {
      return std::runtime_error(path + ": entry '" + name + "': " + why);
    };
    if (!v.is_object()) throw bad("expected an object");
    ScenarioLabel l;
    const Json* t = v.find("type");
    if (!t || !t->is_string() || t->str().empty()) throw bad("\"type\" must be a non-empty string");
    l.type = t->str();
    if (const Json* r = v.find("roles")) {
      if (!r->is_array()) throw bad("\"roles\" must be an array");
      for (const auto& x : r->items()) {
        if (!x.is_string() || (x.str() != "give_way" && x.str() != "stand_on"))
          throw bad("\"roles\" items must be \"give_way\" or \"stand_on\"");
        l.roles.push_back(x.str());
      }
    }
    if (const Json* e = v.find("expected_first_side"); e && !e->is_null()) {
      if (!e->is_string() || (e->str() != "starboard" && e->str() != "not-port"))
        throw bad("\"expected_first_side\" must be \"starboard\", \"not-port\" or null");
      l.expected_first_side = e->str();
    }
    out[name] = std::move(l);
  }
  return out;
}

std::optional<ScenarioLabel> label_for_scenario(const std::string& scenario_path) {
  // One suite folder is looked up by every run: parse each labels.json once.
  static std::mutex mu;
  static std::map<std::string, std::map<std::string, ScenarioLabel>> cache;
  const fs::path p(scenario_path);
  const fs::path labels = p.parent_path() / "labels.json";
  std::error_code ec;
  if (!fs::exists(labels, ec)) return std::nullopt;
  std::lock_guard<std::mutex> g(mu);
  auto it = cache.find(labels.string());
  if (it == cache.end()) it = cache.emplace(labels.string(), load_labels(labels.string())).first;
  auto l = it->second.find(p.stem().string());
  if (l == it->second.end()) return std::nullopt;
  return l->second;
}

std::optional<bool> wrong_first_side(const std::optional<std::string>& expected,
                                     const std::string& side) {
  if (!expected) return std::nullopt;
  if (*expected == "starboard") return side == "port" || side == "speed";
  return side == "port";
}

std::vector<Role> own_roles(const RunMetrics& m, const std::optional<ScenarioLabel>& label) {
  std::vector<Role> out;
  for (const auto& o : m.obstacles) {
    if (label && !label->roles.empty()) {
      const size_t k = o.id >= 1 ? size_t(o.id - 1) : label->roles.size();
      out.push_back(k >= label->roles.size()        ? Role::kNone
                    : label->roles[k] == "stand_on" ? Role::kStandOn
                                                    : Role::kGiveWay);
    } else if (o.situation == Situation::kCrossingStandOn || o.situation == Situation::kOvertaken) {
      out.push_back(Role::kStandOn);
    } else {
      out.push_back(o.situation == Situation::kNone ? Role::kNone : Role::kGiveWay);
    }
  }
  return out;
}

namespace {

bool is_manoeuvre_cmd(const ColavSample& c, const MetricParams& p) {
  return std::fabs(c.course_offset_rad) >= p.manoeuvre_course_rad - 1e-12 ||
         c.speed_factor < 1.0 - p.manoeuvre_speed_factor_eps;
}

double range_at(const Trajectory& own, const Trajectory& obs, double t) {
  auto at = [t](const Trajectory& tr) -> const VesselState& {
    auto it = std::lower_bound(tr.t_s.begin(), tr.t_s.end(), t);
    size_t i = it == tr.t_s.end() ? tr.t_s.size() - 1 : size_t(it - tr.t_s.begin());
    if (i > 0 && std::fabs(tr.t_s[i - 1] - t) <= std::fabs(tr.t_s[i] - t)) --i;
    return tr.states[i];
  };
  const auto& a = at(own);
  const auto& b = at(obs);
  return std::hypot(a.north_m - b.north_m, a.east_m - b.east_m);
}

}  // namespace

StandOnResult stand_on_broken(const std::vector<Trajectory>& vessels,
                              const std::vector<ColavSample>& cmds, const RunMetrics& m,
                              const std::vector<Role>& roles, const MetricParams& p) {
  StandOnResult r;
  const Trajectory* own = nullptr;
  for (const auto& v : vessels)
    if (v.info.own_ship) own = &v;
  if (!own || own->t_s.empty()) return r;
  auto traj = [&](uint32_t id) -> const Trajectory* {
    for (const auto& v : vessels)
      if (v.info.id == id && !v.t_s.empty()) return &v;
    return nullptr;
  };
  for (size_t k = 0; k < m.obstacles.size() && k < roles.size(); ++k) {
    if (roles[k] != Role::kStandOn) continue;
    const ObstacleResult& ok = m.obstacles[k];
    if (ok.t_detect_s < 0) continue;  // never within r_detect: no encounter
    r.applicable = true;
    const Trajectory* obs = traj(ok.id);
    if (!obs) continue;
    for (const ColavSample& c : cmds) {
      if (c.t_s < ok.t_detect_s || c.t_s > ok.t_cpa_s || !is_manoeuvre_cmd(c, p)) continue;
      const double range = range_at(*own, *obs, c.t_s);
      if (range <= p.r_stand_on_m) continue;
      bool excused = false;
      for (size_t j = 0; j < m.obstacles.size() && !excused; ++j) {
        const ObstacleResult& oj = m.obstacles[j];
        const bool give_way = j < roles.size() && roles[j] == Role::kGiveWay && oj.t_detect_s >= 0;
        excused = j != k && give_way && c.t_s >= oj.t_detect_s && c.t_s <= oj.t_cpa_s;
      }
      if (excused) continue;
      if (!r.broken || c.t_s < r.t_s) {
        r.broken = true;
        r.obstacle = ok.id;
        r.t_s = c.t_s;
        r.range_m = range;
      }
      break;
    }
  }
  return r;
}

// --- statistics ---------------------------------------------------------------

Interval wilson_interval(int k, int n, double z) {
  if (n <= 0) throw std::invalid_argument("wilson_interval: n must be > 0");
  const double ph = double(k) / n, z2 = z * z;
  const double centre = (ph + z2 / (2.0 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(ph * (1 - ph) / n + z2 / (4.0 * n * n));
  // At k = 0 and k = n the bounds are 0 and 1 exactly (not 1e-19 from rounding).
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) throw std::invalid_argument("percentile of no values");
  std::sort(v.begin(), v.end());
  const double h = (double(v.size()) - 1) * std::clamp(p, 0.0, 100.0) / 100.0;
  const size_t lo = size_t(std::floor(h));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - double(lo)) * (v[hi] - v[lo]);
}

double student_t975(int dof) {
  if (dof < 1) throw std::invalid_argument("student_t975: dof must be >= 1");
  // Exact values to 4 decimals up to 30 (standard tables); beyond, the
  // Cornish-Fisher expansion around the normal quantile (error < 1e-4).
  static const double table[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060,
                                 2.2622,  2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199,
                                 2.1098,  2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687, 2.0639,
                                 2.0595,  2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (dof <= 30) return table[dof - 1];
  const double z = 1.959963984540054, n = dof;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanCi mean_ci95(const std::vector<double>& v) {
  if (v.empty()) throw std::invalid_argument("mean of no values");
  MeanCi r;
  double s = 0;
  for (double x : v) s += x;
  r.mean = s / double(v.size());
  r.ci95 = {r.mean, r.mean};
  if (v.size() < 2) return r;
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  const double se = std::sqrt(ss / double(v.size() - 1) / double(v.size()));
  const double h = student_t975(int(v.size()) - 1) * se;
  r.ci95 = {r.mean - h, r.mean + h};
  return r;
}

namespace {

struct Acc {
  int runs = 0, analysed = 0;
  int coll = 0, ground = 0, ground_n = 0, half = 0, below = 0;
  int wrong = 0, wrong_n = 0, so = 0, so_n = 0;
  std::vector<double> ratio, switches, score;
};

bool flag(const Json& r, const char* key, bool* present = nullptr) {
  const Json* v = r.find(key);
  const bool is = v && v->is_bool();
  if (present) *present = is;
  return is && v->boolean();
}

void add(Acc& a, const Json& r) {
  ++a.runs;
  const Json* err = r.find("error");
  if (err && err->is_string()) return;
  ++a.analysed;
  a.coll += flag(r, "collision");
  bool has = false;
  const bool g = flag(r, "grounding", &has);
  a.ground += g;
  a.ground_n += has;
  if (const Json* x = r.find("min_distance_ratio"); x && x->is_number()) {
    a.ratio.push_back(x->number());
    a.half += x->number() < 0.5;
    a.below += x->number() < 1.0;
  }
  if (const Json* x = r.find("decisions_switched"); x && x->is_number())
    a.switches.push_back(x->number());
  if (const Json* x = r.find("colregs_score"); x && x->is_number()) a.score.push_back(x->number());
  const bool w = flag(r, "wrong_side", &has);
  a.wrong += w;
  a.wrong_n += has;
  const bool s = flag(r, "stand_on_broken", &has);
  a.so += s;
  a.so_n += has;
}

Json rate(int k, int n) {
  Json o = Json::object();
  o.set("count", k);
  o.set("n", n);
  if (n > 0) {
    o.set("rate", double(k) / n);
    Interval w = wilson_interval(k, n);
    Json ci = Json::array();
    ci.push(w.lo);
    ci.push(w.hi);
    o.set("ci95", ci);
  } else {
    o.set("rate", Json());
    o.set("ci95", Json());
  }
  return o;
}

Json stats(const Acc& a) {
  Json o = Json::object();
  o.set("runs", a.runs);
  o.set("analysed", a.analysed);
  o.set("collision", rate(a.coll, a.analysed));
  o.set("grounding", rate(a.ground, a.ground_n));
  o.set("below_half_dsafe", rate(a.half, int(a.ratio.size())));
  o.set("below_dsafe", rate(a.below, int(a.ratio.size())));
  o.set("wrong_side", rate(a.wrong, a.wrong_n));
  o.set("stand_on_broken", rate(a.so, a.so_n));
  Json mr = Json::object();
  const std::pair<const char*, double> pcts[] = {{"p1", 1.0}, {"p5", 5.0}, {"p50", 50.0}};
  for (const auto& [key, p] : pcts)
    mr.set(key, a.ratio.empty() ? Json() : Json(percentile(a.ratio, p)));
  o.set("min_distance_ratio", mr);
  Json sw = Json::object();
  sw.set("p50", a.switches.empty() ? Json() : Json(percentile(a.switches, 50)));
  sw.set("p95", a.switches.empty() ? Json() : Json(percentile(a.switches, 95)));
  sw.set("max", a.switches.empty() ? Json()
                                   : Json(*std::max_element(a.switches.begin(), a.switches.end())));
  o.set("switches", sw);
  Json cs = Json::object();
  if (a.score.empty()) {
    cs.set("mean", Json());
    cs.set("ci95", Json());
  } else {
    MeanCi m = mean_ci95(a.score);
    cs.set("mean", m.mean);
    Json ci = Json::array();
    ci.push(m.ci95.lo);
    ci.push(m.ci95.hi);
    cs.set("ci95", ci);
  }
  cs.set("n", int(a.score.size()));
  o.set("colregs_score", cs);
  return o;
}

std::string run_type(const Json& r) {
  const Json* t = r.find("situation_type");
  return t && t->is_string() && !t->str().empty() ? t->str() : "unlabelled";
}

}  // namespace

Json campaign_json(const Json& summary) {
  Acc all;
  std::map<std::string, Acc> by;
  std::vector<std::string> order;
  for (const auto& r : summary.items()) {
    add(all, r);
    const std::string t = run_type(r);
    if (!by.count(t)) order.push_back(t);
    add(by[t], r);
  }
  // The generator's types in their usual order, other labels as first seen, then "unlabelled".
  auto rank = [](const std::string& t) {
    static const char* known[] = {"HO", "CR_GW", "CR_SO", "OT_ing", "OT_en", "MS"};
    for (int i = 0; i < 6; ++i)
      if (t == known[i]) return i;
    return t == "unlabelled" ? 7 : 6;
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  Json out = stats(all);
  Json bt = Json::object();
  for (const auto& t : order) bt.set(t, stats(by[t]));
  // "by_type" right after "runs", as in the documented layout.
  Json o = Json::object();
  o.set("runs", all.runs);
  o.set("by_type", bt);
  for (const auto& [k, v] : out.members())
    if (k != "runs") o.set(k, v);
  return o;
}

namespace {

std::string cell(const Json* r) {
  if (!r || !r->is_object()) return "-";
  const int k = int(r->num_or("count", 0)), n = int(r->num_or("n", 0));
  if (n == 0) return "-";
  const Json* ci = r->find("ci95");
  char b[96];
  std::snprintf(b, sizeof b, "%d/%d [%.1f-%.1f%%]", k, n, 100 * ci->items()[0].number(),
                100 * ci->items()[1].number());
  return b;
}

std::string num(const Json* v, const char* fmt) {
  if (!v || !v->is_number()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, fmt, v->number());
  return b;
}

struct Row {
  std::string type;
  const Json* s;
};

std::vector<Row> rows(const Json& c) {
  std::vector<Row> out{{"all", &c}};
  if (const Json* bt = c.find("by_type"); bt && bt->is_object())
    for (const auto& [t, s] : bt->members()) out.push_back({t, &s});
  return out;
}

const char* kRateKeys[] = {"collision",   "grounding",  "below_half_dsafe",
                           "below_dsafe", "wrong_side", "stand_on_broken"};

}  // namespace

std::string campaign_table(const Json& c) {
  std::ostringstream o;
  char b[512];
  std::snprintf(b, sizeof b,
                "%-10s %5s %-20s %-20s %-20s %-20s %-20s %-20s %5s %5s %5s %7s %7s %s\n", "type",
                "runs", "contact", "grounding", "d<ds/2", "d<ds", "wrong side", "stand-on broken",
                "d1%", "d5%", "d50%", "sw p50", "sw p95", "COLREGs [95% CI]");
  o << "campaign (count/n [95% Wilson interval]; d = min distance / d_safe):\n" << b;
  for (const auto& r : rows(c)) {
    std::string cells[6];
    for (int i = 0; i < 6; ++i) cells[i] = cell(r.s->find(kRateKeys[i]));
    const Json* mr = r.s->find("min_distance_ratio");
    const Json* sw = r.s->find("switches");
    const Json* cs = r.s->find("colregs_score");
    std::string score = "-";
    if (cs && cs->find("mean") && cs->find("mean")->is_number()) {
      const auto& ci = cs->find("ci95")->items();
      std::snprintf(b, sizeof b, "%.2f [%.2f, %.2f]", cs->find("mean")->number(), ci[0].number(),
                    ci[1].number());
      score = b;
    }
    std::snprintf(b, sizeof b,
                  "%-10s %5d %-20s %-20s %-20s %-20s %-20s %-20s %5s %5s %5s %7s %7s %s\n",
                  r.type.c_str(), int(r.s->num_or("runs", 0)), cells[0].c_str(), cells[1].c_str(),
                  cells[2].c_str(), cells[3].c_str(), cells[4].c_str(), cells[5].c_str(),
                  num(mr ? mr->find("p1") : nullptr, "%.2f").c_str(),
                  num(mr ? mr->find("p5") : nullptr, "%.2f").c_str(),
                  num(mr ? mr->find("p50") : nullptr, "%.2f").c_str(),
                  num(sw ? sw->find("p50") : nullptr, "%.1f").c_str(),
                  num(sw ? sw->find("p95") : nullptr, "%.1f").c_str(), score.c_str());
    o << b;
  }
  return o.str();
}

std::string campaign_html(const Json& c) {
  std::ostringstream o;
  o << "<h2 id=\"campaign\">Campaign statistics</h2>\n"
       "<p>Counts / runs with a 95 % Wilson score interval; d = minimum distance / d_safe; "
       "situation types from the labels.json beside the scenarios (\"unlabelled\" without one). "
       "Definitions: plugins/eval/README.md. The same figures are in campaign.json.</p>\n"
       "<table><tr><th>type</th><th>runs</th><th>hull contact</th><th>grounding</th>"
       "<th>d &lt; 0.5</th><th>d &lt; 1</th><th>wrong first side</th><th>stand-on broken</th>"
       "<th>d p1</th><th>d p5</th><th>d p50</th><th>switches p50</th><th>switches p95</th>"
       "<th>switches max</th><th>COLREGs mean [95 % CI]</th></tr>\n";
  for (const auto& r : rows(c)) {
    o << "<tr><td>" << xml_escape(r.type) << "</td><td>" << int(r.s->num_or("runs", 0)) << "</td>";
    for (const char* k : kRateKeys) o << "<td>" << xml_escape(cell(r.s->find(k))) << "</td>";
    const Json* mr = r.s->find("min_distance_ratio");
    const Json* sw = r.s->find("switches");
    for (const char* k : {"p1", "p5", "p50"})
      o << "<td>" << num(mr ? mr->find(k) : nullptr, "%.2f") << "</td>";
    for (const char* k : {"p50", "p95", "max"})
      o << "<td>" << num(sw ? sw->find(k) : nullptr, "%.1f") << "</td>";
    const Json* cs = r.s->find("colregs_score");
    o << "<td>";
    if (cs && cs->find("mean") && cs->find("mean")->is_number()) {
      const auto& ci = cs->find("ci95")->items();
      char b[96];
      std::snprintf(b, sizeof b, "%.2f [%.2f, %.2f]", cs->find("mean")->number(), ci[0].number(),
                    ci[1].number());
      o << b;
    } else {
      o << "-";
    }
    o << "</td></tr>\n";
  }
  o << "</table>\n";
  return o.str();
}

}  // namespace pelorus::eval

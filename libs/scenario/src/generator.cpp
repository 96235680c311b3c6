#include "pelorus/scenario/generator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::scenario {

namespace {

constexpr double kHeadOnSector = 22.5 * kDegToRad;  // each within 22.5 deg of the other's bow
constexpr double kSternSector = 112.5 * kDegToRad;  // 22.5 deg abaft the beam, Rule 13(b)

// SplitMix64: tiny, portable and fully specified, so a seed gives the same
// files with every standard library (std::*_distribution are not).
class Rng {
 public:
  explicit Rng(uint64_t s) : s_(s) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + int(next() % uint64_t(hi - lo + 1)); }  // [lo, hi]

 private:
  uint64_t s_;
};

struct Vec {
  double n = 0, e = 0;
};
Vec operator+(Vec a, Vec b) {
  return {a.n + b.n, a.e + b.e};
}
Vec operator-(Vec a, Vec b) {
  return {a.n - b.n, a.e - b.e};
}
Vec operator*(double k, Vec a) {
  return {k * a.n, k * a.e};
}
double dot(Vec a, Vec b) {
  return a.n * b.n + a.e * b.e;
}
double norm(Vec a) {
  return std::sqrt(dot(a, a));
}
Vec polar(double course, double speed) {
  return {speed * std::cos(course), speed * std::sin(course)};
}

bool is_stand_on(EncounterType t) {
  return t == EncounterType::kCrossingStandOn || t == EncounterType::kOvertaken;
}

struct OwnDraw {
  double course = 0, speed = 0;
};

// One vessel's encounter with the own ship, or nullopt if this draw misses the
// requested type / ranges (the caller draws again).
std::optional<EncounterLabel> draw_pair(Rng& r, const GeneratorParams& p, const OwnDraw& own,
                                        EncounterType type, Vessel& v) {
  double rel_course = 0, ratio = 1;
  double tcpa_max = p.tcpa_max_s;
  switch (type) {
    case EncounterType::kHeadOn:
      rel_course = kPi + r.uniform(-35, 35) * kDegToRad;
      ratio = r.uniform(0.3, 1.6);
      break;
    case EncounterType::kCrossingGiveWay:
    case EncounterType::kCrossingStandOn:
      rel_course = r.uniform(-kPi, kPi);
      ratio = r.uniform(0.3, 1.8);
      break;
    case EncounterType::kOvertaking:
      rel_course = r.uniform(-50, 50) * kDegToRad;
      ratio = r.uniform(0.15, 0.85);
      tcpa_max = p.overtaking_tcpa_max_s;
      break;
    case EncounterType::kOvertaken:
      rel_course = r.uniform(-50, 50) * kDegToRad;
      ratio = r.uniform(1.2, 2.5);
      tcpa_max = p.overtaking_tcpa_max_s;
      break;
    case EncounterType::kMultiShip:
      throw std::logic_error("draw_pair: MS is not a pairwise type");
  }
  const double cpa = r.uniform() * p.cpa_max_factor * p.d_safe_m;
  const double side = r.uniform() < 0.5 ? -1.0 : 1.0;
  const double tcpa = r.uniform(p.tcpa_min_s, tcpa_max);
  const double behaviour_draw = r.uniform();
  const double length = r.uniform(6, 40);
  const double width = length / r.uniform(2.8, 5.0);

  const double other_speed = ratio * own.speed;
  if (other_speed < p.other_speed_min_mps || other_speed > p.other_speed_max_mps) return {};
  const double other_course = wrap_pi(own.course + rel_course);
  const Vec vo = polar(own.course, own.speed), vt = polar(other_course, other_speed);
  const Vec vr = vt - vo;
  const double vrn = norm(vr);
  if (vrn < 0.5) return {};
  // CPA point perpendicular to the relative velocity, on the drawn side.
  const Vec nrm{-vr.e / vrn, vr.n / vrn};
  const Vec p_cpa = (side * cpa) * nrm;
  const Vec p0 = p_cpa - tcpa * vr;
  const double r0 = norm(p0);
  if (r0 < p.start_range_min_m || r0 > p.start_range_max_m) return {};
  // Geometry when the range first falls to classify_range_m (straight lines).
  const double rc = std::min(p.classify_range_m, r0);
  const double b = dot(p0, vr), a = dot(vr, vr), c = dot(p0, p0) - rc * rc;
  const double disc = b * b - a * c;
  if (disc < 0) return {};
  const double tc = std::max(0.0, (-b - std::sqrt(disc)) / a);
  const Vec rel = p0 + tc * vr;  // other minus own
  const double beta = wrap_pi(std::atan2(rel.e, rel.n) - own.course);
  const double alpha = wrap_pi(std::atan2(-rel.e, -rel.n) - other_course);
  auto got = classify_pair(beta, alpha, own.speed, other_speed, p.sector_margin_rad);
  if (!got || *got != type) return {};

  EncounterLabel l;
  l.type = type;
  l.role = is_stand_on(type) ? "stand_on" : "give_way";
  l.cpa_m = cpa;
  l.tcpa_s = tcpa;
  l.start_range_m = r0;
  l.bearing_rad = beta;
  l.aspect_rad = alpha;
  l.speed_ratio = ratio;
  v.length_m = std::round(length * 10) / 10;
  v.width_m = std::round(width * 10) / 10;
  v.start.north_m = p0.n;
  v.start.east_m = p0.e;
  v.start.course_rad = other_course;
  v.start.heading_rad = other_course;
  v.start.speed_mps = other_speed;
  if (behaviour_draw < p.non_cooperating_share) {
    v.behaviour.type = BehaviourType::kNonCooperating;
    v.behaviour.wrong_way_turn = behaviour_draw < p.non_cooperating_share * p.wrong_way_share;
    v.cooperating = false;
    l.behaviour = v.behaviour.wrong_way_turn ? "wrong_way" : "non_cooperating";
  } else {
    v.behaviour.type = BehaviourType::kColregs;
    v.cooperating = true;
    l.behaviour = "colregs";
  }
  return l;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string jnum(double v, int digits) {
  std::string s = fmt::format("{:.{}f}", v, digits);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

GeneratedScenario generate_one(const GeneratorParams& p, size_t index) {
  const EncounterType type = p.types[index % p.types.size()];
  // One stream per scenario: scenario k is the same whatever the count.
  Rng seeder(p.seed);
  for (size_t i = 0; i <= index; ++i) seeder.next();
  Rng r(seeder.next() ^ (uint64_t(index) * 0xd1342543de82ef95ULL));

  GeneratedScenario g;
  g.type = type;
  Scenario& s = g.scenario;
  s.name = fmt::format("{}_{:03d}", lower(encounter_type_name(type)), index);
  s.format = SourceFormat::kPelorus;
  OwnDraw own;
  own.course = r.uniform(0, 2 * kPi);
  own.speed = std::round(r.uniform(p.own_speed_min_mps, p.own_speed_max_mps) * 100) / 100;

  std::vector<EncounterType> pairwise;
  if (type == EncounterType::kMultiShip) {
    const int n = r.integer(p.multi_min_vessels, p.multi_max_vessels);
    for (int k = 0; k < n; ++k) pairwise.push_back(EncounterType(r.integer(0, 4)));
  } else {
    pairwise.push_back(type);
  }
  constexpr int kMaxTries = 200000;
  double last_cpa = 0;
  for (size_t k = 0; k < pairwise.size(); ++k) {
    Vessel v;
    std::optional<EncounterLabel> l;
    for (int tries = 0; tries < kMaxTries && !l; ++tries) {
      l = draw_pair(r, p, own, pairwise[k], v);
      // Other vessels do not avoid each other: keep their starts apart.
      if (l)
        for (const Vessel& o : s.vessels)
          if (std::hypot(o.start.north_m - v.start.north_m, o.start.east_m - v.start.east_m) < 500)
            l.reset();
    }
    if (!l)
      throw std::runtime_error(fmt::format(
          "scenario {}: no {} geometry found in {} draws (check the speed, range and CPA limits)",
          s.name, encounter_type_name(pairwise[k]), kMaxTries));
    l->vessel = int(k + 1);
    v.name = fmt::format("{} {}", encounter_type_name(pairwise[k]), k + 1);
    g.encounters.push_back(*l);
    s.vessels.push_back(v);
    last_cpa = std::max(last_cpa, l->tcpa_s);
  }
  s.duration_s = std::ceil((last_cpa + p.after_cpa_s) / 10) * 10;
  Vessel& os = s.own_ship;
  os.name = p.own_name;
  os.params_file = p.own_vessel_file;
  os.length_m = p.own_length_m;
  os.width_m = p.own_width_m;
  os.start.course_rad = own.course;
  os.start.heading_rad = own.course;
  os.start.speed_mps = own.speed;
  // One leg well beyond where the run ends, at the start speed: without
  // avoidance the own ship sails the straight line the CPAs were computed on.
  const double leg = own.speed * s.duration_s + 2000;
  s.own_mission = {{0, 0, own.speed},
                   {leg * std::cos(own.course), leg * std::sin(own.course), own.speed}};
  g.expected_first_side = expected_first_side(pairwise);
  std::ostringstream d;
  d << "generated " << encounter_type_name(type) << " (seed " << p.seed << ", index " << index
    << "):";
  for (const auto& l : g.encounters)
    d << " " << encounter_type_name(l.type) << " " << l.behaviour << " CPA " << jnum(l.cpa_m, 1)
      << " m at " << jnum(l.tcpa_s, 0) << " s;";
  s.description = d.str();
  s.description.pop_back();
  return g;
}

}  // namespace

const char* encounter_type_name(EncounterType t) {
  switch (t) {
    case EncounterType::kHeadOn:
      return "HO";
    case EncounterType::kCrossingGiveWay:
      return "CR_GW";
    case EncounterType::kCrossingStandOn:
      return "CR_SO";
    case EncounterType::kOvertaking:
      return "OT_ing";
    case EncounterType::kOvertaken:
      return "OT_en";
    case EncounterType::kMultiShip:
      return "MS";
  }
  return "?";
}

std::optional<EncounterType> parse_encounter_type(const std::string& name) {
  for (int i = 0; i <= int(EncounterType::kMultiShip); ++i)
    if (name == encounter_type_name(EncounterType(i))) return EncounterType(i);
  return std::nullopt;
}

std::optional<EncounterType> classify_pair(double beta, double alpha, double own_speed,
                                           double other_speed, double m) {
  const double ab = std::fabs(beta), aa = std::fabs(alpha);
  auto near = [m](double x, double edge) { return m > 0 && std::fabs(x - edge) < m; };
  if (near(ab, kHeadOnSector) || near(aa, kHeadOnSector) || near(ab, kSternSector) ||
      near(aa, kSternSector) || near(ab, 0.0) || near(ab, kPi))
    return std::nullopt;
  if (ab < kHeadOnSector && aa < kHeadOnSector) return EncounterType::kHeadOn;
  const bool speed_clear = m <= 0 || std::fabs(own_speed / std::max(other_speed, 1e-9) - 1) > 0.05;
  if (aa > kSternSector && own_speed > other_speed)
    return speed_clear ? std::optional(EncounterType::kOvertaking) : std::nullopt;
  if (ab > kSternSector && other_speed > own_speed)
    return speed_clear ? std::optional(EncounterType::kOvertaken) : std::nullopt;
  if (beta > 0 && beta < kSternSector) return EncounterType::kCrossingGiveWay;
  if (beta < 0 && beta > -kSternSector) return EncounterType::kCrossingStandOn;
  return std::nullopt;
}

std::optional<std::string> expected_first_side(const std::vector<EncounterType>& pairwise) {
  std::optional<std::string> out;
  for (EncounterType t : pairwise) {
    if (t == EncounterType::kHeadOn) return std::string("starboard");
    if (t == EncounterType::kCrossingGiveWay || t == EncounterType::kCrossingStandOn)
      out = "not-port";
  }
  return out;
}

std::vector<GeneratedScenario> generate_encounters(const GeneratorParams& p) {
  if (p.types.empty()) throw std::invalid_argument("no encounter types given");
  if (p.count < 1) throw std::invalid_argument("count must be >= 1");
  if (p.own_vessel_file.empty()) throw std::invalid_argument("no own-ship vessel file");
  if (!(p.own_speed_min_mps > 0) || !(p.own_speed_max_mps >= p.own_speed_min_mps))
    throw std::invalid_argument("own-ship speed range must satisfy 0 < min <= max");
  if (!(p.d_safe_m > 0) || !(p.cpa_max_factor >= 0))
    throw std::invalid_argument("d_safe must be > 0 and the CPA factor >= 0");
  if (!(p.tcpa_min_s > 0) || p.tcpa_max_s < p.tcpa_min_s || p.overtaking_tcpa_max_s < p.tcpa_min_s)
    throw std::invalid_argument("time-to-CPA range must satisfy 0 < min <= max");
  if (!(p.classify_range_m > p.cpa_max_factor * p.d_safe_m))
    throw std::invalid_argument("classify range must exceed the largest CPA distance");
  if (p.multi_min_vessels < 2 || p.multi_max_vessels < p.multi_min_vessels)
    throw std::invalid_argument("multi-ship vessel count must satisfy 2 <= min <= max");
  std::vector<GeneratedScenario> out;
  out.reserve(size_t(p.count));
  for (int i = 0; i < p.count; ++i) out.push_back(generate_one(p, size_t(i)));
  return out;
}

std::string labels_json(const std::vector<GeneratedScenario>& suite) {
  std::ostringstream o;
  o << "{\n";
  for (size_t i = 0; i < suite.size(); ++i) {
    const auto& g = suite[i];
    o << "  \"" << g.scenario.name << "\": {\"type\": \"" << encounter_type_name(g.type)
      << "\", \"roles\": [";
    for (size_t k = 0; k < g.encounters.size(); ++k)
      o << (k ? ", " : "") << "\"" << g.encounters[k].role << "\"";
    o << "], \"expected_first_side\": "
      << (g.expected_first_side ? "\"" + *g.expected_first_side + "\"" : std::string("null"))
      << ",\n    \"encounters\": [";
    for (size_t k = 0; k < g.encounters.size(); ++k) {
      const auto& l = g.encounters[k];
      o << (k ? ",\n      " : "\n      ") << "{\"vessel\": " << l.vessel << ", \"type\": \""
        << encounter_type_name(l.type) << "\", \"role\": \"" << l.role << "\", \"behaviour\": \""
        << l.behaviour << "\", \"cpa_m\": " << jnum(l.cpa_m, 2)
        << ", \"tcpa_s\": " << jnum(l.tcpa_s, 2)
        << ", \"start_range_m\": " << jnum(l.start_range_m, 1)
        << ", \"bearing_deg\": " << jnum(l.bearing_rad / kDegToRad, 2)
        << ", \"aspect_deg\": " << jnum(l.aspect_rad / kDegToRad, 2)
        << ", \"speed_ratio\": " << jnum(l.speed_ratio, 3) << "}";
    }
    o << "]}" << (i + 1 < suite.size() ? "," : "") << "\n";
  }
  o << "}\n";
  return o.str();
}

std::vector<std::string> write_suite(const std::vector<GeneratedScenario>& suite,
                                     const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path d = fs::absolute(dir).lexically_normal();
  fs::create_directories(d);
  std::vector<std::string> files;
  auto put = [&](const fs::path& f, const std::string& text) {
    std::ofstream out(f, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + f.string());
    files.push_back(f.string());
  };
  for (const auto& g : suite)
    put(d / (g.scenario.name + ".yaml"), write_scenario(g.scenario, d.string()));
  put(d / "labels.json", labels_json(suite));
  return files;
}

}  // namespace pelorus::scenario

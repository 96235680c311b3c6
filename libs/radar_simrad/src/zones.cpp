#include "pelorus/radar_simrad/zones.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace pelorus::radar_simrad {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

[[noreturn]] void fail(size_t i, const std::string& what) {
  throw std::invalid_argument("zone " + std::to_string(i) + ": " + what);
}

double finite(const YAML::Node& n, size_t i, const std::string& key) {
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(i, "'" + key + "' is not a number");
  }
  if (!std::isfinite(v)) fail(i, "'" + key + "' is not finite");
  return v;
}

std::pair<double, double> pair_of(const YAML::Node& n, size_t i, const std::string& key) {
  if (!n.IsSequence() || n.size() != 2) fail(i, "'" + key + "' must be [min, max]");
  return {finite(n[0], i, key), finite(n[1], i, key)};
}

}  // namespace

bool zone_contains(const Zone& z, const Plot& p, double heading_rad) {
  const double dn = p.north_m - p.sensor_north_m, de = p.east_m - p.sensor_east_m;
  switch (z.shape) {
    case Zone::Shape::kRectNed:
      return p.north_m >= z.a_min && p.north_m <= z.a_max && p.east_m >= z.b_min &&
             p.east_m <= z.b_max;
    case Zone::Shape::kRectShip: {
      const double c = std::cos(heading_rad), s = std::sin(heading_rad);
      const double x = c * dn + s * de, y = -s * dn + c * de;
      return x >= z.a_min && x <= z.a_max && y >= z.b_min && y <= z.b_max;
    }
    case Zone::Shape::kSector: {
      if (p.range_m < z.range_min_m || p.range_m > z.range_max_m) return false;
      const double span = wrap_2pi(z.bearing_to_rad - z.bearing_from_rad);
      if (span == 0.0) return true;  // full circle
      const double b = z.relative ? p.bearing_rad - heading_rad : p.bearing_rad;
      return wrap_2pi(b - z.bearing_from_rad) <= span;
    }
  }
  return false;
}

std::vector<Zone> parse_zones(const std::string& yaml, bool guard) {
  std::vector<Zone> out;
  if (yaml.empty()) return out;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(std::string("not YAML: ") + e.what());
  }
  if (root.IsNull()) return out;
  if (!root.IsSequence()) throw std::invalid_argument("must be a list of zones");
  for (size_t i = 0; i < root.size(); ++i) {
    const YAML::Node n = root[i];
    if (!n.IsMap()) fail(i, "must be a map");
    Zone z;
    z.name = "zone" + std::to_string(i);
    bool sector = false, rect = false;
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      const YAML::Node& v = kv.second;
      if (k == "name") {
        z.name = v.as<std::string>();
      } else if (k == "range_m") {
        auto [a, b] = pair_of(v, i, k);
        if (a < 0 || b <= a) fail(i, "'range_m' must be [min, max] with 0 <= min < max");
        z.range_min_m = a, z.range_max_m = b, sector = true;
      } else if (k == "bearing_deg") {
        auto [a, b] = pair_of(v, i, k);
        z.bearing_from_rad = wrap_2pi(a * kDeg), z.bearing_to_rad = wrap_2pi(b * kDeg);
        sector = true;
      } else if (k == "bearing") {
        const std::string f = v.as<std::string>();
        if (f != "relative" && f != "true") fail(i, "'bearing' must be relative or true");
        z.relative = f == "relative";
      } else if (k == "rect_ned" || k == "rect_ship") {
        if (guard) fail(i, "'" + k + "': guard zones are sectors (range_m, bearing_deg)");
        if (!v.IsSequence() || v.size() != 4)
          fail(i, "'" + k + "' must be [a_min, a_max, b_min, b_max]");
        z.a_min = finite(v[0], i, k), z.a_max = finite(v[1], i, k);
        z.b_min = finite(v[2], i, k), z.b_max = finite(v[3], i, k);
        if (z.a_max <= z.a_min || z.b_max <= z.b_min) fail(i, "'" + k + "' has min >= max");
        z.shape = k == "rect_ned" ? Zone::Shape::kRectNed : Zone::Shape::kRectShip;
        rect = true;
      } else if (k == "acquire" && guard) {
        z.acquire = v.as<bool>();
      } else {
        fail(i, "unknown key '" + k + "'");
      }
    }
    if (sector && rect) fail(i, "a zone is either a sector or a rectangle");
    if (!sector && !rect) fail(i, "needs range_m/bearing_deg or a rectangle");
    out.push_back(z);
  }
  return out;
}

}  // namespace pelorus::radar_simrad

#include <cmath>
#include <fstream>
#include <sstream>

#include "pelorus/scenario/geometry.hpp"
#include "pelorus/scenario/loader.hpp"

namespace pelorus::scenario {

namespace {

std::vector<double> parse_row(const std::string& line, const std::string& path, int lineno) {
  std::vector<double> out;
  size_t pos = 0;
  int col = 1;
  while (pos <= line.size()) {
    size_t end = line.find(',', pos);
    if (end == std::string::npos) end = line.size();
    const std::string cell = line.substr(pos, end - pos);
    char* stop = nullptr;
    const double v = std::strtod(cell.c_str(), &stop);
    if (cell.empty() || stop == cell.c_str() || (*stop != '\0' && *stop != '\r') ||
        !std::isfinite(v))
      throw ScenarioError(
          path, lineno, col,
          "value " + std::to_string(out.size() + 1) + " is not a finite number ('" + cell + "')");
    out.push_back(v);
    col += static_cast<int>(end - pos) + 1;
    pos = end + 1;
  }
  return out;
}

}  // namespace

LandFileResult load_psbmpc_land_csv(const std::string& path, int utm_zone, const Origin& origin,
                                    AreaType type) {
  if (!origin.has_latlon)
    throw ScenarioError(path, 0, 0, "land polygons in UTM need a scenario origin with lat/lon");
  if (utm_zone < 1 || utm_zone > 60) throw ScenarioError(path, 0, 0, "utm_zone must be 1..60");
  std::ifstream in(path);
  if (!in) throw ScenarioError(path, 0, 0, "cannot open land polygon file");
  std::string l1, l2, l3;
  if (!std::getline(in, l1) || !std::getline(in, l2) || !std::getline(in, l3))
    throw ScenarioError(path, 0, 0, "expected 3 lines (header, eastings, northings)");
  const std::vector<double> head = parse_row(l1, path, 1);
  if (head.size() != 2 || head[0] != 2.0)
    throw ScenarioError(path, 1, 1, "header must be '2,<count>'");
  const std::vector<double> east = parse_row(l2, path, 2);
  const std::vector<double> north = parse_row(l3, path, 3);
  if (east.size() != head[1] || north.size() != head[1])
    throw ScenarioError(path, 2, 1,
                        "header announces " + std::to_string(static_cast<long>(head[1])) +
                            " columns, rows have " + std::to_string(east.size()) + " and " +
                            std::to_string(north.size()));
  LandFileResult r;
  std::vector<PointNE> poly;
  size_t first_col = 0;
  auto same = [](const PointNE& a, const PointNE& b) {
    return a.north_m == b.north_m && a.east_m == b.east_m;
  };
  auto flush = [&](size_t col) {
    // The data repeats vertices (closing vertex up to three times): zero-length
    // edges carry no geometry, drop them before the sanity checks.
    std::vector<PointNE> clean;
    for (const PointNE& p : poly)
      if (clean.empty() || !same(clean.back(), p)) clean.push_back(p);
    while (clean.size() > 1 && same(clean.front(), clean.back())) clean.pop_back();
    poly.swap(clean);
    const std::string name =
        path.substr(path.find_last_of('/') + 1) + "#" + std::to_string(r.areas.size() + r.skipped);
    if (poly.size() < 3 || std::abs(signed_area(poly)) < 1e-6) {
      ++r.skipped;
      r.warnings.push_back(name + " (columns " + std::to_string(first_col + 1) + "-" +
                           std::to_string(col) + "): degenerate polygon skipped");
    } else {
      if (find_self_intersection(poly))
        r.warnings.push_back(name + " (columns " + std::to_string(first_col + 1) + "-" +
                             std::to_string(col) +
                             "): polygon touches or crosses itself; kept (even-odd inside test)");
      r.areas.push_back({name, type, poly});
    }
    poly.clear();
  };
  for (size_t i = 0; i < east.size(); ++i) {
    if (east[i] == -1.0 && north[i] == -1.0) {
      flush(i);
      first_col = i + 1;
      continue;
    }
    if (east[i] == -1.0 || north[i] == -1.0)
      throw ScenarioError(path, east[i] == -1.0 ? 2 : 3, 0,
                          "separator -1 in only one row at column " + std::to_string(i + 1));
    const auto [lat, lon] = utm_to_latlon(utm_zone, north[i], east[i]);
    poly.push_back(latlon_to_ne(origin.lat_rad, origin.lon_rad, lat, lon));
  }
  if (!poly.empty()) flush(east.size());
  return r;
}

}  // namespace pelorus::scenario

#include "pelorus/scenario/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace pelorus::scenario {

double wrap_pi(double a) {
  if (!std::isfinite(a)) return a;
  double w = std::fmod(a + kPi, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  return w - kPi;
}

namespace {

double cross(PointNE o, PointNE a, PointNE b) {
  return (a.north_m - o.north_m) * (b.east_m - o.east_m) -
         (a.east_m - o.east_m) * (b.north_m - o.north_m);
}

bool on_segment(PointNE a, PointNE b, PointNE p) {
  return std::min(a.north_m, b.north_m) <= p.north_m &&
         p.north_m <= std::max(a.north_m, b.north_m) && std::min(a.east_m, b.east_m) <= p.east_m &&
         p.east_m <= std::max(a.east_m, b.east_m);
}

// Closed-segment intersection, including touching and collinear overlap:
// a polygon whose boundary touches itself is as unusable as a crossing one.
bool segments_intersect(PointNE p1, PointNE p2, PointNE q1, PointNE q2) {
  const double d1 = cross(q1, q2, p1);
  const double d2 = cross(q1, q2, p2);
  const double d3 = cross(p1, p2, q1);
  const double d4 = cross(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  if (d1 == 0 && on_segment(q1, q2, p1)) return true;
  if (d2 == 0 && on_segment(q1, q2, p2)) return true;
  if (d3 == 0 && on_segment(p1, p2, q1)) return true;
  if (d4 == 0 && on_segment(p1, p2, q2)) return true;
  return false;
}

}  // namespace

std::optional<std::pair<size_t, size_t>> find_self_intersection(const std::vector<PointNE>& poly) {
  const size_t n = poly.size();
  if (n < 4) {
    // A triangle cannot cross itself; it can only be degenerate (checked by area).
    return std::nullopt;
  }
  // Sweep along north: only edges whose north extents overlap can meet. Real
  // coastlines (tens of thousands of vertices) then cost about n log n
  // instead of n^2; the worst case stays quadratic.
  std::vector<size_t> order(n);
  std::vector<double> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) {
    order[i] = i;
    lo[i] = std::min(poly[i].north_m, poly[(i + 1) % n].north_m);
    hi[i] = std::max(poly[i].north_m, poly[(i + 1) % n].north_m);
  }
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return lo[a] < lo[b] || (lo[a] == lo[b] && a < b); });
  std::optional<std::pair<size_t, size_t>> best;
  for (size_t oi = 0; oi < n; ++oi) {
    const size_t i = order[oi];
    const PointNE a1 = poly[i], a2 = poly[(i + 1) % n];
    const double e_lo = std::min(a1.east_m, a2.east_m), e_hi = std::max(a1.east_m, a2.east_m);
    for (size_t oj = oi + 1; oj < n && lo[order[oj]] <= hi[i]; ++oj) {
      const size_t j = order[oj];
      const size_t x = std::min(i, j), y = std::max(i, j);
      const bool adjacent = (y == x + 1) || (x == 0 && y == n - 1);
      if (adjacent) continue;
      const PointNE b1 = poly[j], b2 = poly[(j + 1) % n];
      if (std::max(b1.east_m, b2.east_m) < e_lo || std::min(b1.east_m, b2.east_m) > e_hi) continue;
      // Report the smallest pair so the message does not depend on the sweep order.
      if (segments_intersect(a1, a2, b1, b2) && (!best || std::make_pair(x, y) < *best))
        best = std::make_pair(x, y);
    }
  }
  return best;
}

double signed_area(const std::vector<PointNE>& poly) {
  double s = 0.0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const PointNE a = poly[i], b = poly[(i + 1) % n];
    s += a.north_m * b.east_m - b.north_m * a.east_m;
  }
  return 0.5 * s;
}

bool point_in_polygon(const std::vector<PointNE>& poly, PointNE p) {
  bool inside = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const PointNE a = poly[i], b = poly[j];
    if ((a.east_m > p.east_m) != (b.east_m > p.east_m)) {
      const double n_at =
          a.north_m + (p.east_m - a.east_m) * (b.north_m - a.north_m) / (b.east_m - a.east_m);
      if (p.north_m < n_at) inside = !inside;
    }
  }
  return inside;
}

double distance_to_segment(PointNE p, PointNE a, PointNE b) {
  const double dn = b.north_m - a.north_m, de = b.east_m - a.east_m;
  const double len2 = dn * dn + de * de;
  double t = 0.0;
  if (len2 > 0.0)
    t = std::clamp(((p.north_m - a.north_m) * dn + (p.east_m - a.east_m) * de) / len2, 0.0, 1.0);
  const double qn = a.north_m + t * dn - p.north_m, qe = a.east_m + t * de - p.east_m;
  return std::hypot(qn, qe);
}

namespace {
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);

void radii(double lat, double& r_m, double& r_n) {
  const double s = std::sin(lat);
  const double w = 1.0 - kE2 * s * s;
  r_n = kA / std::sqrt(w);
  r_m = kA * (1.0 - kE2) / (w * std::sqrt(w));
}
}  // namespace

// Radii of curvature at the mid latitude: keeps the error second order in
// the distance (a few centimetres at 10 km) instead of first order (metres)
// as with the origin's radii alone.
PointNE latlon_to_ne(double lat0, double lon0, double lat, double lon) {
  double r_m, r_n;
  const double mid = 0.5 * (lat0 + lat);
  radii(mid, r_m, r_n);
  return {(lat - lat0) * r_m, wrap_pi(lon - lon0) * r_n * std::cos(mid)};
}

std::pair<double, double> ne_to_latlon(double lat0, double lon0, PointNE p) {
  // The mid latitude depends on the result: two fixed-point passes converge
  // to well below a micrometre at scenario distances.
  double lat = lat0;
  double r_m, r_n;
  for (int i = 0; i < 3; ++i) {
    radii(0.5 * (lat0 + lat), r_m, r_n);
    lat = lat0 + p.north_m / r_m;
  }
  const double mid = 0.5 * (lat0 + lat);
  radii(mid, r_m, r_n);
  return {lat, wrap_pi(lon0 + p.east_m / (r_n * std::cos(mid)))};
}

std::pair<double, double> utm_to_latlon(int zone, double north_m, double east_m) {
  // Krueger series to third order in n (sub-millimetre within a UTM zone).
  const double n = kF / (2.0 - kF);
  const double n2 = n * n, n3 = n2 * n;
  const double big_a = kA / (1.0 + n) * (1.0 + n2 / 4.0 + n2 * n2 / 64.0);
  constexpr double k0 = 0.9996;
  const double xi = north_m / (k0 * big_a);
  const double eta = (east_m - 500000.0) / (k0 * big_a);
  const double beta[3] = {n / 2.0 - 2.0 / 3.0 * n2 + 37.0 / 96.0 * n3, n2 / 48.0 + n3 / 15.0,
                          17.0 / 480.0 * n3};
  double xi_p = xi, eta_p = eta;
  for (int j = 1; j <= 3; ++j) {
    xi_p -= beta[j - 1] * std::sin(2.0 * j * xi) * std::cosh(2.0 * j * eta);
    eta_p -= beta[j - 1] * std::cos(2.0 * j * xi) * std::sinh(2.0 * j * eta);
  }
  const double chi = std::asin(std::sin(xi_p) / std::cosh(eta_p));
  const double delta[3] = {2.0 * n - 2.0 / 3.0 * n2 - 2.0 * n3, 7.0 / 3.0 * n2 - 8.0 / 5.0 * n3,
                           56.0 / 15.0 * n3};
  double lat = chi;
  for (int j = 1; j <= 3; ++j) lat += delta[j - 1] * std::sin(2.0 * j * chi);
  const double lon0 = (zone * 6.0 - 183.0) * kDegToRad;
  const double lon = lon0 + std::atan2(std::sinh(eta_p), std::cos(xi_p));
  return {lat, lon};
}

std::vector<PointNE> simplify_polygon(const std::vector<PointNE>& poly, double tolerance_m) {
  const size_t n = poly.size();
  if (n < 3 || !(tolerance_m > 0)) return poly;
  // Split the ring at vertex 0 and the vertex farthest from it, then simplify both
  // chains (iterative, so 20k-vertex coastlines need no deep recursion).
  size_t far = 0;
  double best = -1;
  for (size_t i = 1; i < n; ++i) {
    const double d = std::hypot(poly[i].north_m - poly[0].north_m, poly[i].east_m - poly[0].east_m);
    if (d > best) best = d, far = i;
  }
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  std::vector<std::pair<size_t, size_t>> stack{{0, far}, {far, n}};  // n = vertex 0 again
  auto at = [&](size_t i) { return poly[i % n]; };
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    double dmax = -1;
    size_t k = i;
    for (size_t m = i + 1; m < j; ++m) {
      const double d = distance_to_segment(at(m), at(i), at(j));
      if (d > dmax) dmax = d, k = m;
    }
    if (k != i && dmax > tolerance_m) {
      keep[k % n] = 1;
      stack.push_back({i, k});
      stack.push_back({k, j});
    }
  }
  std::vector<PointNE> out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(poly[i]);
  if (out.size() < 3 || std::abs(signed_area(out)) < 1e-6) return {};
  return out;
}

std::vector<PointNE> clip_polygon_to_box(const std::vector<PointNE>& poly, const BoxNE& box) {
  std::vector<PointNE> cur = poly, next;
  // Each of the four half-planes: inside(p) >= 0, and the intersection of an edge with its line.
  for (int side = 0; side < 4; ++side) {
    auto value = [&](PointNE p) {
      switch (side) {
        case 0:
          return p.north_m - box.min_north_m;
        case 1:
          return box.max_north_m - p.north_m;
        case 2:
          return p.east_m - box.min_east_m;
        default:
          return box.max_east_m - p.east_m;
      }
    };
    next.clear();
    const size_t n = cur.size();
    for (size_t i = 0; i < n; ++i) {
      const PointNE a = cur[i], b = cur[(i + 1) % n];
      const double va = value(a), vb = value(b);
      if (va >= 0) next.push_back(a);
      if ((va >= 0) != (vb >= 0)) {
        const double t = va / (va - vb);
        next.push_back(
            {a.north_m + t * (b.north_m - a.north_m), a.east_m + t * (b.east_m - a.east_m)});
      }
    }
    cur.swap(next);
    if (cur.empty()) return {};
  }
  // Drop repeated vertices the clip creates at corners.
  std::vector<PointNE> out;
  for (const PointNE& p : cur)
    if (out.empty() || out.back().north_m != p.north_m || out.back().east_m != p.east_m)
      out.push_back(p);
  while (out.size() > 1 && out.front().north_m == out.back().north_m &&
         out.front().east_m == out.back().east_m)
    out.pop_back();
  if (out.size() < 3 || std::abs(signed_area(out)) < 1e-6) return {};
  return out;
}

}  // namespace pelorus::scenario

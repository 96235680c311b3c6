// Small geometric helpers the scenario loader and the simulator share.
//
// Angle wrapping, polygon sanity checks (a self-crossing land polygon makes
// point-in-polygon meaningless, so the loader rejects it), and conversions
// between geodetic coordinates and the local NED frame of a scenario. The
// lat/lon <-> NED conversion is a local plane approximation on the WGS-84
// ellipsoid (radii of curvature at the mid latitude), adequate for the
// few-kilometre areas of a collision-avoidance scenario (relative distance
// error ~1e-5 at 10 km from the origin, growing with the square of the distance).
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "pelorus/scenario/scenario.hpp"

namespace pelorus::scenario {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kKnotToMps = 1852.0 / 3600.0;

/// Wraps an angle to [-pi, pi).
double wrap_pi(double a);

/// Indices (i, j) of two non-adjacent edges that intersect (edge k joins
/// vertex k and k+1 mod n), or nullopt if the polygon is simple.
std::optional<std::pair<size_t, size_t>> find_self_intersection(const std::vector<PointNE>& poly);

/// Signed area (positive when the vertices run clockwise seen from above in
/// NED, i.e. north->east->south order).
double signed_area(const std::vector<PointNE>& poly);

/// Even-odd point-in-polygon test.
bool point_in_polygon(const std::vector<PointNE>& poly, PointNE p);

/// Distance from p to segment ab.
double distance_to_segment(PointNE p, PointNE a, PointNE b);

/// Geodetic (radians) to local NED around (lat0, lon0) and back.
PointNE latlon_to_ne(double lat0_rad, double lon0_rad, double lat_rad, double lon_rad);
std::pair<double, double> ne_to_latlon(double lat0_rad, double lon0_rad, PointNE p);

/// Inverse transverse Mercator for UTM (WGS-84, northern hemisphere): zone,
/// northing, easting -> (lat, lon) in radians.
std::pair<double, double> utm_to_latlon(int zone, double north_m, double east_m);

}  // namespace pelorus::scenario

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

/// Douglas-Peucker simplification of a closed polygon: every removed vertex lies
/// within `tolerance_m` of the simplified boundary. Real charts digitise coastlines
/// at ~1 m spacing; the radar, SB-MPC and eval cost grows with the vertex count,
/// not with the shape. Fewer than 3 remaining vertices: returns an empty vector.
std::vector<PointNE> simplify_polygon(const std::vector<PointNE>& poly, double tolerance_m);

/// Axis-aligned box in the local NED frame.
struct BoxNE {
  double min_north_m = 0, max_north_m = 0, min_east_m = 0, max_east_m = 0;
};

/// Sutherland-Hodgman clip of a polygon to a box: the part of the polygon inside
/// the box (empty if none). A concave polygon that leaves and re-enters the box
/// gets edges along the box boundary (possibly overlapping back and forth); the
/// even-odd inside test stays exact for points inside the box.
std::vector<PointNE> clip_polygon_to_box(const std::vector<PointNE>& poly, const BoxNE& box);

/// Geodetic (radians) to local NED around (lat0, lon0) and back.
PointNE latlon_to_ne(double lat0_rad, double lon0_rad, double lat_rad, double lon_rad);
std::pair<double, double> ne_to_latlon(double lat0_rad, double lon0_rad, PointNE p);

/// Inverse transverse Mercator for UTM (WGS-84, northern hemisphere): zone,
/// northing, easting -> (lat, lon) in radians.
std::pair<double, double> utm_to_latlon(int zone, double north_m, double east_m);

}  // namespace pelorus::scenario

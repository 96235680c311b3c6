// WGS-84 latitude/longitude <-> local NED (north, east in metres) around a
// fixed origin, as the NMEA plugins need at their edge.
//
// A local tangent-plane approximation with the WGS-84 meridian and
// prime-vertical radii of curvature at the origin: error below 1 m within
// ~10 km of the origin at mid latitudes, which covers radar/AIS ranges of a
// harbour-sized graph. Angles in degrees here (the NMEA edge); callers convert.
#pragma once

#include <cmath>

namespace pelorus::nmea {

class LocalFrame {
 public:
  LocalFrame() = default;
  LocalFrame(double lat0_deg, double lon0_deg) : lat0_(lat0_deg), lon0_(lon0_deg) {
    constexpr double a = 6378137.0, f = 1.0 / 298.257223563;
    const double e2 = f * (2.0 - f);
    const double s = std::sin(lat0_ * kDeg);
    const double w = std::sqrt(1.0 - e2 * s * s);
    rn_ = a * (1.0 - e2) / (w * w * w);  // meridian radius
    re_ = a / w;                         // prime vertical radius
    coslat_ = std::cos(lat0_ * kDeg);
  }
  double lat0_deg() const { return lat0_; }
  double lon0_deg() const { return lon0_; }

  void to_ned(double lat_deg, double lon_deg, double& north_m, double& east_m) const {
    double dlon = lon_deg - lon0_;
    // Keep the shorter way round across the antimeridian.
    if (dlon > 180.0) dlon -= 360.0;
    if (dlon < -180.0) dlon += 360.0;
    north_m = (lat_deg - lat0_) * kDeg * rn_;
    east_m = dlon * kDeg * re_ * coslat_;
  }
  void to_latlon(double north_m, double east_m, double& lat_deg, double& lon_deg) const {
    lat_deg = lat0_ + north_m / rn_ / kDeg;
    lon_deg = lon0_ + (coslat_ > 1e-9 ? east_m / (re_ * coslat_) / kDeg : 0.0);
    if (lon_deg > 180.0) lon_deg -= 360.0;
    if (lon_deg < -180.0) lon_deg += 360.0;
  }

  static constexpr double kDeg = 3.14159265358979323846 / 180.0;

 private:
  double lat0_ = 0, lon0_ = 0;
  double rn_ = 6378137.0, re_ = 6378137.0, coslat_ = 1.0;
};

}  // namespace pelorus::nmea

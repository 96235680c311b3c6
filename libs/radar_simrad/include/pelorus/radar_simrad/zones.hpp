// Guard zones and exclusion zones (ARPA practice, IEC 62388 "acquisition/activation zones"):
// geometry tests applied to plots after extraction.
//
// A guard zone is an annular sector around the antenna; a plot inside it raises an alarm (the
// extractor node publishes the intruding plots and logs the alarm's start and end) and can be
// marked for acquisition (kPlotFlagGuardZone) so that a tracker may initiate on it at once.
// An exclusion zone drops the plots inside it: the own ship's superstructure and masts (an
// annular sector or a rectangle in the ship frame), or fixed structures (a rectangle in NED).
// Sector bearings are either relative to the bow (clockwise) or true (clockwise from north);
// a sector runs clockwise from `bearing_from` to `bearing_to` (from == to: the full circle).
#pragma once

#include <string>
#include <vector>

#include "pelorus/radar_simrad/geometry.hpp"
#include "pelorus/radar_simrad/plot_extractor.hpp"

namespace pelorus::radar_simrad {

struct Zone {
  enum class Shape { kSector, kRectNed, kRectShip } shape = Shape::kSector;
  std::string name;
  // kSector
  double range_min_m = 0, range_max_m = 1e9;
  double bearing_from_rad = 0, bearing_to_rad = 0;
  bool relative = true;  // bearings relative to the bow (else true bearings)
  // kRectNed: [north_min, north_max] x [east_min, east_max] in the graph's NED frame.
  // kRectShip: [x_min, x_max] forward x [y_min, y_max] starboard of the antenna, in m.
  double a_min = 0, a_max = 0, b_min = 0, b_max = 0;
  bool acquire = false;  // guard zones: mark their plots for acquisition
};

// True if the plot lies in the zone; `heading_rad` is the own ship's heading at the plot's time
// (needed by relative sectors and ship rectangles).
bool zone_contains(const Zone& z, const Plot& p, double heading_rad);

// Parses a YAML list of zones (see the plugin README for the keys). `guard` allows `acquire`
// and forbids rectangles (a guard zone is an annulus sector). Throws std::invalid_argument with
// a message naming the zone index and the key.
std::vector<Zone> parse_zones(const std::string& yaml, bool guard);

}  // namespace pelorus::radar_simrad

// Loading and writing scenario files.
//
// Two input formats are accepted and told apart by their content:
//  - Pelorus scenarios (`schema: pelorus.scenario/1`, documented in
//    scenarios/README.md), validated strictly: every problem is reported as a
//    ScenarioError carrying file, line, column and reason, never a crash and
//    never a silently dropped key;
//  - NTNU colav-simulator scenarios (a top-level `ship_list`), converted from
//    their UTM [north, east, speed, course-deg] convention to our local NED
//    frame. Missing map files and settings that have no Pelorus counterpart
//    become warnings in Scenario::warnings.
// write_scenario() emits the Pelorus format, so imported suites can be
// converted once and then edited by hand.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pelorus/scenario/scenario.hpp"

namespace pelorus::scenario {

/// A scenario file that cannot be used. what() is "file:line:column: reason"
/// (line and column 1-based; 0 when the problem has no position, e.g. an
/// unreadable file).
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, int line, int column, std::string reason);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string reason_;
};

struct LoadOptions {
  // Folder with vessel parameter files (configs/vessels). colav-simulator
  // model names map to "<vessel_dir>/<model>.yaml"; empty leaves the own
  // ship's params_file empty (the simulator must then be given one).
  std::string vessel_dir;
  // Extra folder searched for colav-simulator map_data_files (besides the
  // scenario's own folder).
  std::string map_dir;
};

/// Reads and validates a scenario file of either format. Throws ScenarioError.
Scenario load_scenario(const std::string& path, const LoadOptions& options = {});

/// Same, from text; `file_name` is used in messages and to resolve relative
/// paths (its folder).
Scenario parse_scenario(const std::string& text, const std::string& file_name,
                        const LoadOptions& options = {});

/// Pelorus-format YAML text of `s`. Paths are written relative to
/// `relative_to_dir` when that is non-empty. Lat/lon are not written:
/// positions are always in the local NED frame (with the origin declared).
std::string write_scenario(const Scenario& s, const std::string& relative_to_dir = {});

struct LandFileResult {
  std::vector<Area> areas;
  size_t skipped = 0;                 // degenerate polygons (< 3 vertices, zero area)
  std::vector<std::string> warnings;  // one per skipped or self-touching polygon
};

/// Reads PSB-MPC's grounding-hazard CSV (data/trondheim-land): line 1
/// "2,<N>", line 2 N UTM eastings, line 3 N UTM northings (zone `utm_zone`),
/// polygons separated by -1 in both rows, first vertex repeated at the end.
/// Vertices are converted to the local NED frame of `origin` (which needs
/// lat/lon). Real coastlines touch themselves now and then: such polygons are
/// kept with a warning (point-in-polygon uses the even-odd rule); malformed
/// numbers or rows are ScenarioErrors. Scenarios use it through `land_files`.
LandFileResult load_psbmpc_land_csv(const std::string& path, int utm_zone, const Origin& origin,
                                    AreaType type = AreaType::kLand);

}  // namespace pelorus::scenario

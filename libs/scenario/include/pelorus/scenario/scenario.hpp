// Scenario description shared by the simulator, guidance and evaluation.
//
// A Scenario is what a simulated run starts from: the own ship (vessel model,
// start state, waypoint mission with a speed per leg), any number of other
// vessels with a behaviour each, the environment (current, navigation noise)
// and land / no-go polygons. Everything in this struct is already converted to
// the internal conventions: SI units, angles in radians, positions in the local
// NED frame of the scenario origin (north, east in metres), courses clockwise
// from north. Degrees, knots and lat/lon exist only in the files (see
// scenarios/README.md for the file format) and are converted by the loader.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pelorus::scenario {

/// A point in the local NED frame (metres from the scenario origin).
struct PointNE {
  double north_m = 0.0;
  double east_m = 0.0;
};

/// A waypoint with the speed to hold on the leg that ENDS at it (sailing
/// towards it), the convention of pelorus::marine::LosGuidance. The first
/// waypoint's speed is the speed at the start of the mission.
struct Waypoint {
  double north_m = 0.0;
  double east_m = 0.0;
  double speed_mps = 0.0;
};

/// Initial state. `heading_rad` defaults to the course (no crab angle at t=0).
struct StartState {
  double north_m = 0.0;
  double east_m = 0.0;
  double course_rad = 0.0;  // clockwise from north
  double heading_rad = 0.0;
  double speed_mps = 0.0;  // over ground
};

enum class BehaviourType {
  kConstantVelocity,  // keep the start course and speed for ever
  kWaypoints,         // follow a waypoint route (LOS), then keep the last course
  kScheduled,         // constant velocity, changed at given times (manoeuvres)
  kColregs,           // route/constant velocity + a simple rule-following reaction to the own ship
  kNonCooperating     // route/constant velocity; never reacts, or turns the wrong way (port)
};

const char* to_string(BehaviourType t);

/// A scheduled change of the vessel's references at time `t_s` (seconds since
/// the start of the run). Absent fields keep their previous value.
struct Manoeuvre {
  double t_s = 0.0;
  std::optional<double> course_rad;
  std::optional<double> speed_mps;
};

/// Parameters of the simple COLREGs reaction (used by kColregs and, with a
/// port turn, by kNonCooperating with `wrong_way_turn`). The reaction is only
/// to the own ship: other obstacle vessels ignore each other.
struct ColregsParams {
  double detect_range_m = 1852.0;        // start considering the own ship inside this range
  double safe_distance_m = 185.2;        // react only if the predicted CPA is below this
  double horizon_s = 600.0;              // ... and the time to CPA is below this
  double turn_rad = 0.5235987755982988;  // 30 deg course change when giving way
  double resume_distance_m = 370.4;      // resume the route once the range opens past this
};

struct Behaviour {
  BehaviourType type = BehaviourType::kConstantVelocity;
  std::vector<Waypoint> waypoints;    // kWaypoints (required), kColregs/kNonCooperating (optional)
  std::vector<Manoeuvre> manoeuvres;  // kScheduled, sorted by t_s
  ColregsParams colregs;              // kColregs, kNonCooperating
  bool wrong_way_turn = false;        // kNonCooperating: give way by turning to port
};

/// Kinematic vessels have no hydrodynamics: course and speed follow their
/// references with bounded turn rate and acceleration.
struct KinematicLimits {
  double max_turn_rate_radps = 0.05235987755982988;  // 3 deg/s
  double max_accel_mps2 = 0.2;
};

struct Vessel {
  std::string name;
  double length_m = 0.0;
  double width_m = 0.0;
  // Absolute path of a vessel parameter file (libs/marine format), empty for a
  // kinematic vessel. The own ship always has one.
  std::string params_file;
  KinematicLimits kinematic;
  StartState start;
  Behaviour behaviour;       // the own ship's mission is in own_mission instead
  bool cooperating = false;  // sets PEL_VESSEL_COOPERATING in ground truth
  // Where the vessel was declared, for messages ("file:line").
  std::string origin_in_file;
};

/// Standard deviations of the white noise added to the published navigation
/// solution (not to the truth). Zero disables a channel.
struct NavNoise {
  double position_m = 0.0;
  double heading_rad = 0.0;
  double speed_mps = 0.0;  // applied to surge and sway
  double yaw_rate_radps = 0.0;
  double course_rad = 0.0;
};

struct Environment {
  double current_north_mps = 0.0;  // velocity of the water over ground, NED
  double current_east_mps = 0.0;
  NavNoise nav_noise;
};

enum class AreaType { kLand, kNoGo };

struct Area {
  std::string name;
  AreaType type = AreaType::kLand;
  std::vector<PointNE> vertices;  // simple polygon, not closed (first != last), NED
};

/// Geodetic anchor of the local NED frame. Positions in the scenario are
/// relative to it; lat/lon input is converted with a local flat-earth
/// (tangent-plane) approximation around it.
struct Origin {
  bool has_latlon = false;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  // For imported colav-simulator files: UTM coordinates of the origin.
  std::optional<int> utm_zone;
  double utm_north_m = 0.0;
  double utm_east_m = 0.0;
};

enum class SourceFormat { kPelorus, kColavSimulator };

struct Scenario {
  std::string name;
  std::string description;
  double duration_s = 0.0;
  Origin origin;
  Vessel own_ship;
  std::vector<Waypoint> own_mission;  // at least 2 waypoints
  std::vector<Vessel> vessels;        // other vessels, ids 1..N in this order
  Environment environment;
  std::vector<Area> areas;

  // Provenance and non-fatal findings of the loader (missing map files,
  // ignored keys of foreign formats, clamped speeds), each reported once.
  std::string source_file;
  SourceFormat format = SourceFormat::kPelorus;
  std::vector<std::string> warnings;
};

/// Limits every own-ship mission speed to `max_speed_mps` (the steady speed the
/// chosen vessel model reaches at full thrust) so that guidance asks only for
/// what the vessel can deliver. Adds one warning naming the requested and the
/// sailed speed if anything was clamped. Returns true if something changed.
bool clamp_own_speeds(Scenario& s, double max_speed_mps);

/// Moves the local NED origin to `new_origin` (given in the current frame):
/// every position is shifted and the geodetic origin updated, so the scenario
/// describes the same situation. Used to put converted suites' own ship at (0, 0).
void recenter(Scenario& s, PointNE new_origin);

}  // namespace pelorus::scenario

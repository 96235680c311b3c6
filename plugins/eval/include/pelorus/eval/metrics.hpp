// Safety and COLREGs metrics of one simulated run.
//
// Everything here is a pure function of time series already taken out of a
// recording (ground truth of every vessel, the collision-avoidance commands,
// the guidance references), so that the metrics can be unit-tested on
// synthetic trajectories without a simulator. Conventions are those of the
// project: NED frame, SI units, angles in radians clockwise from north, a
// positive course offset is a turn to starboard. The formulas are documented
// in plugins/eval/README.md; the parameter defaults follow the Woerner / Minne
// scoring as summarised in the project's SB-MPC reference notes (section 3.2),
// scaled to our safety distance where the originals used small-craft ranges.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pelorus/eval/json.hpp"

namespace pelorus::eval {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

/// Wraps to [-pi, pi).
double wrap_pi(double a);

/// One vessel's true state at one time.
struct VesselState {
  double north_m = 0, east_m = 0;
  double heading_rad = 0, course_rad = 0, speed_mps = 0;
  double v_north_mps = 0, v_east_mps = 0;
};

/// One ground-truth message: every vessel at time t_s (same order in `ids`).
struct TruthFrame {
  double t_s = 0;
  std::vector<uint32_t> ids;
  std::vector<VesselState> states;
};

struct VesselInfo {
  uint32_t id = 0;
  bool own_ship = false;
  std::string name;
  double length_m = 0, width_m = 0;
};

/// A vessel's trajectory, resampled at the truth frames where it appears.
struct Trajectory {
  VesselInfo info;
  std::vector<double> t_s;
  std::vector<VesselState> states;
};

struct ColavSample {
  double t_s = 0;
  double course_offset_rad = 0;
  double speed_factor = 1;
  bool active = false;
  int behaviour = -1;
  uint32_t mode = 0;  // pel_colav_mode_t: 0 offsets, 1 references
  double course_ref_rad = 0, speed_ref_mps = 0;
};

struct GuidanceSample {
  double t_s = 0;
  double course_rad = 0;     // chi_d
  double speed_mps = 0;      // u_d
  double cross_track_m = 0;  // positive = starboard of the path
  uint32_t leg = 0;
  bool finished = false;
};

/// One tracker track in one scan (pelorus.msg.Tracks item, position only).
struct TrackPoint {
  double t_s = 0;
  uint64_t id = 0;
  uint32_t status = 0;  // pel_track_status_t: 0 preliminary, 1 confirmed, 2 terminated
  double north_m = 0, east_m = 0;
};

/// Parameters of every metric; defaults documented in the README.
struct MetricParams {
  double d_safe_m = 185.2;
  // A manoeuvre is a command with |course offset| >= this or speed factor < 1.
  double manoeuvre_course_rad = 15 * kDeg;
  double manoeuvre_speed_factor_eps = 1e-6;
  // "Readily apparent" thresholds (rule 8(b)): course change, relative speed change.
  double apparent_course_rad = 30 * kDeg;
  double apparent_speed_frac = 0.5;
  // Minimum window after the first manoeuvre in which clarity is measured.
  double clarity_window_s = 60;
  // Woerner scoring.
  double r_detect_m = 2500;    // encounter starts (colav-simulator evaluator's first stage)
  double r_stand_on_m = 1100;  // stand-on vessel must keep course/speed outside this range
  double r_min_factor = 1.0;   // r_min = factor * d_safe
  double r_nm_factor = 0.5;    // near miss r_nm = factor * d_safe
  double gamma_nm = 0.3, gamma_col = 0.5;
  double theta_ho_rad = 13 * kDeg;
  double theta_ot_rad = 45 * kDeg;
  double theta_cr_rad = -10 * kDeg;
  double gamma_ahead_ot = 0.3, gamma_ahead_cr = 0.5;
  double gamma_ho_nsb = 0.4, gamma_ho_delay = 0.3, gamma_ho_bearing = 0.6;
  double phi_port_lim_rad = 30 * kDeg;  // port turn for a full non-starboard penalty
  double r_max_na = 0.5;                // max non-apparent penalty
  double gamma_port_17 = 0.7;           // Minne's port-turn penalty for the stand-on vessel
  // Chattering: a change of the commanded pair counts if larger than these.
  double switch_course_eps_rad = 1e-3;
  double switch_speed_eps = 1e-3;
  // Tracking quality: a confirmed track within this distance of a true
  // obstacle is associated with it; coverage counts scans with the obstacle
  // inside track_range_m of the own ship.
  double track_gate_m = 100;
  double track_range_m = 2500;
};

struct TrackingMetrics {
  bool present = false;  // tracks were recorded
  int scans = 0;
  double position_rmse_m = 0;  // over associated confirmed tracks
  int confirmed_tracks = 0;    // distinct confirmed track ids
  int false_tracks = 0;        // confirmed ids never associated with a true obstacle
  double coverage = 0;         // mean over obstacles of the share of in-range scans tracked
  int id_switches = 0;         // sum over obstacles of (distinct associated ids - 1)
};
/// The own ship among `vessels`: the one flagged own_ship, else (recordings without the
/// flag) the vessel with id 0; nullptr when there is neither.
const Trajectory* find_own_ship(const std::vector<Trajectory>& vessels);
/// Index of the sample nearest to t in the sorted times `ts` (the earlier one on a tie; 0 when
/// `ts` is empty).
size_t nearest_sample(const std::vector<double>& ts, double t);

/// `track_messages`: how many track messages the recording holds (empty ones included); with
/// none and no track points there are no tracking figures (present = false).
TrackingMetrics tracking_metrics(const std::vector<Trajectory>& vessels,
                                 const std::vector<TrackPoint>& tracks, const MetricParams& p,
                                 size_t track_messages = 0);

enum class Situation {
  kNone,
  kHeadOn,
  kCrossingGiveWay,
  kCrossingStandOn,
  kOvertaking,
  kOvertaken
};
const char* situation_name(Situation s);

/// Geometry of a pair at one time, angles relative to each vessel's heading.
struct RelativeGeometry {
  double range_m = 0;
  double beta_rad = 0;   // bearing of the obstacle from own ship, relative to own heading
  double alpha_rad = 0;  // bearing of own ship from the obstacle, relative to its heading
};
RelativeGeometry relative_geometry(const VesselState& own, const VesselState& obs);

/// Woerner-style classification from the own ship's point of view.
Situation classify(const VesselState& own, const VesselState& obs, const MetricParams& p);

/// Oriented-rectangle overlap (separating-axis test) of two hulls centred at
/// their positions, length along the heading. Zero dimensions degenerate to
/// segments / points, which never overlap unless they touch exactly.
bool hulls_overlap(const VesselState& a, double la, double wa, const VesselState& b, double lb,
                   double wb);

/// Woerner's range part of the safety score.
double range_score(double r_cpa, double r_min, double r_nm, double r_col, const MetricParams& p);

struct FirstManoeuvre {
  bool found = false;
  double t_s = 0;
  std::string side = "none";  // starboard | port | speed | none
  double course_offset_rad = 0;
  double speed_factor = 1;
};
FirstManoeuvre first_manoeuvre(const std::vector<ColavSample>& cmds, const MetricParams& p);

struct Switching {
  int decisions_switched = 0;  // changes of the commanded (offset, factor) pair
  int side_reversals = 0;      // starboard <-> port flips of the offset sign
};
Switching count_switching(const std::vector<ColavSample>& cmds, const MetricParams& p);

struct ObstacleResult {
  uint32_t id = 0;
  std::string name;
  double min_distance_m = 0;
  double t_cpa_s = 0;
  bool collision = false;         // oriented rectangles
  bool collision_circle = false;  // d < (L_own + L_obs) / 2
  Situation situation = Situation::kNone;
  double t_detect_s = -1;      // first time inside r_detect, -1 never
  double t_classified_s = -1;  // time of the geometry used for the situation (README)
  std::optional<double> range_at_manoeuvre_m;
  double alpha_cpa_rad = 0, beta_cpa_rad = 0;
  double s_range = 1, s_pose = 1, s_safety = 1;
  double p_delay = 0, p_na = 0;
  std::optional<double> s13, s14, s15, s16, s17;
  std::optional<double> score;  // score of the situation's primary rule
};

/// A land polygon (NED, metres, not closed) for the grounding check.
struct LandPolygon {
  std::string name;
  std::vector<std::array<double, 2>> vertices;  // {north_m, east_m}
};

/// Groundings: the own-ship hull (length x width rectangle centred on the truth
/// position, along the heading) touching or inside a land polygon at any sample.
struct LandMetrics {
  bool present = false;            // the scenario has land polygons
  bool grounding = false;          // hull inside / touching land at some sample
  double min_distance_m = 0;       // min over time of the hull-to-land distance (0 = contact)
  double min_distance_time_s = 0;  // when
  std::optional<double> grounding_time_s;  // first sample with contact
  std::string grounding_area;              // polygon name of that contact
};

/// Distance between the own-ship hull at `s` and polygon `poly` (0 if they overlap).
double hull_to_polygon_distance(const VesselState& s, double length_m, double width_m,
                                const std::vector<std::array<double, 2>>& poly);

/// Grounding and closest approach to land of the own ship over its trajectory.
LandMetrics land_metrics(const Trajectory& own, const std::vector<LandPolygon>& land);

struct RunMetrics {
  bool collision = false;
  bool collision_circle = false;
  double min_distance_m = 0;
  std::optional<uint32_t> min_distance_obstacle;
  double min_distance_time_s = 0;
  double d_safe_m = 0;
  double min_distance_ratio = 0;
  FirstManoeuvre manoeuvre;
  std::optional<double> range_at_manoeuvre_m;
  std::optional<double> manoeuvre_course_change_rad;  // measured max |chi - chi(t_m)|
  std::optional<double> manoeuvre_speed_change_frac;
  std::optional<double> manoeuvre_max_offset_rad;  // commanded
  std::optional<bool> manoeuvre_clear;
  std::optional<double> colregs_score;
  std::optional<double> rule13, rule14, rule15, rule16, rule17;
  double path_deviation_m = 0;
  double path_deviation_rms_m = 0;
  std::optional<double> time_lost_s;
  Switching switching;
  TrackingMetrics tracking;
  LandMetrics land;
  std::vector<ObstacleResult> obstacles;
  double duration_s = 0;
};

/// Splits truth frames into per-vessel trajectories (ordered by id).
std::vector<Trajectory> trajectories(const std::vector<TruthFrame>& frames,
                                     const std::vector<VesselInfo>& infos);

/// Path direction of each guidance leg (leg k from waypoint k to k+1), NED.
/// Empty when unknown; time lost then uses the LOS course as path direction.
struct PathInfo {
  std::vector<double> leg_course_rad;
};

RunMetrics compute_metrics(const std::vector<Trajectory>& vessels,
                           const std::vector<ColavSample>& cmds,
                           const std::vector<GuidanceSample>& guidance, const PathInfo& path,
                           const MetricParams& p);

/// The metrics as the JSON object written per run (without run identity).
Json metrics_json(const RunMetrics& m);

/// Who a run was: written next to the metrics in the per-run JSON.
struct RunIdentity {
  std::string name;      // <scenario stem>_s<seed>, the file name stem
  std::string scenario;  // absolute scenario path
  std::string graph;     // graph config used
  int64_t seed = 0;
  int exit_code = 0;      // of `pelorus run`
  std::string recording;  // relative to the output folder
  std::string error;      // analysis error, empty if the metrics are valid
};

/// Identity + metrics (metrics may be null on `error`), the per-run JSON.
Json run_json(const RunIdentity& id, const RunMetrics* m);

/// The keys every per-run JSON carries (the schema tested by eval_ tests).
const std::vector<std::string>& run_json_required_keys();

}  // namespace pelorus::eval

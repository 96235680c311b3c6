// Encounter generator: random but reproducible COLREGs situations.
//
// A hand-picked suite (Imazu, the paper's runs) is small, and parameters chosen
// on it say little about the next encounter. The generator draws encounters
// over the COLREGs situation space instead — relative bearing and aspect on both
// sides of the rule boundaries (22.5 deg head-on sector, 112.5 deg stern
// sector), speed ratios, passing distances from 0 to 1.5 d_safe, times to CPA,
// two to four other vessels at once, cooperating or not — and labels each with
// its situation type, the own ship's role towards every vessel and the side of
// the first manoeuvre the rules expect. Two seeds give two disjoint suites: one
// to choose parameters on, one to report on.
//
// Construction (all in the local NED frame, SI units, radians): for each
// vessel the generator draws the own-ship velocity, the vessel's course and
// speed relative to it, the CPA distance and side and the time to CPA, places
// the vessel where straight-line motion meets that CPA, and keeps the draw only
// if the situation at the encounter range (`classify_range_m`, 1 NM, where
// sim_world's rule-following vessels and SB-MPC start to consider each other)
// is the requested type with a margin from every sector boundary. Random
// numbers come from a SplitMix64 stream per scenario (seed, index), so scenario
// k of a suite does not depend on how many were asked for, and files are
// byte-identical for a seed on every platform.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pelorus/scenario/scenario.hpp"

namespace pelorus::scenario {

/// Situation types, seen from the own ship: head-on (Rule 14), crossing with
/// the own ship giving way (Rule 15) or standing on (Rule 17), the own ship
/// overtaking (Rule 13, gives way) or being overtaken (stands on), and a
/// multi-ship situation of several of these at once.
enum class EncounterType {
  kHeadOn,
  kCrossingGiveWay,
  kCrossingStandOn,
  kOvertaking,
  kOvertaken,
  kMultiShip
};

/// "HO", "CR_GW", "CR_SO", "OT_ing", "OT_en", "MS" (the command-line and label names).
const char* encounter_type_name(EncounterType t);
/// Inverse of encounter_type_name; nullopt for an unknown name.
std::optional<EncounterType> parse_encounter_type(const std::string& name);

/// The pairwise classification used for the labels, from the relative geometry
/// of one vessel pair: beta = bearing of the other vessel from the own ship
/// relative to the own heading, alpha = bearing of the own ship from the other
/// vessel relative to its heading (both clockwise, in (-pi, pi]), speeds over
/// ground. Head-on: |beta| and |alpha| < 22.5 deg; overtaking: |alpha| > 112.5 deg
/// and the own ship faster; overtaken: |beta| > 112.5 deg and the other faster;
/// else crossing give-way for beta in (0, 112.5 deg), stand-on for beta in
/// (-112.5 deg, 0). nullopt: none of these (e.g. a slower vessel astern).
/// `margin_rad` > 0 also returns nullopt within that margin of any boundary
/// (and for speed ratios within 5 % of 1 when speed decides).
std::optional<EncounterType> classify_pair(double beta_rad, double alpha_rad, double own_speed_mps,
                                           double other_speed_mps, double margin_rad = 0.0);

struct GeneratorParams {
  std::vector<EncounterType> types;  // scenario i has types[i % types.size()]
  int count = 0;
  uint64_t seed = 1;
  // Own ship: vessel file (absolute path), hull, speed range. The speeds must be
  // sailable by the vessel model (the command checks against its full-thrust speed).
  std::string own_vessel_file;
  std::string own_name = "Telemetron";
  double own_length_m = 8.0, own_width_m = 3.0;
  double own_speed_min_mps = 3.0, own_speed_max_mps = 8.0;
  // Encounter geometry.
  double d_safe_m = 185.2;
  double cpa_max_factor = 1.5;  // CPA distance uniform in [0, factor * d_safe]
  double tcpa_min_s = 300, tcpa_max_s = 900;
  double overtaking_tcpa_max_s = 1500;  // slow closing speeds need longer
  double start_range_min_m = 2000, start_range_max_m = 8000;
  double classify_range_m = 1852;
  double sector_margin_rad = 1.0 * 0.017453292519943295;
  double other_speed_min_mps = 1.0, other_speed_max_mps = 14.0;
  // Other vessels: share that never give way (non_cooperating), and among
  // those the share that turns to port in close situations (wrong_way_turn).
  double non_cooperating_share = 0.3;
  double wrong_way_share = 0.15;
  int multi_min_vessels = 2, multi_max_vessels = 4;  // other vessels in an MS situation
  double after_cpa_s = 240;                          // run time after the last CPA
};

/// What the generator knows about one vessel of a scenario.
struct EncounterLabel {
  int vessel = 1;  // 1..N, the scenario's vessel order (own ship is 0)
  EncounterType type = EncounterType::kHeadOn;
  std::string role;       // own ship's role: "give_way" | "stand_on"
  std::string behaviour;  // "colregs" | "non_cooperating" | "wrong_way"
  double cpa_m = 0;       // straight-line CPA distance and time from the start
  double tcpa_s = 0;
  double start_range_m = 0;
  double bearing_rad = 0;  // beta and alpha at classify_range_m
  double aspect_rad = 0;
  double speed_ratio = 0;  // other / own
};

struct GeneratedScenario {
  Scenario scenario;  // name = file stem
  EncounterType type = EncounterType::kHeadOn;
  std::vector<EncounterLabel> encounters;
  // "starboard" | "not-port" | nullopt (see expected_first_side()).
  std::optional<std::string> expected_first_side;
};

/// Expected side of the own ship's first manoeuvre towards one vessel:
/// head-on "starboard" (Rule 14: both alter to starboard), crossing give-way
/// "not-port" (Rule 15: avoid crossing ahead; slowing down is allowed), crossing
/// stand-on "not-port" (Rule 17(c): if it must act, not to port for a vessel on
/// its port side), overtaking and overtaken nullopt (either side). Several
/// vessels: the strictest of them ("starboard" over "not-port" over nullopt).
std::optional<std::string> expected_first_side(const std::vector<EncounterType>& pairwise);

/// Generates the suite. Throws std::invalid_argument for bad parameters and
/// std::runtime_error if a requested geometry cannot be drawn.
std::vector<GeneratedScenario> generate_encounters(const GeneratorParams& p);

/// DIR/labels.json text: {name: {"type", "roles": [...], "expected_first_side",
/// "encounters": [...]}} in generation order.
std::string labels_json(const std::vector<GeneratedScenario>& suite);

/// Writes every scenario as DIR/<name>.yaml (paths relative to DIR) and
/// DIR/labels.json. Returns the files written.
std::vector<std::string> write_suite(const std::vector<GeneratedScenario>& suite,
                                     const std::string& dir);

}  // namespace pelorus::scenario

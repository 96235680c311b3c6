// Scenario-based MPC collision avoidance (Kufoalor et al. 2019, Section III),
// framework independent.
//
// Every T_s the planner evaluates each control behaviour k = (chi_m^k, u_m^k) of
// the grid (13 course offsets x 3 speed factors by default): it predicts the own
// ship with the shared libs/marine model + autopilot + LOS guidance under the
// commanded chi_d + chi_m, u_d u_m, predicts every obstacle along each of its
// uncertainty branches (U_i x Psi_i, Sec. III-D) with the kinematic model, and
// scores
//
//   H^k = max_i max_b max_t ( l_i c_i R_i + mu_i + tau_i ) + mu_so,i... + f + g
//
// (see README for the exact terms). The behaviour with the smallest H^k wins; ties
// are broken towards the smaller |chi_m|, then starboard, then the higher speed, so
// the choice never depends on evaluation order.
//
// Work is organised per behaviour: each behaviour's own-ship prediction and cost
// touch only their own slot, obstacles are pre-processed once per decision, and the
// reduction runs serially in behaviour order, so running the behaviours in parallel
// threads gives bit-identical results. No heap allocation in steady state once the
// buffers have grown to the number of obstacles.
//
// Frame: NED, x north, y east, angles clockwise from north; positive course offset =
// starboard.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/predictor.hpp"
#include "pelorus/sbmpc/colregs.hpp"
#include "pelorus/sbmpc/cost.hpp"
#include "pelorus/sbmpc/cost_kernel.hpp"
#include "pelorus/sbmpc/params.hpp"

namespace pelorus::sbmpc {

/// How the cost loop is evaluated. Every variant gives bit-identical decisions (tested);
/// they differ in speed only. kAuto: the widest the CPU has (AVX2, else SSE2 on x86-64,
/// else portable). kReference: the plain scalar loop the others are checked against.
enum class CostKernel : uint32_t { kAuto = 0, kReference = 1, kPortable = 2, kSse2 = 3, kAvx2 = 4 };

/// An obstacle as the obstacle manager delivers it.
struct ObstacleInput {
  uint64_t id = 0;
  double north_m = 0, east_m = 0;
  double speed_mps = 0, course_rad = 0;  ///< over ground, course clockwise from north
  double sigma_speed_mps = 0, sigma_course_rad = 0;
  double length_m = 0;       ///< L_i (<= 0: 0)
  double loss_factor = 1.0;  ///< l_i of eq. (4)
  double age_s = 1e9;        ///< time since the source track started
};

/// One predicted obstacle motion hypothesis (constant velocity, Sec. III-D).
struct Branch {
  double speed_mps = 0, course_rad = 0;
};
/// U_i x Psi_i: speeds {u - u_br1 - min(sigma_u, sigma_u_max), u, u + u_br2 + ...} (clamped at
/// 0) times courses {chi - chi_br1 - min(sigma_chi, sigma_chi_max), chi, chi + chi_br2 + ...};
/// index = 3 * speed_index + course_index, nominal = 4. With params.branches == 1 only the
/// nominal one. Returns the count.
int obstacle_branches(const Params& p, double speed, double course, double sigma_u,
                      double sigma_chi, Branch out[9]);

/// Desired references when no waypoints are known: course-hold prediction.
struct CourseHold {
  double course_rad = 0;
  double speed_mps = 0;
};

struct DecisionInput {
  marine::VesselState own;  ///< from NavState
  /// LOS guidance with its leg state set to where the vessel is; if absent, `hold`.
  const marine::LosGuidance* los = nullptr;
  CourseHold hold;
  std::vector<ObstacleInput> obstacles;
};

struct BehaviourCost {
  double course_offset_rad = 0, speed_factor = 1;
  double total = 0, collision = 0, colregs = 0, transitional = 0, effort = 0, grounding = 0;
  uint64_t worst_obstacle = 0;
  bool worst_valid = false;
};

struct ObstacleDiag {
  uint64_t id = 0;
  Situation situation = Situation::kNone;
  uint32_t branches = 0;
  double range_m = 0, bearing_rad = 0;  ///< true bearing from own ship
  double cpa_m = 0, tcpa_s = 0;         ///< nominal branch, chosen behaviour
  double cost = 0;                      ///< this obstacle's term, chosen behaviour
  double loss_factor = 1;
  bool stand_on = false;
  bool young = false;  ///< age < min_age_s: not considered
  bool far = false;    ///< not (yet) inside d_init: not considered
};

/// How the command was chosen (see README "Decision layer").
enum class DecisionMode : uint32_t {
  kInactive = 0,
  kCost = 1,          ///< argmin H (with the side / Rule 17(c) filters)
  kHeld = 2,          ///< hysteresis: previous manoeuvre within switch_margin of the best
  kCommitted = 3,     ///< committed manoeuvre held
  kCourseChange = 4,  ///< give-way: replaced by an available readily apparent course change
  kEmergency = 5,     ///< Rule 17(b)/8(e) escalation
  kStandOn = 6,       ///< Rule 17(a)(i): current course and speed kept for a stand-on role
  kRequired = 7       ///< Rules 8(d)/17(a)(ii): replaced by a plan that passes at d_safe
};
const char* to_string(DecisionMode m);

struct Decision {
  bool active = false;
  DecisionMode mode = DecisionMode::kInactive;
  int chosen = -1;  ///< index into behaviours (always valid once decided)
  double course_offset_rad = 0;
  double speed_factor = 1;
  std::vector<BehaviourCost> behaviours;  ///< empty while inactive
  std::vector<ObstacleDiag> obstacles;    ///< sorted by id
  std::vector<std::string> warnings;      ///< rejected inputs, with reasons
};

class Sbmpc {
 public:
  /// Throws std::invalid_argument (naming the field) for bad parameters.
  Sbmpc(const Params& params, const marine::VesselParams& vessel);

  /// One decision. Never throws for bad obstacle data (rejected with a warning);
  /// throws std::invalid_argument if the own state is not finite.
  const Decision& decide(const DecisionInput& in);

  void set_grounding(GroundingMap map) { ground_ = std::move(map); }
  const Params& params() const { return p_; }
  /// Offset/factor applied last (effort term reference); reset() clears to (0, 1).
  double last_course_offset() const { return chi_last_; }
  double last_speed_factor() const { return u_last_; }
  bool active() const { return active_; }
  void reset();
  /// Index of behaviour (0, 1) in the grid, -1 if the grid lacks it.
  int nominal_index() const { return nominal_; }
  size_t behaviour_count() const { return beh_.size(); }
  size_t sample_count() const { return n_; }
  /// Selects the cost-loop variant (benchmarks, tests); false if this build or CPU lacks it
  /// (then the present one stays).
  bool set_cost_kernel(CostKernel k);
  CostKernel cost_kernel() const { return kernel_; }

 private:
  struct Beh {
    double chi, u;
  };
  struct Pre {  // one obstacle, pre-processed once per decision
    uint64_t id;
    double l, w_coll, d_safe, d_safe_sq, n0, e0, mu_so, range0, range_rate0;
    double cpa_nom0, tcpa_nom0;  // nominal branch vs behaviour (0, 1)
    double tin_nom0;             // same: first time inside d_safe_i (inf if never)
    double t_act0;               // time used for the action points (tin or tcpa)
    Situation s0;
    bool sb0, stand_on, so_candidate, passed0, cull_ok[9];
    bool doubt_sb0;  // overtaking role from our Rule 13(c) doubt band, vessel on starboard
    int nb;
    double vn[9], ve[9], sp[9];
    // Largest change of the own-to-obstacle range over one T_s: (|v_i| + max own speed) T_s.
    double step[9];
  };
  struct Acc {  // per (behaviour, obstacle) result
    double total, coll, colregs, trans;
    // Closest approach over the horizon: any branch / nominal branch (exact below d_close;
    // +inf when no interval came inside d_close), and the time of the nominal one.
    double cpa_all, cpa_nom, tcpa_nom;
  };

  void predict(size_t k, const DecisionInput& in);
  void evaluate(size_t k);
  void evaluate_reference(size_t k);
  void run_all(const DecisionInput& in);
  void sort_diag();
  size_t choose(const OwnKinematics& own0);
  bool is_manoeuvre(size_t k) const { return beh_[k].chi != 0.0 || beh_[k].u != 1.0; }
  int find_behaviour(double chi, double u) const;

  Params p_;
  FlagThresholds th_;
  marine::VesselModel model_;
  marine::Autopilot autopilot_;
  marine::PredictionConfig pcfg_;
  GroundingMap ground_;
  std::vector<Beh> beh_;
  int nominal_ = -1;
  size_t n_ = 0;  // cost samples per trajectory (t = 0 .. T)

  // Own trajectories, SoA per behaviour: beh_.size() * n_ each.
  std::vector<double> on_, oe_, ovn_, ove_, odn_, ode_, osp_;
  std::vector<marine::PredictionSample> scratch_;  // per behaviour, n_ each
  std::vector<Pre> pre_;
  // Obstacle positions per (obstacle, branch), shared by all behaviours: sample j of
  // branch b of obstacle i at [(9 i + b) * bstride_ + j] (kernel path only).
  std::vector<double> bn_, be_;
  size_t bstride_ = 0;
  // Bounding boxes per block of kernel::kBoxIntervals intervals (kernel path only): own
  // ship per behaviour at [(4 k + c) * boxstride_ + w], obstacle per (obstacle, branch) at
  // [(4 (9 i + b) + c) * boxstride_ + w]; c = min north, max north, min east, max east.
  std::vector<double> obox_, bbox_;
  size_t boxstride_ = 0;
  CostKernel kernel_ = CostKernel::kReference;
  void (*kfn_)(const kernel::ObstacleIn&, kernel::BranchAcc&) = nullptr;
  std::vector<kernel::Branch> kbr_;  // per (obstacle, branch): [9 i + b]
  std::vector<ObstacleInput> young_;
  std::vector<Acc> acc_;  // beh_.size() * obstacles
  std::vector<double> gcost_, fcost_;
  double own_speed_max_ = 0;

  // Situation per obstacle id, latched from the first classification until the
  // encounter is passed (COLREGs roles do not change during an encounter, Rule 13(d);
  // re-classifying against the own ship's manoeuvred course flips them).
  std::map<uint64_t, Situation> latched_;
  std::set<uint64_t> doubt_sb_;  // latched roles that came from overtaking_in_doubt_starboard
  std::set<uint64_t> so_ended_;  // obstacles whose give-way failed: no stand-on again
  bool nominal_done_ = false;
  // Obstacles that have been inside d_init (gate_obstacles_at_d_init).
  std::set<uint64_t> inside_;
  // Commitment (Params::commit): behaviour held, the obstacles considered when it was
  // chosen (a new one releases it) and those it was chosen for (all passed releases it).
  bool committed_ = false;
  int commit_k_ = -1;
  std::set<uint64_t> commit_ids_, commit_watch_;
  // Track continuity (Params::successor_gate_m): the obstacles considered at the last
  // decision, and the ids continued by a successor track at this one.
  struct Seen {
    double n, e;
  };
  std::map<uint64_t, Seen> seen_;
  std::set<uint64_t> superseded_;
  // Side of the first course offset of the encounter (+1 starboard, -1 port, 0 none);
  // reset when the planner becomes inactive.
  int side_ = 0;
  double chi_last_ = 0, u_last_ = 1;
  bool active_ = false;
  Decision out_;
};

}  // namespace pelorus::sbmpc

// The inner loop of the SB-MPC cost (Sbmpc::evaluate) for one (behaviour, obstacle): interval CPAs,
// the COLREGs predicates and the transitional indicator over all T_s intervals of the horizon,
// several intervals per instruction (SSE2, AVX2) or one (portable build). Every lane performs the
// same IEEE operations in the same order as the scalar reference loop (no FMA, no reciprocal
// approximations), so every variant gives bit-identical costs and CPAs; sbmpc_kernel tests check
// that against the reference.
//
// Internal to the SB-MPC core (Sbmpc holds its buffers). Plain data and constants only:
// the AVX2 variant is compiled for another instruction set, and a shared inline function
// compiled there could be the copy the linker keeps for every caller.
#pragma once

#include <cstddef>

namespace pelorus::sbmpc::kernel {

/// Accumulated over the branches of one obstacle (the scalar loop's variables).
struct BranchAcc {
  double total, coll, colregs, trans;  // max over intervals of h, c, mu, tau
  double cpa_all_sq, cpa_nom_sq;       // min squared interval CPA: any / nominal branch
  double tcpa_nom;                     // time of the nominal one
};

/// Transitional indicator of the obstacle's situation at t0, reduced to the side flag at
/// the sample (colregs.hpp transition()).
enum TransitionMode : int { kNever = 0, kStarboard = 1, kPort = 2 };

/// One branch of the obstacle.
struct Branch {
  // Samples 0 .. n-1, readable up to n - 1 + kPad; sample 0 is the position at t0 exactly.
  const double *bn, *be;
  // Bounding boxes per box block (below).
  const double *lo_n, *hi_n, *lo_e, *hi_e;
  double vn, ve, sp;              // velocity on this branch
  double ho_thr, cr_thr, ot_thr;  // -cos_ho sp, cos_cr sp, cos_ot sp
  bool moving;                    // sp > min_obstacle_speed
  // Skip test of the scalar loop: with `cull`, an interval with both ends beyond d_close
  // is not evaluated.
  bool cull;
};

/// One (behaviour, obstacle): all its branches.
struct ObstacleIn {
  // Own ship, samples 0 .. n-1, readable up to n - 1 + kPad.
  const double *on, *oe, *odn, *ode, *osp;
  // Box blocks prove the skip for kBoxIntervals intervals at once: block w holds intervals
  // 4w+1 .. 4w+4, i.e. samples 4w .. 4w+4 (clipped to n-1), and the bounding boxes of
  // those samples of the own ship (o*) and of each branch are given per block (readable
  // up to the block count rounded up to 4). A block whose boxes are more than
  // sqrt(box_thr) apart (box_thr > dclose2 with a rounding margin) has every sample beyond
  // d_close, so none of its intervals is evaluated.
  const double *olo_n, *ohi_n, *olo_e, *ohi_e;
  size_t n;
  double dclose2, d_safe_sq, ts, box_thr;
  const Branch* branch;
  int branches;
  int nominal;  // the branch whose CPA goes to cpa_nom_sq / tcpa_nom
  bool rules;   // w_rule > 0: COLREGs and transitional terms inside d_close
  double cos_ah, cos_abaft;
  TransitionMode trans_mode;
  double mu, tau;  // values of the two terms when their indicator is set
  // Intervals whose CPA is inside d_safe_i: the collision term is added by the caller (in
  // its own instruction set), with this interval's mu and tau; j is the interval's end
  // sample, s the fraction, l2 the squared chord.
  void (*collision)(void* ctx, BranchAcc& acc, size_t j, double s, double l2, double dmin_sq,
                    double mu, double tau);
  void* ctx;
};

inline constexpr size_t kPad = 8;
inline constexpr size_t kBoxIntervals = 4;
/// Box blocks for n samples, and the padded length of a per-block array.
inline constexpr size_t box_blocks(size_t n) {
  return n > 1 ? (n - 1 + kBoxIntervals - 1) / kBoxIntervals : 0;
}
inline constexpr size_t box_stride(size_t n) {
  return box_blocks(n) + 4;
}

/// Accumulates the obstacle's terms over its branches into acc (initialised by the caller:
/// 0 for the terms, +inf for the CPAs).
void obstacle_cost_scalar(const ObstacleIn& in, BranchAcc& acc);
void obstacle_cost_sse2(const ObstacleIn& in, BranchAcc& acc);  // x86-64 only
void obstacle_cost_avx2(const ObstacleIn& in, BranchAcc& acc);  // x86-64 with AVX2 only
bool have_sse2();
bool have_avx2();

}  // namespace pelorus::sbmpc::kernel

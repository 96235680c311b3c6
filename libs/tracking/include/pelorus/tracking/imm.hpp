// Interacting multiple model (IMM, Blom & Bar-Shalom 1988) steps shared by the radar trackers:
// the mixing of the mode-conditioned estimates before prediction and the moment matching of a
// Gaussian mixture into one mean and covariance (what a track exports). The trackers' IMM runs
// two NCV models of low and high process noise, the approach of VIMMJIPDA (Brekke et al.), so
// that a target holding course keeps a tight filter and a turning one is still followed.
//
// Mode transitions are a symmetric Markov chain whose switching probability p is given per
// reference interval T_ref and scaled to the actual interval T: s = 1 - (1 - p)^(T / T_ref).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "pelorus/tracking/models.hpp"

namespace pelorus::tracking {

// Probability of leaving a mode over T for a chain with probability p per T_ref.
inline double imm_switch_over(double p, double T, double T_ref) {
  return 1.0 - std::pow(1.0 - p, T / T_ref);
}

// Moment matching: the mean and covariance of the mixture sum_m mu_m N(x_m, P_m),
// P = sum_m mu_m (P_m + (x_m - x)(x_m - x)^T). mu must sum to 1.
template <int M>
inline void moment_match(const std::array<double, M>& mu, const std::array<Vec4, M>& xs,
                         const std::array<Mat4, M>& Ps, Vec4* x, Mat4* P) {
  Vec4 xm = Vec4::Zero();
  for (int m = 0; m < M; ++m) xm += mu[m] * xs[m];
  Mat4 Pm = Mat4::Zero();
  for (int m = 0; m < M; ++m) {
    const Vec4 d = xs[m] - xm;
    Pm += mu[m] * (Ps[m] + d * d.transpose());
  }
  *x = xm;
  *P = 0.5 * (Pm + Pm.transpose());
}

// IMM mixing with transition matrix pi (pi[i][j] = P(mode j now | mode i before)): the
// predicted mode probabilities c_j = sum_i pi_ij mu_i and, per mode j, the mixed initial
// condition sum_i mu_{i|j} N(x_i, P_i), mu_{i|j} = pi_ij mu_i / c_j, moment matched.
template <int M>
inline void imm_mix(const std::array<double, M>& mu, const std::array<std::array<double, M>, M>& pi,
                    const std::array<Vec4, M>& xs, const std::array<Mat4, M>& Ps,
                    std::array<double, M>* c, std::array<Vec4, M>* x0, std::array<Mat4, M>* P0) {
  for (int j = 0; j < M; ++j) {
    double cj = 0.0;
    for (int i = 0; i < M; ++i) cj += pi[i][j] * mu[i];
    (*c)[j] = cj;
    std::array<double, M> w{};
    for (int i = 0; i < M; ++i) w[i] = cj > 0.0 ? pi[i][j] * mu[i] / cj : (i == j ? 1.0 : 0.0);
    moment_match<M>(w, xs, Ps, &(*x0)[j], &(*P0)[j]);
  }
}

// Symmetric transition matrix of two modes leaving each other with probability s.
inline std::array<std::array<double, 2>, 2> imm_transition_2(double s) {
  return {{{1.0 - s, s}, {s, 1.0 - s}}};
}

}  // namespace pelorus::tracking

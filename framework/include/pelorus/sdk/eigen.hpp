// SPDX-License-Identifier: Apache-2.0
// Pelorus C++ SDK: Eigen views on ABI message fields.
//
// The ABI stores matrices as row-major double arrays; these helpers map them
// without copying so that filter code reads naturally.
#pragma once

#include <pelorus/abi/messages.h>

#include <Eigen/Core>

namespace pelorus {

using Mat4RowMajor = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
using Mat2RowMajor = Eigen::Matrix<double, 2, 2, Eigen::RowMajor>;

inline Eigen::Map<const Eigen::Vector4d> state_of(const pel_track_t& t) {
  return Eigen::Map<const Eigen::Vector4d>(t.state);
}
inline Eigen::Map<Eigen::Vector4d> state_of(pel_track_t& t) {
  return Eigen::Map<Eigen::Vector4d>(t.state);
}
inline Eigen::Map<const Mat4RowMajor> cov_of(const pel_track_t& t) {
  return Eigen::Map<const Mat4RowMajor>(t.cov);
}
inline Eigen::Map<Mat4RowMajor> cov_of(pel_track_t& t) {
  return Eigen::Map<Mat4RowMajor>(t.cov);
}
inline Eigen::Map<const Mat4RowMajor> cov_of(const pel_obstacle_t& o) {
  return Eigen::Map<const Mat4RowMajor>(o.cov);
}
inline Eigen::Map<Mat4RowMajor> cov_of(pel_obstacle_t& o) {
  return Eigen::Map<Mat4RowMajor>(o.cov);
}
inline Eigen::Map<const Mat2RowMajor> cov_of(const pel_radar_plot_t& p) {
  return Eigen::Map<const Mat2RowMajor>(p.cov_ne);
}
inline Eigen::Map<Mat2RowMajor> cov_of(pel_radar_plot_t& p) {
  return Eigen::Map<Mat2RowMajor>(p.cov_ne);
}

}  // namespace pelorus

// The tracker's motion and measurement models, under the names the IPDA code
// uses. The one implementation lives in libs/tracking (shared with JIPDA).
#pragma once

#include "pelorus/tracking/models.hpp"

namespace pelorus::ipda {

using tracking::Mat2;
using tracking::Mat24;
using tracking::Mat4;
using tracking::Mat42;
using tracking::Vec2;
using tracking::Vec4;

using tracking::gate_threshold_2dof;
using tracking::ncv_process_noise;
using tracking::ncv_transition;
using tracking::polar_to_ned_covariance;
using tracking::polar_to_ned_covariance_at;
using tracking::position_matrix;

}  // namespace pelorus::ipda

// Umbrella header of pelorus::marine: vessel model, autopilot, LOS guidance and
// the SB-MPC own-ship predictor.
#pragma once

#include "pelorus/marine/angles.hpp"
#include "pelorus/marine/autopilot.hpp"
#include "pelorus/marine/los_guidance.hpp"
#include "pelorus/marine/predictor.hpp"
#include "pelorus/marine/vessel_model.hpp"
#include "pelorus/marine/vessel_params.hpp"

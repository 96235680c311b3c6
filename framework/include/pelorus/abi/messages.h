/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: all message types in one include. */
#ifndef PELORUS_ABI_MESSAGES_H
#define PELORUS_ABI_MESSAGES_H
#include "msg/ais.h"
#include "msg/control.h"
#include "msg/ground_truth.h"
#include "msg/nav_state.h"
#include "msg/obstacles.h"
#include "msg/radar.h"
#include "msg/tracks.h"
#endif

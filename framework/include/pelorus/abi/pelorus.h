/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: one include for plugin authors writing plain C. */
#ifndef PELORUS_ABI_PELORUS_H
#define PELORUS_ABI_PELORUS_H
#include "messages.h"
#include "plugin.h"
#include "schema.h"
#include "transport.h"
#include "types.h"
#include "version.h"
#endif

/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: version numbers and the compatibility rule.
 *
 * The ABI version is independent of the product version. A host loads a plugin
 * library when the majors are equal and the plugin's minor is not newer than the
 * host's minor: minors only ever append fields (guarded by struct_size) and
 * functions at the end of tables. The full policy is in abi/README.md. */
#ifndef PELORUS_ABI_VERSION_H
#define PELORUS_ABI_VERSION_H

#include <stdint.h>

#define PEL_ABI_VERSION_MAJOR 1u
#define PEL_ABI_VERSION_MINOR 2u
#define PEL_ABI_VERSION_PATCH 0u

#ifdef __cplusplus
extern "C" {
#endif

typedef struct pel_version {
  uint32_t major;
  uint32_t minor;
  uint32_t patch;
} pel_version_t;

#define PEL_ABI_VERSION_INIT \
  { PEL_ABI_VERSION_MAJOR, PEL_ABI_VERSION_MINOR, PEL_ABI_VERSION_PATCH }

/* Non-zero when a plugin built against `plugin` may be loaded by a host built against `host`. */
static inline int pel_abi_compatible(pel_version_t host, pel_version_t plugin) {
  return host.major == plugin.major && plugin.minor <= host.minor;
}

#ifdef __cplusplus
}
#endif
#endif

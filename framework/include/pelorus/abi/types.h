/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: the small vocabulary every other ABI header uses.
 *
 * Status codes, log levels, the message header every message struct starts
 * with, and the span used for variable-length data. Everything here is plain
 * C99 with fixed-width types so that a plugin built with any compiler and any
 * C++ standard library talks to any host. */
#ifndef PELORUS_ABI_TYPES_H
#define PELORUS_ABI_TYPES_H

#include <stddef.h>
#include <stdint.h>

#include "version.h"

#if defined(_WIN32)
#define PEL_EXPORT __declspec(dllexport)
#else
#define PEL_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Every fallible ABI call returns one of these. Details go to last_error(). */
typedef enum pel_status {
  PEL_OK = 0,
  PEL_ERR_INVALID_ARGUMENT = 1, /* a caller passed something malformed */
  PEL_ERR_CONFIG = 2,           /* parameters or wiring unusable */
  PEL_ERR_RUNTIME = 3,          /* the operation failed; the instance is still usable */
  PEL_ERR_FATAL = 4,            /* the instance is unusable from now on */
  PEL_ERR_NOT_FOUND = 5,        /* unknown id, port, parameter or extension */
  PEL_ERR_UNSUPPORTED = 6,      /* a valid request this implementation cannot serve */
  PEL_ERR_WRONG_STATE = 7       /* a lifecycle call out of order */
} pel_status_t;

typedef enum pel_log_level {
  PEL_LOG_TRACE = 0,
  PEL_LOG_DEBUG = 1,
  PEL_LOG_INFO = 2,
  PEL_LOG_WARN = 3,
  PEL_LOG_ERROR = 4
} pel_log_level_t;

/* First member of every message struct. struct_size is the size of the whole
 * message struct as its producer compiled it, so that consumers of an older
 * minor version can read a newer producer's message and vice versa. */
typedef struct pel_header {
  uint32_t struct_size;
  uint32_t flags;   /* reserved, 0 */
  int64_t stamp_ns; /* time of validity on the host clock, ns (sim or wall time) */
} pel_header_t;

/* Variable-length data inside a message: `count` items laid out `stride` bytes
 * apart (stride >= the item size the consumer knows; items only ever grow at
 * their end). Items never contain pointers. Ownership: the publisher's memory,
 * valid only for the duration of the publish() call; a subscriber's view is
 * valid only for the duration of its on_input() call. */
typedef struct pel_span {
  const void* data;
  uint32_t count;
  uint32_t stride;
} pel_span_t;

#ifdef __cplusplus
}
#endif
#endif

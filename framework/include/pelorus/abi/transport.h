/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: the transport extension that carries connections between
 * processes.
 *
 * A graph whose nodes are placed in several processes (`process:` in the YAML
 * graph) needs something to carry the connections that cross a process
 * boundary. The host does not speak any network protocol itself: a plugin
 * named in the graph's `transport:` section provides this table through
 * get_extension(PEL_EXT_TRANSPORT). The host creates, configures and activates
 * that plugin before every other node and deactivates it after them.
 *
 * The transport moves opaque byte samples. The host serialises messages with
 * the same layout it records ("pelorus-c" encoding, see `pelorus export`), so
 * a transport never needs to know the message structs; `type_name` (e.g.
 * "pelorus.msg.Tracks/1") is given so that it can name and check types on the
 * wire. The host also uses the transport for its own control topics (names
 * starting with "pelorus/_"), e.g. the shared simulated clock.
 *
 * Threading: every function is called on the host's scheduler thread. A
 * transport may receive on its own threads, but it hands samples to the host
 * only inside take(), on the calling thread. */
#ifndef PELORUS_ABI_TRANSPORT_H
#define PELORUS_ABI_TRANSPORT_H

#include "types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PEL_EXT_TRANSPORT "pelorus.ext.transport/1"

typedef enum pel_reliability {
  PEL_QOS_BEST_EFFORT = 0, /* samples may be lost; never blocks or retransmits */
  PEL_QOS_RELIABLE = 1     /* retransmitted until acknowledged (within history_depth) */
} pel_reliability_t;

/* Quality of service of one endpoint. Writer and reader of a topic get the
 * same values from the host (taken from the connection in the graph). */
typedef struct pel_qos {
  uint32_t struct_size;
  uint32_t reliability;        /* pel_reliability_t */
  uint32_t history_depth;      /* keep-last depth; 0 = keep all */
  uint32_t reserved;           /* 0 */
  int64_t deadline_ns;         /* expected maximum period between samples; 0 = none */
  int64_t liveliness_lease_ns; /* a writer not heard of for this long is lost; 0 = infinite */
} pel_qos_t;

/* What a reader or writer currently knows of its peers. */
typedef struct pel_endpoint_status {
  uint32_t struct_size;
  uint32_t matched;         /* remote endpoints currently matched */
  uint32_t alive;           /* reader: matched writers whose liveliness holds; writer: = matched */
  uint32_t reserved;        /* 0 */
  uint64_t lost_events;     /* reader: times a matched writer lost liveliness (cumulative) */
  uint64_t deadline_missed; /* deadlines missed (cumulative) */
  uint64_t samples_lost;    /* samples known to be lost (best effort gaps), cumulative */
} pel_endpoint_status_t;

/* Receives one sample inside take(). `data` is valid only during the call. */
typedef void (*pel_sample_fn)(void* user, const void* data, size_t size);

typedef struct pel_transport {
  uint32_t struct_size;
  void* ctx; /* transport-owned */

  /* Open an endpoint on `topic` (a '/'-separated name such as
   * "pelorus/fig4/tracker/tracks"). Endpoint ids are small integers chosen by
   * the transport, unique per transport instance. PEL_ERR_INVALID_ARGUMENT for
   * a topic or type the middleware cannot represent. */
  pel_status_t (*open_writer)(const struct pel_transport* t, const char* topic,
                              const char* type_name, const pel_qos_t* qos, uint32_t* writer_id);
  pel_status_t (*open_reader)(const struct pel_transport* t, const char* topic,
                              const char* type_name, const pel_qos_t* qos, uint32_t* reader_id);

  /* Send one sample. The bytes are copied before the call returns. A reliable
   * writer may block briefly when its history is full. */
  pel_status_t (*write)(const struct pel_transport* t, uint32_t writer_id, const void* data,
                        size_t size);

  /* Hand every sample received on `reader_id` since the last take() to `fn`,
   * oldest first, on the calling thread; `*count` tells how many. */
  pel_status_t (*take)(const struct pel_transport* t, uint32_t reader_id, pel_sample_fn fn,
                       void* user, uint32_t* count);

  /* Block until a sample is available on any reader, or `timeout_ns` passed.
   * Returns PEL_OK in both cases; spurious wake-ups are allowed. */
  pel_status_t (*wait)(const struct pel_transport* t, int64_t timeout_ns);

  pel_status_t (*reader_status)(const struct pel_transport* t, uint32_t reader_id,
                                pel_endpoint_status_t* out);
  pel_status_t (*writer_status)(const struct pel_transport* t, uint32_t writer_id,
                                pel_endpoint_status_t* out);

  /* Human-readable reason of the last non-OK status. Never NULL. */
  const char* (*last_error)(const struct pel_transport* t);
} pel_transport_t;

#ifdef __cplusplus
}
#endif
#endif

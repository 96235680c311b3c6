/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: plugin libraries, descriptors, instances and host services.
 *
 * This is the hourglass waist between the host and every plugin. A plugin
 * library exports exactly one symbol, `pel_plugin_entry` (a pel_plugin_entry_t).
 * Through it the host finds the factory, which describes the plugins of the
 * library (ports, parameters) and creates instances. An instance is a function
 * table with a Nav2-style lifecycle. The host hands each instance its own
 * pel_host_t with the services it may use.
 *
 * Rules for every function in this file:
 * - No exceptions, RTTI or C++ standard-library types cross it; errors are
 *   status codes plus last_error().
 * - All calls to an instance happen on the host's scheduler thread, never
 *   concurrently with another call to the same instance ([main-thread]).
 * - Strings are NUL-terminated UTF-8. Whoever allocates frees: pointers
 *   returned by the plugin stay owned by the plugin, pointers passed in by the
 *   host stay owned by the host and are valid only for the call unless a
 *   function says otherwise. */
#ifndef PELORUS_ABI_PLUGIN_H
#define PELORUS_ABI_PLUGIN_H

#include "types.h"

#ifdef __cplusplus
extern "C" {
#endif

#define PEL_ENTRY_SYMBOL "pel_plugin_entry"

typedef enum pel_plugin_kind {
  PEL_KIND_OTHER = 0,
  PEL_KIND_HARDWARE_DRIVER = 1,
  PEL_KIND_SENSOR_PROCESSING = 2, /* e.g. plot extraction */
  PEL_KIND_TRACKER = 3,
  PEL_KIND_OBSTACLE_MANAGER = 4,
  PEL_KIND_COLLISION_AVOIDANCE = 5,
  PEL_KIND_GUIDANCE = 6,
  PEL_KIND_CONTROLLER = 7,
  PEL_KIND_SIMULATOR = 8,
  PEL_KIND_EVALUATION = 9, /* sinks that score or export */
  PEL_KIND_TRANSPORT = 10  /* carries connections between processes (abi/transport.h) */
} pel_plugin_kind_t;

enum {
  PEL_PORT_REQUIRED = 1u, /* input: the graph must connect it */
  PEL_PORT_MULTIPLE = 2u  /* input: may be connected to several outputs (merged in arrival order) */
};

typedef struct pel_port_descriptor {
  const char* name;        /* identifier, unique among the plugin's inputs (or outputs) */
  const char* schema;      /* e.g. PEL_SCHEMA_TRACKS */
  uint32_t schema_version; /* major version of the schema */
  uint32_t flags;          /* PEL_PORT_* */
  const char* description;
} pel_port_descriptor_t;

typedef enum pel_param_type {
  PEL_PARAM_BOOL = 0,
  PEL_PARAM_INT = 1,
  PEL_PARAM_DOUBLE = 2,
  PEL_PARAM_STRING = 3,
  PEL_PARAM_PATH = 4, /* string resolved relative to the YAML file that sets it */
  PEL_PARAM_DOUBLE_ARRAY = 5,
  PEL_PARAM_YAML = 6 /* any YAML subtree, handed over as YAML text */
} pel_param_type_t;

enum { PEL_PARAM_REQUIRED = 1u, PEL_PARAM_HAS_MIN = 2u, PEL_PARAM_HAS_MAX = 4u };

typedef struct pel_param_descriptor {
  const char* name;
  uint32_t type;  /* pel_param_type_t */
  uint32_t flags; /* PEL_PARAM_* */
  const char*
      default_yaml; /* default as YAML text, NULL if none (then REQUIRED or optional-absent) */
  double min;       /* inclusive; for numbers and array elements, if HAS_MIN */
  double max;       /* inclusive, if HAS_MAX */
  const char* unit; /* "m", "s", "rad", "deg" (converted by the plugin), "" */
  const char* description;
} pel_param_descriptor_t;

typedef struct pel_plugin_descriptor {
  uint32_t struct_size;
  const char* id; /* reverse-DNS, e.g. "org.pelorus.ipda" */
  uint32_t kind;  /* pel_plugin_kind_t */
  uint32_t reserved;
  const char* name;
  const char* vendor;
  const char* version; /* semantic version "1.2.3" */
  const char* description;
  const pel_port_descriptor_t* inputs;
  uint32_t input_count;
  uint32_t output_count;
  const pel_port_descriptor_t* outputs;
  const pel_param_descriptor_t* params;
  uint32_t param_count;
  uint32_t reserved2;
} pel_plugin_descriptor_t;

/* A parameter value as the host resolved it (YAML default or graph value). */
typedef struct pel_param_value {
  uint32_t type;   /* pel_param_type_t of the descriptor */
  uint32_t is_set; /* 0 if absent and without default */
  int64_t i;       /* BOOL (0/1) and INT */
  double d;        /* DOUBLE */
  const char* s;   /* STRING, PATH (absolute), YAML text; valid until the instance is destroyed */
  const double* array; /* DOUBLE_ARRAY; valid until the instance is destroyed */
  uint32_t array_count;
  uint32_t reserved;
} pel_param_value_t;

/* Host services given to one instance (each instance gets its own table, so
 * `host_data` identifies the node). Valid from create() until destroy() returns. */
typedef struct pel_host {
  uint32_t struct_size;
  pel_version_t abi_version;
  void* host_data;       /* opaque, host-owned */
  const char* node_name; /* instance name from the graph */

  /* Routed to the host's logger named after the node. [any call] */
  void (*log)(const struct pel_host* host, pel_log_level_t level, const char* message);
  /* Current time on the graph clock: simulated or wall (ns since the epoch for wall,
   * since the start of the run for sim). [any call] */
  int64_t (*now_ns)(const struct pel_host* host);
  /* Publish on output port `port` (index into the descriptor's outputs). The host
   * validates (struct_size, spans) and deep-copies before returning; the message
   * memory stays the plugin's. Subscribers receive it later in the same tick, in
   * publish order. Returns PEL_ERR_INVALID_ARGUMENT for a malformed message. */
  pel_status_t (*publish)(const struct pel_host* host, uint32_t port, const void* message);
  /* Resolved parameter by name. PEL_ERR_NOT_FOUND if the schema has no such name. */
  pel_status_t (*get_param)(const struct pel_host* host, const char* name, pel_param_value_t* out);
  /* Deterministic seed for this node: a hash of the run seed and the node name. */
  uint64_t (*seed)(const struct pel_host* host);
  /* Ask the host to end the run after the current tick (e.g. end of a replay file). */
  void (*request_stop)(const struct pel_host* host, const char* reason);
  /* Non-zero if input port `port` is connected in the graph. */
  int (*input_connected)(const struct pel_host* host, uint32_t port);
} pel_host_t;

/* One plugin instance. Created by the factory, destroyed by its own destroy(). */
typedef struct pel_plugin {
  uint32_t struct_size;
  void* plugin_data; /* opaque, plugin-owned */
  /* Lifecycle, in this order: configure -> activate -> (on_input|step)* ->
   * deactivate -> destroy. configure reads parameters and may fail with
   * PEL_ERR_CONFIG; activate starts I/O. */
  pel_status_t (*configure)(const struct pel_plugin* self);
  pel_status_t (*activate)(const struct pel_plugin* self);
  /* A message arrived on input port `port`. `message` points to the struct of
   * the port's schema; it and its spans are valid only during this call. */
  pel_status_t (*on_input)(const struct pel_plugin* self, uint32_t port, const void* message);
  /* Periodic or triggered step at graph time `now_ns`. */
  pel_status_t (*step)(const struct pel_plugin* self, int64_t now_ns);
  pel_status_t (*deactivate)(const struct pel_plugin* self);
  void (*destroy)(const struct pel_plugin* self);
  /* Human-readable reason of the last non-OK status; owned by the instance,
   * valid until the next call to it. Never NULL. */
  const char* (*last_error)(const struct pel_plugin* self);
  /* Versioned optional interfaces, e.g. "pelorus.ext.xyz/1"; NULL if unsupported. */
  const void* (*get_extension)(const struct pel_plugin* self, const char* id);
} pel_plugin_t;

/* Services for a command (a `pelorus <name>` subcommand provided by a plugin). */
typedef struct pel_tool_host {
  uint32_t struct_size;
  pel_version_t abi_version;
  void* host_data;
  void (*log)(const struct pel_tool_host* host, pel_log_level_t level, const char* message);
  /* Run a graph to completion in this process, like `pelorus run`. `args` are
   * the same options `pelorus run` takes after CONFIG (e.g. "--set", "a.b=1",
   * "--duration", "60", "--record", "x.mcap", "--seed", "3"). Returns the exit
   * code `pelorus run` would return (0 = success). */
  int (*run_graph)(const struct pel_tool_host* host, const char* config_path, int argc,
                   const char* const* args);
  /* Path of the pelorus executable (for commands that spawn worker processes). */
  const char* executable_path;
  /* Plugin search path the host uses, ':'-separated. */
  const char* plugin_path;
} pel_tool_host_t;

typedef struct pel_command_descriptor {
  const char* name;    /* subcommand, e.g. "radar-info" */
  const char* summary; /* one line for `pelorus --help` */
  /* argv[0] is the command name. Writes its own output to stdout/stderr.
   * Returns a process exit code. Must not throw. */
  int (*run)(const pel_tool_host_t* host, int argc, const char* const* argv);
} pel_command_descriptor_t;

typedef struct pel_plugin_factory {
  uint32_t struct_size;
  uint32_t (*plugin_count)(void);
  const pel_plugin_descriptor_t* (*plugin_descriptor)(uint32_t index);
  /* Create an instance of `plugin_id`. The host table outlives the instance.
   * Returns NULL on failure and then writes a reason to `error` (capacity
   * `error_size`, always NUL-terminated). Ownership: the instance belongs to
   * the host, which releases it with instance->destroy(). */
  const pel_plugin_t* (*create)(const char* plugin_id, const pel_host_t* host, char* error,
                                uint32_t error_size);
  uint32_t (*command_count)(void);
  const pel_command_descriptor_t* (*command_descriptor)(uint32_t index);
} pel_plugin_factory_t;

typedef struct pel_plugin_entry {
  uint32_t struct_size;
  pel_version_t abi_version; /* PEL_ABI_VERSION_INIT of the headers the plugin was built with */
  /* Called once after loading, before anything else. Non-OK = library refused. */
  pel_status_t (*init)(void);
  /* Called once after every instance is destroyed, before unloading. */
  void (*deinit)(void);
  const pel_plugin_factory_t* (*get_factory)(void);
} pel_plugin_entry_t;

#ifdef __cplusplus
}
#endif
#endif

/* SPDX-License-Identifier: Apache-2.0 */
/* Pelorus C ABI: plugin libraries, descriptors, instances and host services.
 *
 * This is the hourglass waist between the host and every plugin. A plugin
 * library exports exactly one symbol, `pel_plugin_entry` (a pel_plugin_entry_t).
 * Through it the host asks for factories by versioned id: the plugin factory
 * describes the plugins of the library (ports, parameters) and creates
 * instances, the command factory lists `pelorus <name>` subcommands. An
 * instance is a function table with a Nav2-style lifecycle. The host hands
 * each instance its own pel_host_t with the services it may use; services
 * added after 1.0 come through host->get_extension(). The compatibility
 * policy (what a minor may add) is in abi/README.md.
 *
 * Rules for every function in this file:
 * - No exceptions, RTTI or C++ standard-library types cross it; errors are
 *   status codes plus last_error().
 * - All calls to an instance happen on the host's scheduler thread, never
 *   concurrently with another call to the same instance ([main-thread]).
 * - Strings are NUL-terminated UTF-8. Whoever allocates frees: pointers
 *   returned by the plugin stay owned by the plugin, pointers passed in by the
 *   host stay owned by the host and are valid only for the call unless a
 *   function says otherwise.
 * - Every struct that may grow starts with struct_size (the size its producer
 *   compiled). A reader uses only the fields inside struct_size and takes the
 *   defaults (0, NULL) for the others. In an array of descriptors every element
 *   has the struct_size of the first, which is the array's stride: use
 *   pel_port_at() / pel_param_at(), never ptr[i]. */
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
  uint32_t struct_size; /* sizeof(pel_port_descriptor_t) as the plugin compiled it */
  /* Stable id, unique among the plugin's inputs (or outputs), kept by later
   * versions of the plugin when ports are added or reordered (the index is
   * only the position in this version's array). The SDK uses a hash of the name. */
  uint32_t id;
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
  uint32_t struct_size; /* sizeof(pel_param_descriptor_t) as the plugin compiled it */
  uint32_t type;        /* pel_param_type_t */
  const char* name;
  uint32_t flags; /* PEL_PARAM_* */
  uint32_t reserved;
  const char*
      default_yaml; /* default as YAML text, NULL if none (then REQUIRED or optional-absent) */
  double min;       /* inclusive; for numbers and array elements, if HAS_MIN */
  double max;       /* inclusive, if HAS_MAX */
  const char* unit; /* "m", "s", "rad", "deg" (converted by the plugin), "" */
  const char* description;
  /* Since 1.2. A STRING parameter with choice_count > 0 takes only one of these
   * values (an enumeration); the host refuses any other value, naming the allowed
   * ones. A host of 1.1 does not read these fields: the plugin checks too. */
  const char* const* choices;
  uint32_t choice_count;
  uint32_t reserved3;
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
  const pel_port_descriptor_t* inputs; /* input_count elements, stride inputs->struct_size */
  uint32_t input_count;
  uint32_t output_count;
  const pel_port_descriptor_t* outputs;
  const pel_param_descriptor_t* params;
  uint32_t param_count;
  uint32_t reserved2;
} pel_plugin_descriptor_t;

/* Element `i` of a descriptor array (the stride is the first element's struct_size). */
static inline const pel_port_descriptor_t* pel_port_at(const pel_port_descriptor_t* ports,
                                                       uint32_t i) {
  return (const pel_port_descriptor_t*)((const char*)ports + (size_t)i * ports->struct_size);
}
static inline const pel_param_descriptor_t* pel_param_at(const pel_param_descriptor_t* params,
                                                         uint32_t i) {
  return (const pel_param_descriptor_t*)((const char*)params + (size_t)i * params->struct_size);
}

/* A parameter value as the host resolved it (YAML default or graph value). */
typedef struct pel_param_value {
  uint32_t struct_size; /* set by the caller of get_param(): the host fills no more */
  uint32_t type;        /* pel_param_type_t of the descriptor */
  uint32_t is_set;      /* 0 if absent and without default */
  uint32_t reserved0;
  int64_t i;     /* BOOL (0/1) and INT */
  double d;      /* DOUBLE */
  const char* s; /* STRING, PATH (absolute), YAML text; valid until the instance is destroyed */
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
  /* Resolved parameter by name into `out`, whose struct_size the caller sets
   * (PEL_ERR_INVALID_ARGUMENT if it is 0). PEL_ERR_NOT_FOUND if the schema has no such name. */
  pel_status_t (*get_param)(const struct pel_host* host, const char* name, pel_param_value_t* out);
  /* Deterministic seed for this node: a hash of the run seed and the node name. */
  uint64_t (*seed)(const struct pel_host* host);
  /* Ask the host to end the run after the current tick (e.g. end of a replay file). */
  void (*request_stop)(const struct pel_host* host, const char* reason);
  /* Non-zero if input port `port` is connected in the graph. */
  int (*input_connected)(const struct pel_host* host, uint32_t port);
  /* Versioned host services, e.g. PEL_HOST_EXT_LOG; NULL if this host has none
   * by that id. The table stays valid as long as the host table. [any call] */
  const void* (*get_extension)(const struct pel_host* host, const char* id);
} pel_host_t;

/* Host extension "pelorus.host.log/1": leveled logging with a cheap level check. */
#define PEL_HOST_EXT_LOG "pelorus.host.log/1"
typedef struct pel_host_log {
  uint32_t struct_size;
  /* Non-zero if a message at `level` would be shown (build costly messages only then). */
  int (*enabled)(const struct pel_host* host, pel_log_level_t level);
  void (*log)(const struct pel_host* host, pel_log_level_t level, const char* message);
} pel_host_log_t;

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
  uint32_t struct_size;
  uint32_t reserved;
  const char* name;    /* subcommand, e.g. "radar-info" */
  const char* summary; /* one line for `pelorus --help` */
  /* argv[0] is the command name. Writes its own output to stdout/stderr.
   * Returns a process exit code. Must not throw. */
  int (*run)(const pel_tool_host_t* host, int argc, const char* const* argv);
} pel_command_descriptor_t;

/* Factory ids: the version after the '/' is the factory table's major. */
#define PEL_PLUGIN_FACTORY_ID "pelorus.plugin-factory/1"
#define PEL_COMMAND_FACTORY_ID "pelorus.command-factory/1"

/* get_factory(PEL_PLUGIN_FACTORY_ID). Every call gets the factory it is made on. */
typedef struct pel_plugin_factory {
  uint32_t struct_size;
  uint32_t (*plugin_count)(const struct pel_plugin_factory* self);
  const pel_plugin_descriptor_t* (*plugin_descriptor)(const struct pel_plugin_factory* self,
                                                      uint32_t index);
  /* Create an instance of `plugin_id`. The host table outlives the instance.
   * Returns NULL on failure and then writes a reason to `error` (capacity
   * `error_size`, always NUL-terminated). Ownership: the instance belongs to
   * the host, which releases it with instance->destroy(). */
  const pel_plugin_t* (*create)(const struct pel_plugin_factory* self, const char* plugin_id,
                                const pel_host_t* host, char* error, uint32_t error_size);
} pel_plugin_factory_t;

/* get_factory(PEL_COMMAND_FACTORY_ID). */
typedef struct pel_command_factory {
  uint32_t struct_size;
  uint32_t (*command_count)(const struct pel_command_factory* self);
  const pel_command_descriptor_t* (*command_descriptor)(const struct pel_command_factory* self,
                                                        uint32_t index);
} pel_command_factory_t;

typedef struct pel_plugin_entry {
  uint32_t struct_size;
  pel_version_t abi_version; /* PEL_ABI_VERSION_INIT of the headers the plugin was built with */
  /* Called once after loading, before anything else, with the library's own
   * path (so that it finds its data next to itself). Non-OK = library refused. */
  pel_status_t (*init)(const char* plugin_path);
  /* Called once after every instance is destroyed, before unloading. */
  void (*deinit)(void);
  /* The factory of that id (e.g. PEL_PLUGIN_FACTORY_ID), NULL if the library has none. */
  const void* (*get_factory)(const char* factory_id);
} pel_plugin_entry_t;

#ifdef __cplusplus
}
#endif
#endif

/* Growable descriptors, seen from both sides (plain C, ABI 1.0 headers):
 * - "newer" plugin: its port descriptors carry a field this host does not know
 *   (struct_size larger than the host's), so the host must step through the
 *   array by the plugin's struct_size, not by its own;
 * - "older" plugin: its parameter descriptors end before `unit` and
 *   `description` (struct_size smaller than the host's), so the host must take
 *   the defaults for those instead of reading past the plugin's structs.
 * It also checks the host side of 1.0: init() gets the library's path, the
 * host log extension is there, an unknown extension id gives NULL, and
 * get_param() fills no more than the struct_size the caller says it has. */
#include "raw_plugin.h"

#define GROWN_ID "org.pelorus.test.grown"

/* A port descriptor from a future minor: one more field at the end. */
typedef struct future_port {
  pel_port_descriptor_t base;
  uint64_t future_field;
} future_port_t;

/* A parameter descriptor cut short, as a plugin built before `unit` existed. */
#define OLD_PARAM_SIZE ((uint32_t)offsetof(pel_param_descriptor_t, unit))

static const future_port_t k_outputs[2] = {
    {{sizeof(future_port_t), 11u, "first", PEL_SCHEMA_NAV_STATE, PEL_SCHEMA_NAV_STATE_VERSION, 0u,
      "output 0"},
     0xDEADBEEFull},
    {{sizeof(future_port_t), 22u, "second", PEL_SCHEMA_NAV_STATE, PEL_SCHEMA_NAV_STATE_VERSION, 0u,
      "output 1, found only with the plugin's stride"},
     0xDEADBEEFull}};

/* Full structs in memory, but each says it is the shorter old layout: an
 * array of them has the old stride only if laid out that way, so they are
 * packed into a byte buffer at OLD_PARAM_SIZE apart. */
static unsigned char g_params[2 * sizeof(pel_param_descriptor_t)];
static char g_path[512];

static pel_plugin_descriptor_t g_desc = {sizeof(pel_plugin_descriptor_t),
                                         GROWN_ID,
                                         PEL_KIND_OTHER,
                                         0u,
                                         "grown descriptors",
                                         "Pelorus tests",
                                         "1.0.0",
                                         "descriptors of another minor",
                                         0,
                                         0u,
                                         2u,
                                         &k_outputs[0].base,
                                         0,
                                         2u,
                                         0u};

typedef struct grown {
  raw_node_t node;
  int64_t count;
} grown_t;

static grown_t* of(const pel_plugin_t* p) {
  return (grown_t*)p->plugin_data;
}

static pel_status_t g_configure(const pel_plugin_t* p) {
  grown_t* g = of(p);
  const pel_host_t* h = g->node.host;
  const pel_host_log_t* log = (const pel_host_log_t*)h->get_extension(h, PEL_HOST_EXT_LOG);
  pel_param_value_t v;
  char msg[700];
  if (!log || log->struct_size < sizeof(pel_host_log_t)) {
    snprintf(g->node.error, sizeof g->node.error, "no %s extension", PEL_HOST_EXT_LOG);
    return PEL_ERR_CONFIG;
  }
  if (h->get_extension(h, "pelorus.host.no-such-service/1") != 0) {
    snprintf(g->node.error, sizeof g->node.error, "an unknown extension id gave a table");
    return PEL_ERR_CONFIG;
  }
  /* An older caller's value struct: the host must not write past `i`. */
  memset(&v, 0x5A, sizeof v);
  v.struct_size = (uint32_t)offsetof(pel_param_value_t, d);
  if (h->get_param(h, "count", &v) != PEL_OK || v.i != 3 ||
      v.struct_size != offsetof(pel_param_value_t, d)) {
    snprintf(g->node.error, sizeof g->node.error, "get_param with a short struct failed");
    return PEL_ERR_CONFIG;
  }
  {
    unsigned char* rest = (unsigned char*)&v + offsetof(pel_param_value_t, d);
    size_t k;
    for (k = 0; k < sizeof v - offsetof(pel_param_value_t, d); ++k)
      if (rest[k] != 0x5A) {
        snprintf(g->node.error, sizeof g->node.error,
                 "get_param wrote past the caller's struct_size");
        return PEL_ERR_CONFIG;
      }
  }
  g->count = v.i;
  snprintf(msg, sizeof msg, "grown: init path %s", g_path);
  if (log->enabled(h, PEL_LOG_INFO)) log->log(h, PEL_LOG_INFO, msg);
  return PEL_OK;
}
static pel_status_t g_step(const pel_plugin_t* p, int64_t now) {
  grown_t* g = of(p);
  pel_nav_state_t m;
  memset(&m, 0, sizeof m);
  m.header.struct_size = sizeof m;
  m.header.stamp_ns = now;
  m.valid = PEL_NAV_VALID_POSITION;
  m.north_m = 1.0;
  if (g->node.host->publish(g->node.host, 1u, &m) != PEL_OK) {
    snprintf(g->node.error, sizeof g->node.error, "publish on output 1 refused");
    return PEL_ERR_RUNTIME;
  }
  if (--g->count <= 0) g->node.host->request_stop(g->node.host, "grown done");
  return PEL_OK;
}

static void put_param(unsigned i, const char* name, uint32_t type, const char* def) {
  pel_param_descriptor_t d;
  memset(&d, 0, sizeof d);
  d.struct_size = OLD_PARAM_SIZE;
  d.type = type;
  d.name = name;
  d.default_yaml = def;
  /* Garbage where the old layout ends: the host must not read it. */
  d.unit = (const char*)(uintptr_t)1;
  d.description = (const char*)(uintptr_t)1;
  memcpy(g_params + i * OLD_PARAM_SIZE, &d, OLD_PARAM_SIZE);
}

static pel_status_t init(const char* path) {
  snprintf(g_path, sizeof g_path, "%s", path ? path : "(null)");
  memset(g_params, 0xEE, sizeof g_params);
  put_param(0, "count", PEL_PARAM_INT, "3");
  put_param(1, "label", PEL_PARAM_STRING, "\"x\"");
  g_desc.params = (const pel_param_descriptor_t*)(const void*)g_params;
  return PEL_OK;
}
static const pel_plugin_t* create(const pel_plugin_factory_t* self, const char* id,
                                  const pel_host_t* h, char* e, uint32_t n) {
  raw_node_t* r = raw_node_create(sizeof(grown_t), GROWN_ID, id, h, e, n, g_configure, g_step);
  (void)self;
  return r ? &r->self : 0;
}
static const raw_factory_t factory = RAW_FACTORY(&g_desc, 1u, create);
static const void* get_factory(const char* id) {
  return strcmp(id, PEL_PLUGIN_FACTORY_ID) == 0 ? &factory.base : 0;
}

PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {
    sizeof(pel_plugin_entry_t), PEL_ABI_VERSION_INIT, init, raw_deinit, get_factory};

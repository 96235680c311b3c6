/* A plugin written against the raw C ABI (no SDK) that misuses the host's
 * publish(): on an output index it does not declare, with a NULL or a too
 * short message, or from another node's host table. It ignores every status
 * the host returns, as careless C code does; the host must neither crash nor
 * let the error pass unseen (the node's on_error policy applies). Each step
 * also publishes one valid NavState on its own output 0, so that a run that
 * goes on can be seen to go on. */
#include "raw_plugin.h"

#define ROGUE_ID "org.pelorus.test.raw_rogue"

typedef struct rogue {
  raw_node_t node;
  char mode[32];
  int64_t steps;
  int64_t stop_after;
} rogue_t;

/* The host table of the first instance, for the "borrowed_host" mode. */
static const pel_host_t* g_first_host = 0;

static const pel_port_descriptor_t k_outputs[] = {
    {sizeof(pel_port_descriptor_t), 1u, "out", PEL_SCHEMA_NAV_STATE, PEL_SCHEMA_NAV_STATE_VERSION,
     0u, "one valid NavState per step"}};
static const pel_param_descriptor_t k_params[] = {
    {sizeof(pel_param_descriptor_t), PEL_PARAM_STRING, "mode", 0u, 0u, "\"foreign_port\"", 0.0, 0.0,
     "", "foreign_port | null_message | short_message | borrowed_host | good", 0, 0u, 0u},
    {sizeof(pel_param_descriptor_t), PEL_PARAM_INT, "stop_after", PEL_PARAM_HAS_MIN, 0u, "20", 1.0,
     0.0, "", "request stop after this many steps", 0, 0u, 0u}};
static const pel_plugin_descriptor_t k_desc = {sizeof(pel_plugin_descriptor_t),
                                               ROGUE_ID,
                                               PEL_KIND_OTHER,
                                               0u,
                                               "raw-ABI rogue publisher",
                                               "Pelorus tests",
                                               "0.1.0",
                                               "misuses publish() and ignores its status",
                                               0,
                                               0u,
                                               1u,
                                               k_outputs,
                                               k_params,
                                               2u,
                                               0u};

static rogue_t* of(const pel_plugin_t* p) {
  return (rogue_t*)p->plugin_data;
}

static pel_status_t r_configure(const pel_plugin_t* p) {
  rogue_t* r = of(p);
  pel_param_value_t v;
  memset(&v, 0, sizeof v);
  v.struct_size = sizeof v;
  if (r->node.host->get_param(r->node.host, "mode", &v) != PEL_OK || !v.s) {
    snprintf(r->node.error, sizeof r->node.error, "no mode");
    return PEL_ERR_CONFIG;
  }
  snprintf(r->mode, sizeof r->mode, "%s", v.s);
  if (r->node.host->get_param(r->node.host, "stop_after", &v) == PEL_OK) r->stop_after = v.i;
  return PEL_OK;
}
static pel_status_t r_step(const pel_plugin_t* p, int64_t now) {
  rogue_t* r = of(p);
  const pel_host_t* h = r->node.host;
  pel_nav_state_t m;
  memset(&m, 0, sizeof m);
  m.header.struct_size = sizeof m;
  m.header.stamp_ns = now;
  m.valid = PEL_NAV_VALID_POSITION;
  m.north_m = (double)++r->steps;
  h->publish(h, 0u, &m);
  /* Every status below is ignored on purpose. */
  if (strcmp(r->mode, "foreign_port") == 0) {
    h->publish(h, 1u, &m);
    h->publish(h, 0xFFFFFFFFu, &m);
  } else if (strcmp(r->mode, "null_message") == 0) {
    h->publish(h, 0u, 0);
  } else if (strcmp(r->mode, "short_message") == 0) {
    pel_nav_state_t s = m;
    s.header.struct_size = 4u;
    h->publish(h, 0u, &s);
  } else if (strcmp(r->mode, "borrowed_host") == 0) {
    /* Publishes through the first instance's table, i.e. on its port. */
    if (g_first_host && g_first_host != h) g_first_host->publish(g_first_host, 0u, &m);
  }
  if (r->stop_after > 0 && r->steps >= r->stop_after) h->request_stop(h, "rogue done");
  return PEL_OK;
}
static void r_destroy(const pel_plugin_t* p) {
  rogue_t* r = of(p);
  if (g_first_host == r->node.host) g_first_host = 0;
  free(r);
}
static const pel_plugin_t* create(const pel_plugin_factory_t* self, const char* id,
                                  const pel_host_t* h, char* e, uint32_t n) {
  raw_node_t* r = raw_node_create(sizeof(rogue_t), ROGUE_ID, id, h, e, n, r_configure, r_step);
  (void)self;
  if (!r) return 0;
  r->self.destroy = r_destroy;
  if (!g_first_host) g_first_host = h;
  return &r->self;
}
static const raw_factory_t factory = RAW_FACTORY(&k_desc, 1u, create);
static const void* get_factory(const char* id) {
  return strcmp(id, PEL_PLUGIN_FACTORY_ID) == 0 ? &factory.base : 0;
}

PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {sizeof(pel_plugin_entry_t),
                                                        PEL_ABI_VERSION_INIT, raw_init_ignore_path,
                                                        raw_deinit, get_factory};

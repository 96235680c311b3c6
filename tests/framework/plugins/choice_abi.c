/* Choice parameters (ABI 1.2) seen from both sides, in plain C:
 * - "org.pelorus.test.choice": parameter descriptors of a future minor (one
 *   more field after `choices`, so the host steps by the plugin's stride) with
 *   an enumerated string `mode` in {fast, slow}; the host must refuse any other
 *   value when it checks a graph;
 * - "org.pelorus.test.choice11": the same parameter from a 1.1 plugin, whose
 *   descriptors end before `choices`: the host must not read the bytes after
 *   them (garbage here) and takes any string.
 * Built with -DPEL_TEST_BAD_CHOICES, the first plugin declares two choices
 * but gives no list: the host must refuse the library. */
#include "raw_plugin.h"

#define CHOICE_ID "org.pelorus.test.choice"
#define CHOICE11_ID "org.pelorus.test.choice11"

typedef struct future_param {
  pel_param_descriptor_t base;
  uint64_t future_field;
} future_param_t;

#define V11_PARAM_SIZE ((uint32_t)offsetof(pel_param_descriptor_t, choices))

static const char* const k_modes[2] = {"fast", "slow"};
static future_param_t g_params[2];
static unsigned char g_params11[2 * sizeof(pel_param_descriptor_t)];

static pel_plugin_descriptor_t g_desc[2] = {
    {sizeof(pel_plugin_descriptor_t), CHOICE_ID, PEL_KIND_OTHER, 0u, "choice", "Pelorus tests",
     "1.0.0", "a choice parameter of ABI 1.2", 0, 0u, 0u, 0, 0, 2u, 0u},
    {sizeof(pel_plugin_descriptor_t), CHOICE11_ID, PEL_KIND_OTHER, 0u, "choice 1.1",
     "Pelorus tests", "1.0.0", "a string parameter of ABI 1.1", 0, 0u, 0u, 0, 0, 2u, 0u}};

static void fill(pel_param_descriptor_t* d, uint32_t size, const char* name, const char* def) {
  memset(d, 0, sizeof *d);
  d->struct_size = size;
  d->type = PEL_PARAM_STRING;
  d->name = name;
  d->default_yaml = def;
  d->unit = "";
  d->description = "how";
}

static pel_status_t init(const char* path) {
  unsigned i;
  (void)path;
  for (i = 0; i < 2; ++i) {
    fill(&g_params[i].base, sizeof(future_param_t), i == 0 ? "mode" : "other", "\"slow\"");
    g_params[i].future_field = 0xDEADBEEFull;
  }
  g_params[0].base.choices = k_modes;
  g_params[0].base.choice_count = 2u;
#ifdef PEL_TEST_BAD_CHOICES
  g_params[0].base.choices = 0;
#endif
  memset(g_params11, 0xEE, sizeof g_params11);
  for (i = 0; i < 2; ++i) {
    pel_param_descriptor_t d;
    fill(&d, V11_PARAM_SIZE, i == 0 ? "mode" : "other", "\"slow\"");
    memcpy(g_params11 + i * V11_PARAM_SIZE, &d, V11_PARAM_SIZE);
  }
  g_desc[0].params = &g_params[0].base;
  g_desc[1].params = (const pel_param_descriptor_t*)(const void*)g_params11;
  return PEL_OK;
}
static const raw_factory_t factory = RAW_FACTORY(g_desc, 2u, raw_no_instances);
static const void* get_factory(const char* id) {
  return strcmp(id, PEL_PLUGIN_FACTORY_ID) == 0 ? &factory.base : 0;
}

PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {
    sizeof(pel_plugin_entry_t), PEL_ABI_VERSION_INIT, init, raw_deinit, get_factory};

/* A plain-C plugin that declares message types of its own (ABI 1.1 schema
 * factory), written against the raw ABI so that its descriptors can have any
 * size and any defect.
 *
 * Built as is (no PEL_TEST_BAD_SCHEMA): "org.pelorus.test.schema_source"
 * publishes two types the host does not know, each described by growable
 * descriptors of another minor:
 * - org.pelorus.test.FutureMsg/1: schema and field descriptors from a newer
 *   minor (struct_size larger than the host's, one unknown field at the end of
 *   each), so the host must step through the fields by the plugin's stride;
 * - org.pelorus.test.OldMsg/1: descriptors from an older layout (fields end
 *   before `unit`, the schema before `doc`), so the host must take the
 *   defaults instead of reading past them.
 * Message k (from 1): value 0.5 k, count k, small -k, tiny k, tag "t<k>",
 * items {k + 0.25 i, -i} for i = 0, 1; a = 1.5 k, b = -1000 k.
 *
 * Built with PEL_TEST_BAD_SCHEMA = 1..4, "org.pelorus.test.bad_schema"
 * declares org.pelorus.test.BadMsg/1 with one defect: 1 a field beyond the
 * struct, 2 an unknown field type, 3 a duplicate name, 4 overlapping fields. */
#include "raw_plugin.h"

typedef struct test_item {
  double x;
  int32_t k;
  uint32_t reserved;
} test_item_t;

typedef struct future_msg {
  pel_header_t header;
  double value;
  uint32_t count;
  int16_t small;
  uint8_t tiny;
  uint8_t reserved;
  char tag[8];
  pel_span_t items; /* of test_item_t */
} future_msg_t;

typedef struct old_msg {
  pel_header_t header;
  double a;
  int64_t b;
} old_msg_t;

/* Descriptors as a newer minor would compile them: one more field each. */
typedef struct future_field {
  pel_field_descriptor_t base;
  uint64_t future_field;
} future_field_t;
typedef struct future_schema {
  pel_schema_descriptor_t base;
  uint64_t future_field;
} future_schema_t;

#define FF(T, member, type, count)                                                            \
  {                                                                                           \
    {sizeof(future_field_t), type, #member, offsetof(T, member), count, "u", "d", 0u, 0u, 0}, \
        0xDEADBEEFull                                                                         \
  }

static future_field_t k_item_fields[2] = {FF(test_item_t, x, PEL_FIELD_F64, 0u),
                                          FF(test_item_t, k, PEL_FIELD_I32, 0u)};
static future_field_t k_future_fields[7] = {
    FF(future_msg_t, header.stamp_ns, PEL_FIELD_I64, 0u),
    FF(future_msg_t, value, PEL_FIELD_F64, 0u),
    FF(future_msg_t, count, PEL_FIELD_U32, 0u),
    FF(future_msg_t, small, PEL_FIELD_I16, 0u),
    FF(future_msg_t, tiny, PEL_FIELD_U8, 0u),
    FF(future_msg_t, tag, PEL_FIELD_CHARS, 8u),
    {{sizeof(future_field_t), PEL_FIELD_SPAN, "items", offsetof(future_msg_t, items), 0u, "", "",
      sizeof(test_item_t), 2u, &k_item_fields[0].base},
     0xDEADBEEFull}};
static future_schema_t k_future = {
    {sizeof(future_schema_t), 1u, "org.pelorus.test.FutureMsg", sizeof(future_msg_t), 7u,
     &k_future_fields[0].base, "from a newer minor"},
    0xDEADBEEFull};

/* The older layouts: field descriptors end before `unit`, the schema before `doc`. */
#define OLD_FIELD_SIZE ((uint32_t)offsetof(pel_field_descriptor_t, unit))
#define OLD_SCHEMA_SIZE ((uint32_t)offsetof(pel_schema_descriptor_t, doc))
static unsigned char g_old_fields[3 * sizeof(pel_field_descriptor_t)];
static pel_schema_descriptor_t g_old;

static void put_field(unsigned i, const char* name, uint32_t type, uint32_t offset) {
  pel_field_descriptor_t d;
  memset(&d, 0, sizeof d);
  d.struct_size = OLD_FIELD_SIZE;
  d.type = type;
  d.name = name;
  d.offset = offset;
  /* Garbage where the old layout ends: the host must not read it. */
  d.unit = (const char*)(uintptr_t)1;
  d.doc = (const char*)(uintptr_t)1;
  memcpy(g_old_fields + i * OLD_FIELD_SIZE, &d, OLD_FIELD_SIZE);
}

static void make_old(const char* name) {
  memset(g_old_fields, 0xEE, sizeof g_old_fields);
  memset(&g_old, 0xEE, sizeof g_old);
  put_field(0, "header.stamp_ns", PEL_FIELD_I64, (uint32_t)offsetof(old_msg_t, header.stamp_ns));
  put_field(1, "a", PEL_FIELD_F64, (uint32_t)offsetof(old_msg_t, a));
  put_field(2, "b", PEL_FIELD_I64, (uint32_t)offsetof(old_msg_t, b));
#if PEL_TEST_BAD_SCHEMA == 1
  put_field(2, "b", PEL_FIELD_I64, (uint32_t)sizeof(old_msg_t) + 8u);
#elif PEL_TEST_BAD_SCHEMA == 2
  put_field(2, "b", 99u, (uint32_t)offsetof(old_msg_t, b));
#elif PEL_TEST_BAD_SCHEMA == 3
  put_field(2, "a", PEL_FIELD_I64, (uint32_t)offsetof(old_msg_t, b));
#elif PEL_TEST_BAD_SCHEMA == 4
  put_field(2, "b", PEL_FIELD_I64, (uint32_t)offsetof(old_msg_t, a) + 4u);
#endif
  g_old.struct_size = OLD_SCHEMA_SIZE;
  g_old.version = 1u;
  g_old.name = name;
  g_old.size = sizeof(old_msg_t);
  g_old.field_count = 3u;
  g_old.fields = (const pel_field_descriptor_t*)(const void*)g_old_fields;
}

#ifdef PEL_TEST_BAD_SCHEMA
#define PLUGIN_ID "org.pelorus.test.bad_schema"
#define OLD_NAME "org.pelorus.test.BadMsg"
#define SCHEMAS 1u
#else
#define PLUGIN_ID "org.pelorus.test.schema_source"
#define OLD_NAME "org.pelorus.test.OldMsg"
#define SCHEMAS 2u
#endif

static pel_port_descriptor_t k_outputs[2] = {
    {sizeof(pel_port_descriptor_t), 1u, "future", "org.pelorus.test.FutureMsg", 1u, 0u, ""},
    {sizeof(pel_port_descriptor_t), 2u, "old", OLD_NAME, 1u, 0u, ""}};

static const pel_plugin_descriptor_t k_desc = {sizeof(pel_plugin_descriptor_t),
                                               PLUGIN_ID,
                                               PEL_KIND_OTHER,
                                               0u,
                                               "schema test",
                                               "Pelorus tests",
                                               "1.0.0",
                                               "publishes message types of its own",
                                               0,
                                               0u,
                                               2u,
                                               k_outputs,
                                               0,
                                               0u,
                                               0u};

typedef struct source {
  raw_node_t node;
  int64_t k;
} source_t;

static source_t* of(const pel_plugin_t* p) {
  return (source_t*)p->plugin_data;
}
static pel_status_t s_step(const pel_plugin_t* p, int64_t now) {
  source_t* s = of(p);
  future_msg_t f;
  old_msg_t o;
  test_item_t items[2];
  int64_t k = ++s->k;
  unsigned i;
  memset(&f, 0, sizeof f);
  memset(&o, 0, sizeof o);
  memset(items, 0, sizeof items);
  f.header.struct_size = sizeof f;
  f.header.stamp_ns = now;
  f.value = 0.5 * (double)k;
  f.count = (uint32_t)k;
  f.small = (int16_t)-k;
  f.tiny = (uint8_t)k;
  snprintf(f.tag, sizeof f.tag, "t%d", (int)k);
  for (i = 0; i < 2; ++i) {
    items[i].x = (double)k + 0.25 * i;
    items[i].k = -(int32_t)i;
  }
  f.items.data = items;
  f.items.count = 2u;
  f.items.stride = sizeof(test_item_t);
  o.header.struct_size = sizeof o;
  o.header.stamp_ns = now;
  o.a = 1.5 * (double)k;
  o.b = -1000 * k;
  if (s->node.host->publish(s->node.host, 0u, &f) != PEL_OK ||
      s->node.host->publish(s->node.host, 1u, &o) != PEL_OK) {
    snprintf(s->node.error, sizeof s->node.error, "publish refused");
    return PEL_ERR_RUNTIME;
  }
  return PEL_OK;
}
static pel_status_t init(const char* path) {
  (void)path;
  make_old(OLD_NAME);
  return PEL_OK;
}
static const pel_plugin_t* create(const pel_plugin_factory_t* self, const char* id,
                                  const pel_host_t* h, char* e, uint32_t n) {
  raw_node_t* r = raw_node_create(sizeof(source_t), PLUGIN_ID, id, h, e, n, raw_ok, s_step);
  (void)self;
  return r ? &r->self : 0;
}
static uint32_t schema_count(const pel_schema_factory_t* self) {
  (void)self;
  return SCHEMAS;
}
static const pel_schema_descriptor_t* schema_at(const pel_schema_factory_t* self, uint32_t i) {
  (void)self;
  if (SCHEMAS == 1u) return i == 0 ? &g_old : 0;
  return i == 0 ? &k_future.base : i == 1 ? &g_old : 0;
}

static const raw_factory_t factory = RAW_FACTORY(&k_desc, 1u, create);
static const pel_schema_factory_t schemas = {sizeof(pel_schema_factory_t), schema_count, schema_at};
static const void* get_factory(const char* id) {
  if (strcmp(id, PEL_PLUGIN_FACTORY_ID) == 0) return &factory.base;
  if (strcmp(id, PEL_SCHEMA_FACTORY_ID) == 0) return &schemas;
  return 0;
}

PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {
    sizeof(pel_plugin_entry_t), PEL_ABI_VERSION_INIT, init, raw_deinit, get_factory};

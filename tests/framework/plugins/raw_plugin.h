/* What every raw-C test plugin needs and none of them tests: no-op lifecycle
 * hooks, an instance that keeps its host and its last error, and a plugin
 * factory over a fixed array of descriptors. Each test plugin keeps here only
 * what is the same in all of them, so that the ABI edge case it exists for
 * (a version claim, a descriptor of another size, a misuse of the host) is
 * all that is left in its own file. Plain C99, header only: the functions are
 * static inline so that a plugin that does not use one gets no warning. */
#ifndef PELORUS_TEST_RAW_PLUGIN_H
#define PELORUS_TEST_RAW_PLUGIN_H

#include <pelorus/abi/pelorus.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The first member of every test plugin's instance struct, so that the
 * shared hooks can find the error text and free the instance. */
typedef struct raw_node {
  pel_plugin_t self;
  const pel_host_t* host;
  char error[160];
} raw_node_t;

static inline raw_node_t* raw_node_of(const pel_plugin_t* p) {
  return (raw_node_t*)p->plugin_data;
}
static inline pel_status_t raw_ok(const pel_plugin_t* p) {
  (void)p;
  return PEL_OK;
}
static inline pel_status_t raw_ignore_input(const pel_plugin_t* p, uint32_t port, const void* m) {
  (void)p;
  (void)port;
  (void)m;
  return PEL_OK;
}
static inline void raw_free(const pel_plugin_t* p) {
  free(p->plugin_data);
}
static inline const char* raw_last_error(const pel_plugin_t* p) {
  return raw_node_of(p)->error;
}
static inline const void* raw_no_extension(const pel_plugin_t* p, const char* id) {
  (void)p;
  (void)id;
  return 0;
}

/* A zeroed instance of `size` bytes (a struct that starts with raw_node_t)
 * for plugin id `want`, with the no-op hooks but for configure and step;
 * NULL with the reason in e[n] for another id or when out of memory. */
static inline raw_node_t* raw_node_create(size_t size, const char* want, const char* id,
                                          const pel_host_t* h, char* e, uint32_t n,
                                          pel_status_t (*configure)(const pel_plugin_t*),
                                          pel_status_t (*step)(const pel_plugin_t*, int64_t)) {
  /* The hooks a test plugin leaves alone, copied into every instance. */
  static const pel_plugin_t defaults = {.struct_size = sizeof(pel_plugin_t),
                                        .activate = raw_ok,
                                        .on_input = raw_ignore_input,
                                        .deactivate = raw_ok,
                                        .destroy = raw_free,
                                        .last_error = raw_last_error,
                                        .get_extension = raw_no_extension};
  raw_node_t* r;
  if (strcmp(id, want) != 0) {
    snprintf(e, n, "unknown plugin id %s", id);
    return 0;
  }
  r = (raw_node_t*)calloc(1, size);
  if (!r) {
    snprintf(e, n, "out of memory");
    return 0;
  }
  r->self = defaults;
  r->self.plugin_data = r;
  r->self.configure = configure;
  r->self.step = step;
  r->host = h;
  return r;
}

/* A plugin factory over `count` descriptors; the host hands it back as
 * `self`, which is how count() and desc() find them. */
typedef struct raw_factory {
  pel_plugin_factory_t base;
  const pel_plugin_descriptor_t* descs;
  uint32_t count;
} raw_factory_t;

static inline uint32_t raw_factory_count(const pel_plugin_factory_t* self) {
  return ((const raw_factory_t*)self)->count;
}
static inline const pel_plugin_descriptor_t* raw_factory_desc(const pel_plugin_factory_t* self,
                                                              uint32_t i) {
  const raw_factory_t* f = (const raw_factory_t*)self;
  return i < f->count ? &f->descs[i] : 0;
}
/* create() of a library that only describes plugins. */
static inline const pel_plugin_t* raw_no_instances(const pel_plugin_factory_t* self, const char* id,
                                                   const pel_host_t* h, char* e, uint32_t n) {
  (void)self;
  (void)h;
  snprintf(e, n, "%s: descriptors only, no instances", id);
  return 0;
}
#define RAW_FACTORY(descs, count, create) \
  { {sizeof(pel_plugin_factory_t), raw_factory_count, raw_factory_desc, create}, descs, count }

static inline pel_status_t raw_init_ignore_path(const char* path) {
  (void)path;
  return PEL_OK;
}
static inline void raw_deinit(void) {}

#endif

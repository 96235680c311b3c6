/* A plugin library written in plain C that claims another ABI major version
 * (the next one, or with -DPEL_TEST_OLD_ABI the 0.1 of before 1.0): the host
 * must refuse it with a message naming the file and both versions.
 * Being C, it also proves that the ABI headers compile as C99. */
#include <pelorus/abi/pelorus.h>

static pel_status_t init(const char* path) {
  (void)path;
  return PEL_OK;
}
static void deinit(void) {}
static uint32_t count(const pel_plugin_factory_t* self) {
  (void)self;
  return 0;
}
static const pel_plugin_descriptor_t* desc(const pel_plugin_factory_t* self, uint32_t i) {
  (void)self;
  (void)i;
  return 0;
}
static const pel_plugin_t* create(const pel_plugin_factory_t* self, const char* id,
                                  const pel_host_t* h, char* e, uint32_t n) {
  (void)self;
  (void)id;
  (void)h;
  (void)e;
  (void)n;
  return 0;
}
static const pel_plugin_factory_t factory = {sizeof(pel_plugin_factory_t), count, desc, create};
static const void* get_factory(const char* id) {
  (void)id;
  return &factory;
}

#ifdef PEL_TEST_OLD_ABI
#define PEL_TEST_CLAIMED_VERSION \
  { 0u, 1u, 0u }
#else
#define PEL_TEST_CLAIMED_VERSION \
  { PEL_ABI_VERSION_MAJOR + 1u, 0u, 0u }
#endif
PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {
    sizeof(pel_plugin_entry_t), PEL_TEST_CLAIMED_VERSION, init, deinit, get_factory};

/* A plugin library written in plain C that claims another ABI major version
 * (the next one, or with -DPEL_TEST_OLD_ABI the 0.1 of before 1.0): the host
 * must refuse it with a message naming the file and both versions.
 * Being C, it also proves that the ABI headers compile as C99. */
#include "raw_plugin.h"

/* Describes nothing: the host must refuse the library before it asks. */
static const raw_factory_t factory = RAW_FACTORY(0, 0u, raw_no_instances);
static const void* get_factory(const char* id) {
  (void)id;
  return &factory.base;
}

#ifdef PEL_TEST_OLD_ABI
#define PEL_TEST_CLAIMED_VERSION \
  { 0u, 1u, 0u }
#else
#define PEL_TEST_CLAIMED_VERSION \
  { PEL_ABI_VERSION_MAJOR + 1u, 0u, 0u }
#endif
PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {
    sizeof(pel_plugin_entry_t), PEL_TEST_CLAIMED_VERSION, raw_init_ignore_path, raw_deinit,
    get_factory};

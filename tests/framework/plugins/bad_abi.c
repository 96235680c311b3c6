/* A plugin library written in plain C that claims another ABI major version:
 * the host must refuse it with a message naming the file and both versions.
 * Being C, it also proves that the ABI headers compile as C99. */
#include <pelorus/abi/pelorus.h>

static pel_status_t init(void) {
  return PEL_OK;
}
static void deinit(void) {}
static uint32_t count(void) {
  return 0;
}
static const pel_plugin_descriptor_t* desc(uint32_t i) {
  (void)i;
  return 0;
}
static uint32_t ccount(void) {
  return 0;
}
static const pel_command_descriptor_t* cdesc(uint32_t i) {
  (void)i;
  return 0;
}
static const pel_plugin_t* create(const char* id, const pel_host_t* h, char* e, uint32_t n) {
  (void)id;
  (void)h;
  (void)e;
  (void)n;
  return 0;
}
static const pel_plugin_factory_t factory = {
    sizeof(pel_plugin_factory_t), count, desc, create, ccount, cdesc};
static const pel_plugin_factory_t* get_factory(void) {
  return &factory;
}

PEL_EXPORT const pel_plugin_entry_t pel_plugin_entry = {
    sizeof(pel_plugin_entry_t), {PEL_ABI_VERSION_MAJOR + 1u, 0u, 0u}, init, deinit, get_factory};

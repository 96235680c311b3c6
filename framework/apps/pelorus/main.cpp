// The headless `pelorus` host binary. All logic lives in the host library so
// that tests and tools can reuse it.
#include "cli.hpp"

#if defined(__SANITIZE_ADDRESS__)
// Sanitizer builds only: Debian's Fast DDS 2.9 allocates a DataReader in its
// statistics module and deletes it through a base of another size, which
// AddressSanitizer reports as new-delete-type-mismatch (not suppressible by a
// suppression file) whenever the DDS transport shuts down. Every other check
// stays on; ASAN_OPTIONS set by the user still take precedence.
extern "C" const char* __asan_default_options() {
  return "new_delete_type_mismatch=0";
}
#endif

int main(int argc, char** argv) {
  return pelorus::host::main(argc, argv);
}

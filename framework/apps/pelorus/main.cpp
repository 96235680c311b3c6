// The headless `pelorus` host binary. All logic lives in the host library so
// that tests and tools can reuse it.
#include "cli.hpp"

int main(int argc, char** argv) {
  return pelorus::host::main(argc, argv);
}

/* Compiled as C99 with -Wall -Wextra -pedantic: the ABI headers are C-clean. */
#include <pelorus/abi/pelorus.h>
#include <stdio.h>

int main(void) {
  pel_tracks_t t;
  pel_version_t host = PEL_ABI_VERSION_INIT;
  t.header.struct_size = (uint32_t)sizeof t;
  printf("ABI %u.%u, Tracks %u bytes, compatible with itself: %d\n", host.major, host.minor,
         t.header.struct_size, pel_abi_compatible(host, host));
  return pel_abi_compatible(host, host) ? 0 : 1;
}

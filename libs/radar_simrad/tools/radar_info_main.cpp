// Stand-alone radar-info (same output as `pelorus radar-info`), handy without the host.
#include <cstdio>

#include "pelorus/radar_simrad/radar_info.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE.pcap[.gz]\n", argv[0]);
    return 1;
  }
  auto info = pelorus::radar_simrad::analyse_capture(argv[1]);
  std::puts(pelorus::radar_simrad::radar_info_json(info).c_str());
  return pelorus::radar_simrad::radar_info_exit_code(info);
}

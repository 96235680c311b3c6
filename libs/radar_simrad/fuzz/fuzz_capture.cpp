// libFuzzer target: the capture reader (pcap/pcapng/gzip, link layers, IPv4 reassembly) feeding
// the stream classifier and revolution tracker, as radar-info and the replay node use them.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pelorus/radar_simrad/capture.hpp"
#include "pelorus/radar_simrad/stream.hpp"

using namespace pelorus::radar_simrad;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  CaptureReader r;
  // Bound decompression so a tiny gzip bomb cannot exhaust the fuzzer's memory.
  if (!r.open_memory(std::vector<uint8_t>(data, data + size), size_t(16) << 20)) return 0;
  NavicoStream s;
  RevolutionTracker revs;
  NavicoStream::Handlers h;
  h.on_frame = [&](const UdpDatagram& d, const SpokeFrame& f, Channel) {
    for (uint32_t i = 0; i < f.count; ++i) revs.add(f.spokes[i].spoke_index(), d.stamp_ns);
  };
  s.set_handlers(h);
  UdpDatagram d;
  for (int n = 0; n < 100000 && r.next(d); ++n) s.feed(d);
  (void)revs.period_s();
  return 0;
}

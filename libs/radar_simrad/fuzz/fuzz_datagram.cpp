// libFuzzer target: every datagram decoder and the stream classifier on arbitrary bytes.
// The first byte picks the path, the rest is the datagram.
#include <cstddef>
#include <cstdint>

#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/stream.hpp"

using namespace pelorus::radar_simrad;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t sel = data[0];
  std::span<const uint8_t> d(data + 1, size - 1);
  static SpokeFrame frame;
  RejectCounters c;
  switch (sel % 6) {
    case 0:
    case 1:
    case 2: {
      const auto v = HeaderVariant(sel % 3);
      if (!decode_spoke_frame(d, v, frame, c)) {
        uint8_t out[kSamplesPerSpoke];
        for (uint32_t i = 0; i < frame.count; ++i) {
          unpack_samples(frame.spokes[i].data, out, 17);
          (void)frame.spokes[i].bearing_index();
        }
      }
      break;
    }
    case 3: {
      Report r;
      if (!decode_report(d, r)) (void)r.label();
      break;
    }
    case 4: {
      Beacon b;
      if (!decode_beacon(d, b)) (void)b.serial_looks_halo();
      (void)decode_command(d);
      break;
    }
    default: {
      // Through the classifier, on each role's group.
      NavicoStream s;
      static const Endpoint eps[] = {
          make_endpoint(236, 6, 7, 8, 6678), make_endpoint(236, 6, 7, 9, 6679),
          make_endpoint(236, 6, 7, 10, 6680), kBeaconGen3, make_endpoint(236, 6, 9, 51, 7059)};
      for (const Endpoint& e : eps) {
        UdpDatagram u;
        u.dst_ip = e.ip;
        u.dst_port = e.port;
        u.payload = d;
        s.feed(u);
      }
      break;
    }
  }
  return 0;
}

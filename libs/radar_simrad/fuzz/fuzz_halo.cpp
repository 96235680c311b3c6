// libFuzzer target: the HALO decoders on arbitrary bytes. The first byte picks the path, the
// rest is the datagram: spoke frames (4- and 8-bit lines) with Doppler classification of every
// sample, HALO reports, the heading/navigation/speed packets, HALO commands, and the stream with
// a HALO beacon's groups learned (so the bytes reach every HALO role through the classifier).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pelorus/radar_simrad/halo.hpp"
#include "pelorus/radar_simrad/navico.hpp"
#include "pelorus/radar_simrad/stream.hpp"

using namespace pelorus::radar_simrad;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t sel = data[0];
  // An exact-size copy: ASan flags any read past the datagram.
  const std::vector<uint8_t> buf(data + 1, data + size);
  std::span<const uint8_t> d(buf);
  static SpokeFrame frame;
  RejectCounters c;
  switch (sel % 5) {
    case 0: {
      if (!decode_spoke_frame(d, HeaderVariant::kGen3Plus, frame, c)) {
        uint8_t out[kSamplesPerSpoke];
        for (uint32_t i = 0; i < frame.count; ++i) {
          unpack_spoke(frame.spokes[i], out, 17);
          unsigned moving = 0;
          for (uint8_t v : out)
            moving += doppler_class(uint8_t(v / 17), DopplerMode(sel >> 6)) != DopplerClass::kNone;
          (void)moving;
        }
      }
      break;
    }
    case 1: {
      Report r;
      if (!decode_report(d, r)) (void)r.label();
      break;
    }
    case 2: {
      HaloNavPacket n;
      if (!decode_halo_info(d, n)) (void)(n.heading_deg() + n.cog_deg() + n.sog_mps());
      (void)decode_halo_speed(d, n);
      break;
    }
    case 3:
      (void)decode_command(d);
      break;
    default: {
      NavicoStream s;
      Beacon b;
      b.serial = "1902501034";
      b.a = {make_endpoint(236, 6, 9, 51, 7059), make_endpoint(236, 6, 9, 52, 7060),
             make_endpoint(236, 6, 9, 51, 7061)};
      b.b = ChannelAddresses{make_endpoint(236, 6, 9, 53, 7062), make_endpoint(236, 6, 9, 54, 7063),
                             make_endpoint(236, 6, 9, 53, 7064)};
      const std::vector<uint8_t> beacon = encode_beacon(b);
      UdpDatagram u;
      u.dst_ip = kBeaconGen3.ip, u.dst_port = kBeaconGen3.port;
      u.payload = beacon;
      s.feed(u);
      const Endpoint eps[] = {b.a.data, b.a.report, b.b->data, kHaloInfoGroup,
                              make_endpoint(236, 6, 9, 55, 7066)};
      for (const Endpoint& e : eps) {
        u.dst_ip = e.ip, u.dst_port = e.port;
        u.payload = d;
        s.feed(u);
      }
      (void)s.doppler_mode(Channel::kA);
      break;
    }
  }
  return 0;
}

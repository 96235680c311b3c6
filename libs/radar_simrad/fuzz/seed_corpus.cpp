// Builds the fuzz corpora from the real captures (run at build time; nothing is committed):
//   datagram corpus: the first few distinct datagrams of every size/kind, prefixed with the
//     selector byte fuzz_datagram.cpp expects;
//   capture corpus: each capture's first 64 KiB, gunzipped, plus one small gzip of it;
//   halo corpus (beside the datagram corpus, "halo/"): the same datagrams with the selector
//     byte fuzz_halo.cpp expects (spoke 0, report 1, HALO nav 2, command 3, other 4).
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "pelorus/radar_simrad/capture.hpp"
#include "pelorus/radar_simrad/stream.hpp"

using namespace pelorus::radar_simrad;
namespace fs = std::filesystem;

static void write(const fs::path& p, const std::vector<uint8_t>& v) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), long(v.size()));
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s DATAGRAM_DIR CAPTURE_DIR capture...\n", argv[0]);
    return 1;
  }
  const fs::path ddir = argv[1], cdir = argv[2];
  const fs::path hdir = ddir.parent_path() / "halo";
  fs::create_directories(ddir);
  fs::create_directories(cdir);
  fs::create_directories(hdir);
  int n = 0;
  for (int a = 3; a < argc; ++a) {
    std::ifstream f(argv[a], std::ios::binary);
    std::vector<uint8_t> img((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    std::vector<uint8_t> raw;
    std::string err;
    if (img.size() > 2 && img[0] == 0x1f && img[1] == 0x8b) {
      if (!gunzip(img, raw, size_t(1) << 30, err)) continue;
    } else {
      raw = img;
    }
    std::vector<uint8_t> head(raw.begin(), raw.begin() + long(std::min<size_t>(raw.size(), 65536)));
    const std::string stem = fs::path(argv[a]).filename().string();
    write(cdir / (stem + ".head.pcap"), head);
    std::vector<uint8_t> gz(compressBound(uLong(head.size())) + 64);
    z_stream zs{};
    deflateInit2(&zs, 9, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
    zs.next_in = head.data(), zs.avail_in = uInt(head.size());
    zs.next_out = gz.data(), zs.avail_out = uInt(gz.size());
    deflate(&zs, Z_FINISH);
    gz.resize(zs.total_out);
    deflateEnd(&zs);
    write(cdir / (stem + ".head.pcap.gz"), gz);

    CaptureReader r;
    if (!r.open_memory(raw)) continue;
    NavicoStream s;
    std::map<std::pair<int, size_t>, int> seen, seen_halo;
    UdpDatagram d;
    while (r.next(d)) {
      const Role role = s.classify(d.dst_ip, d.dst_port);
      s.feed(d);  // learns the groups a beacon announces (HALO)
      {
        const uint8_t hs = role == Role::kSpoke     ? 0
                           : role == Role::kReport  ? 1
                           : role == Role::kNav     ? 2
                           : role == Role::kCommand ? 3
                                                    : 4;
        if (seen_halo[{int(hs), d.payload.size()}]++ < 2) {
          std::vector<uint8_t> v{uint8_t(hs | 0x40)};  // 0x40: Doppler "both" for spokes
          v.insert(v.end(), d.payload.begin(), d.payload.end());
          write(hdir / (stem + "." + std::to_string(n++)), v);
        }
      }
      uint8_t sel;
      switch (role) {
        case Role::kSpoke:
          sel = 0;
          break;
        case Role::kReport:
          sel = 3;
          break;
        case Role::kBeacon:
        case Role::kCommand:
          sel = 4;
          break;
        default:
          sel = 5;
          break;
      }
      if (seen[{int(sel), d.payload.size()}]++ >= 2) continue;
      std::vector<uint8_t> v{sel};
      v.insert(v.end(), d.payload.begin(), d.payload.end());
      write(ddir / (stem + "." + std::to_string(n++)), v);
      if (sel == 0) {  // the same frame through the classifier path too
        v[0] = 5;
        write(ddir / (stem + "." + std::to_string(n++)), v);
      }
    }
  }
  std::printf("seeded %d datagrams\n", n);
  return 0;
}

// `pelorus nmea-decode FILE|-` : one JSON object per decoded sentence or AIS
// message and one per rejected line, on stdout; a summary on stderr.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <pelorus/sdk/plugin.hpp>

#include "pcap_udp.hpp"
#include "pelorus/nmea/stream.hpp"

namespace pelorus::nmea_plugin {

using namespace pelorus::nmea;

namespace {

const char* kUsage =
    "usage: pelorus nmea-decode [--pcap [--port N]] [--no-checksum] [--errors-only] FILE|-\n"
    "  Decodes NMEA 0183 / AIS (!AIVDM) lines: one JSON object per decoded sentence or AIS\n"
    "  message (gpsd field names), one {\"class\":\"ERROR\",...} per rejected line.\n"
    "  --pcap       FILE is a pcap capture: decode its UDP payloads (--port, default 10110;\n"
    "               0 = every UDP datagram)\n"
    "  --no-checksum  accept sentences without *hh\n"
    "  --errors-only  print only the rejections\n"
    "  Exit code: 0 if every line decoded, 3 if some were rejected, 1 usage, 2 unreadable input.\n";

int decode_command(const ToolHost&, const std::vector<std::string>& args) {
  std::string file;
  bool pcap = false, errors_only = false;
  int port = 10110;
  ParseOptions po;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--pcap") {
      pcap = true;
    } else if (a == "--port" && i + 1 < args.size()) {
      port = std::atoi(args[++i].c_str());
      if (port < 0 || port > 65535) {
        std::fprintf(stderr, "nmea-decode: --port %s not in 0..65535\n", args[i].c_str());
        return 1;
      }
    } else if (a == "--no-checksum") {
      po.require_checksum = false;
    } else if (a == "--errors-only") {
      errors_only = true;
    } else if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (file.empty() && (a == "-" || a[0] != '-')) {
      file = a;
    } else {
      std::fprintf(stderr, "nmea-decode: unexpected argument '%s'\n%s", a.c_str(), kUsage);
      return 1;
    }
  }
  if (file.empty()) {
    std::fputs(kUsage, stderr);
    return 1;
  }
  StreamDecoder dec(po);
  const std::string device = file == "-" ? "stdin" : file;
  std::string out;
  auto print = [&](const std::vector<DecodedEvent>& events) {
    for (const auto& e : events) {
      if (errors_only && e.kind != DecodedEvent::Kind::kRejected) continue;
      Json j = e.to_json();
      if (e.kind == DecodedEvent::Kind::kAis) j["device"] = device;
      out = dump_line(j);
      out.push_back('\n');
      std::fwrite(out.data(), 1, out.size(), stdout);
    }
  };
  if (pcap) {
    PcapUdpReader r;
    try {
      r.open(file);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "nmea-decode: %s\n", e.what());
      return 2;
    }
    LineSplitter split;
    while (auto d = r.next(static_cast<uint16_t>(port))) {
      std::vector<LineSplitter::Line> lines;
      split.feed(d->payload, lines);
      if (auto tail = split.finish()) lines.push_back(*tail);
      for (const auto& l : lines) print(dec.feed_line(l.text));
    }
    if (r.truncated())
      std::fprintf(stderr, "nmea-decode: %s: truncated last record\n", file.c_str());
  } else {
    std::istream* in = &std::cin;
    std::ifstream f;
    if (file != "-") {
      f.open(file, std::ios::binary);
      if (!f) {
        std::fprintf(stderr, "nmea-decode: cannot open '%s'\n", file.c_str());
        return 2;
      }
      in = &f;
    }
    std::string line;
    while (std::getline(*in, line)) print(dec.feed_line(line));
  }
  print(dec.finish());
  std::fflush(stdout);
  const auto& st = dec.stats();
  std::fprintf(stderr, "nmea-decode: %llu lines: %llu nav, %llu AIS, %llu other, %llu rejected",
               static_cast<unsigned long long>(st.lines), static_cast<unsigned long long>(st.nav),
               static_cast<unsigned long long>(st.ais), static_cast<unsigned long long>(st.other),
               static_cast<unsigned long long>(st.rejected));
  for (const auto& [reason, n] : st.rejected_by_reason)
    std::fprintf(stderr, " %s=%llu", reason.c_str(), static_cast<unsigned long long>(n));
  std::fputc('\n', stderr);
  return st.rejected ? 3 : 0;
}

}  // namespace

PEL_REGISTER_COMMAND("nmea-decode", "decode NMEA 0183 / AIS lines to JSON (gpsd field names)",
                     decode_command);

}  // namespace pelorus::nmea_plugin

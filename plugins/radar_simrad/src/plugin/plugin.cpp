// The radar_simrad plugin library: entry point and the `pelorus radar-info` command.
#include <cstdio>

#include "common.hpp"
#include "pelorus/radar_simrad/radar_info.hpp"

namespace {

int radar_info_command(const pelorus::ToolHost&, const std::vector<std::string>& args) {
  using namespace pelorus::radar_simrad;
  std::string file;
  HeaderVariant v = HeaderVariant::kAuto;
  CaptureGroups groups;
  const char* usage =
      "usage: pelorus radar-info FILE.pcap[.gz] [--header auto|br24|4g] [--data-a IP:PORT] "
      "[--report-a IP:PORT] [--data-b IP:PORT] [--report-b IP:PORT]\n";
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if ((a == "--data-a" || a == "--report-a" || a == "--data-b" || a == "--report-b") &&
        i + 1 < args.size()) {
      try {
        const Endpoint e = parse_endpoint(args[++i], a);
        const int c = a.back() == 'a' ? 0 : 1;
        (a.rfind("--data", 0) == 0 ? groups.data[c] : groups.report[c]) = e;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "radar-info: %s\n", e.what());
        return 1;
      }
      continue;
    }
    if (args[i] == "--header" && i + 1 < args.size()) {
      try {
        v = parse_variant(args[++i], "--header");
      } catch (const std::exception& e) {
        std::fprintf(stderr, "radar-info: %s\n", e.what());
        return 1;
      }
    } else if (args[i] == "-h" || args[i] == "--help") {
      std::printf(
          "%s"
          "Prints one JSON object describing the Navico radar traffic in the capture.\n"
          "--data-X / --report-X: groups of channel A/B to decode besides the well-known and "
          "beacon-announced ones (a HALO capture without its beacon).\n"
          "Exit code: 0 Navico radar (BR24/3G/4G/HALO) found, 2 unreadable file, 3 no radar.\n",
          usage);
      return 0;
    } else if (file.empty()) {
      file = args[i];
    } else {
      std::fprintf(stderr, "radar-info: unexpected argument '%s'\n", args[i].c_str());
      return 1;
    }
  }
  if (file.empty()) {
    std::fprintf(stderr, "%s", usage);
    return 1;
  }
  const RadarInfo info = analyse_capture(file, v, groups);
  std::printf("%s\n", radar_info_json(info).c_str());
  if (!info.error.empty()) std::fprintf(stderr, "radar-info: %s\n", info.error.c_str());
  return radar_info_exit_code(info);
}

}  // namespace

PEL_REGISTER_COMMAND("radar-info", "describe a Navico radar capture (.pcap/.pcap.gz) as JSON",
                     radar_info_command);
PEL_PLUGIN_LIBRARY();

// The radar_simrad plugin library: entry point and the `pelorus radar-info` command.
#include <cstdio>

#include "common.hpp"
#include "pelorus/radar_simrad/radar_info.hpp"

namespace {

int radar_info_command(const pelorus::ToolHost&, const std::vector<std::string>& args) {
  using namespace pelorus::radar_simrad;
  std::string file;
  HeaderVariant v = HeaderVariant::kAuto;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--header" && i + 1 < args.size()) {
      try {
        v = parse_variant(args[++i], "--header");
      } catch (const std::exception& e) {
        std::fprintf(stderr, "radar-info: %s\n", e.what());
        return 1;
      }
    } else if (args[i] == "-h" || args[i] == "--help") {
      std::printf(
          "usage: pelorus radar-info FILE.pcap[.gz] [--header auto|br24|4g]\n"
          "Prints one JSON object describing the Navico radar traffic in the capture.\n"
          "Exit code: 0 Navico radar (BR24/3G/4G/HALO) found, 2 unreadable file, 3 no radar.\n");
      return 0;
    } else if (file.empty()) {
      file = args[i];
    } else {
      std::fprintf(stderr, "radar-info: unexpected argument '%s'\n", args[i].c_str());
      return 1;
    }
  }
  if (file.empty()) {
    std::fprintf(stderr, "usage: pelorus radar-info FILE.pcap[.gz] [--header auto|br24|4g]\n");
    return 1;
  }
  const RadarInfo info = analyse_capture(file, v);
  std::printf("%s\n", radar_info_json(info).c_str());
  if (!info.error.empty()) std::fprintf(stderr, "radar-info: %s\n", info.error.c_str());
  return radar_info_exit_code(info);
}

}  // namespace

PEL_REGISTER_COMMAND("radar-info", "describe a Navico radar capture (.pcap/.pcap.gz) as JSON",
                     radar_info_command);
PEL_PLUGIN_LIBRARY();

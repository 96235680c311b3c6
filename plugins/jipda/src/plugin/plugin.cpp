// The jipda plugin library: the JIPDA tracker node (org.pelorus.jipda). Same
// ports, messages and parameters as org.pelorus.ipda plus the cluster caps, so
// a graph swaps one for the other by its `plugin:` line (vars.tracker).
#include <memory>
#include <pelorus/sdk/plugin.hpp>
#include <string>

#include "pelorus/ipda/tracker_node.hpp"
#include "pelorus/jipda/tracker.hpp"

namespace pelorus::jipda {
namespace {

struct JipdaTraits {
  static constexpr const char* kId = "org.pelorus.jipda";
  static constexpr const char* kName = "JIPDA tracker";
  static constexpr const char* kDescription =
      "Joint IPDA: exact joint association events over clusters of tracks sharing plots, "
      "existence per track as in IPDA; NCV motion, converted polar noise, single-point "
      "initiation, P_C/P_T track logic";
  static void extra_params(PluginSpec& s) {
    for (const ipda::ParamInfo& p : jipda_param_table()) {
      s.param_int(p.name, std::strtoll(p.default_text, nullptr, 10), static_cast<int64_t>(p.min),
                  static_cast<int64_t>(p.max), p.description);
    }
  }
  static std::unique_ptr<ipda::Tracker> make(const ipda::TrackerParams& p, Node& node) {
    JipdaParams jp;
    for (const ipda::ParamInfo& info : jipda_param_table()) {
      const std::string err =
          set_jipda_param(jp, info.name, std::to_string(node.param_int(info.name)));
      if (!err.empty()) throw ConfigError(err);
    }
    return std::make_unique<Tracker>(p, jp);
  }
};

using JipdaNode = ipda::TrackerNode<JipdaTraits>;

}  // namespace
}  // namespace pelorus::jipda

PEL_REGISTER_NODE(pelorus::jipda::JipdaNode);
PEL_PLUGIN_LIBRARY();

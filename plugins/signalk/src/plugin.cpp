// Entry point of pelorus_signalk.so: the output and input nodes register themselves in their
// own translation units.
#include <pelorus/sdk/plugin.hpp>

PEL_PLUGIN_LIBRARY();

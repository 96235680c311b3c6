// Entry point of pelorus_nmea.so: input, output and AIS fusion nodes plus the
// nmea-decode command are registered in their own translation units.
#include <pelorus/sdk/plugin.hpp>

PEL_PLUGIN_LIBRARY();

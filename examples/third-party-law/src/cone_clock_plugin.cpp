// The plugin's one exporting translation unit: the descriptor (ABI, build id, law table).
#include "cone_clock.hpp"

#include <sailforce/plugin.hpp>

#ifndef CONE_CLOCK_VERSION
#define CONE_CLOCK_VERSION "0.0.0"
#endif

SAILFORCE_FORCE_PLUGIN("cone_clock", CONE_CLOCK_VERSION,
                       sailforce::law_entry<cone_clock::ConeClockLaw>("user.cone-clock"))

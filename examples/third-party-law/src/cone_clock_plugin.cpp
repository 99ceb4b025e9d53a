// The plugin's one exporting translation unit: the descriptor (ABI, build id, law table).
#include "cone_clock.hpp"

#include <sailforce/plugin.hpp>

SAILFORCE_FORCE_PLUGIN("cone_clock", SAILFORCE_PLUGIN_VERSION,
                       sailforce::law_entry<cone_clock::ConeClockLaw>("user.cone-clock"))

// The plugin's one exporting translation unit: the descriptor (ABI, build id, model table).
#include "solar_electric.hpp"

#include <sailforce/plugin.hpp>

SAILFORCE_FORCE_PLUGIN("solar_electric", SAILFORCE_PLUGIN_VERSION,
                       sailforce::model_entry<solar_electric::SolarElectricThrust>("thrust.solar-electric"))

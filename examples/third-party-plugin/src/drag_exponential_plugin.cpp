// The plugin's one exporting translation unit: the descriptor (ABI, build id, model table).
#include "drag_exponential.hpp"

#include <sailforce/plugin.hpp>

#ifndef DRAG_EXPONENTIAL_VERSION
#define DRAG_EXPONENTIAL_VERSION "0.0.0"
#endif

SAILFORCE_FORCE_PLUGIN("drag_exponential", DRAG_EXPONENTIAL_VERSION,
                       sailforce::model_entry<drag_exponential::ExponentialDrag>("drag.exponential"))

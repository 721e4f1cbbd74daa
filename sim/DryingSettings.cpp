#include "DryingSettings.h"

#include <cmath>

namespace ug::sim {

std::string DryingSettings::validate() const
{
    if (!std::isfinite(globalSpeed) || globalSpeed < 0.0 || globalSpeed > 1e4)
        return "drying globalSpeed must be in [0, 10000], got " + std::to_string(globalSpeed);
    if (!std::isfinite(layerSpeed) || layerSpeed < 0.0 || layerSpeed > 1e4)
        return "drying layerSpeed must be in [0, 10000], got " + std::to_string(layerSpeed);
    return {};
}

} // namespace ug::sim

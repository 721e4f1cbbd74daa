#pragma once
// How fast a layer dries: the canvas-wide speed times the layer's own, or not at all.
//
// Paused freezes the drying clock (water stays, useful while arranging a frame);
// permanently wet keeps paint wet and pushable forever (paint on glass under the camera).
#include <string>

namespace ug::sim {

struct DryingSettings
{
    double globalSpeed = 1.0; // multiplies evaporation, absorption and the drying clock
    double layerSpeed = 1.0;
    bool paused = false;
    bool permanentlyWet = false;

    double effectiveSpeed() const { return (paused || permanentlyWet) ? 0.0 : globalSpeed * layerSpeed; }
    // Empty when valid, else a message naming the bad field.
    std::string validate() const;
    bool operator==(const DryingSettings&) const = default;
};

} // namespace ug::sim

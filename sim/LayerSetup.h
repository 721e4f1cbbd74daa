#pragma once
// Everything a layer simulation needs besides its canvas state: the canvas geometry (mm),
// the paper shared by the canvas' layers, the medium's parameters, the pigment of each
// slot, an optional mask and the drying settings.
#include "CanvasState.h"
#include "DryingSettings.h"
#include "Paper.h"
#include "Pigment.h"
#include "SimParams.h"
#include "TiledGrid.h"

#include <memory>
#include <string>
#include <vector>

namespace ug::sim {

struct LayerSetup
{
    CanvasGeometry geometry;
    std::shared_ptr<const Paper> paper;
    SimParams params;
    std::vector<Pigment> pigments;          // slot k -> pigment
    std::shared_ptr<const TiledGrid> mask;  // 1 channel, 1 = blocked; may be null
    DryingSettings drying;

    // Empty when the setup can run, else a message naming what is wrong.
    std::string validate() const;
    // A convenient default: watercolour on glass, Curtis palette slots, no mask.
    static LayerSetup make(const CanvasGeometry& g, Medium m, Substrate s, std::uint32_t paperSeed,
                           std::vector<Pigment> pigments);
};

} // namespace ug::sim

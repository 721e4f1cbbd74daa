#pragma once
// The shape measures that tell a finger from a tissue or a palm: size, roundness and how
// soft (partly pressed, diffuse) the contact is. The FTIR tracker measures them on the camera
// blob; fromFootprint() measures them on any footprint (touch, replay).
#include <QtGlobal>

namespace ug::input {

class Footprint;

struct FootprintFeatures
{
    double areaMm2 = 0.0;
    double roundness = 1.0; // 4 pi area / perimeter^2: 1 for a disc, lower for ragged or long shapes
    double softness = 0.0;  // 1 - mean weight of the covered cells: 0 hard contact, ~1 faint

    static FootprintFeatures fromFootprint(const Footprint& footprint);
};

} // namespace ug::input

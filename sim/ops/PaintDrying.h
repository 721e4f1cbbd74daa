#pragma once
// The drying clock of paint volume (impasto): wetness falls by speed * dt / dryTime; when
// it reaches zero the wet volume and its pigment move to the dried channels, which pushing
// no longer moves. Pointwise, in place.
namespace ug::sim::ops {

struct PaintDryingParams
{
    float decrement = 0.0f; // speed * dt / dryTime
    int slots = 0;
};

struct PaintDryingTile
{
    float* wetness;
    float* volume;
    float* dryVolume;
    float* suspended[16];
    float* deposited[16];
};

void paintDryingTile(const PaintDryingParams& p, const PaintDryingTile& t);

} // namespace ug::sim::ops

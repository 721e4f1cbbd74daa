#pragma once
// The support under the paint of a canvas, shared by all its layers: glass over a light
// table, or a watercolour paper with a procedural height and absorbency texture.
//
// The texture is a continuous function of position in millimetres (seeded fractal value
// noise), sampled at cell centres, so the same seed gives the same paper at any resolution
// and on any machine (integer hashing only, no std::rand).
#include "CanvasState.h"
#include "Medium.h"
#include "TiledGrid.h"

#include <cstdint>

namespace ug::sim {

class Paper
{
public:
    enum PaperChannel : int { Height = 0, Absorbency = 1, ChannelCount = 2 };

    // Throws std::invalid_argument for an invalid geometry.
    Paper(Substrate substrate, std::uint32_t seed, const CanvasGeometry& geometry);

    Substrate substrate() const { return m_substrate; }
    std::uint32_t seed() const { return m_seed; }
    const CanvasGeometry& geometry() const { return m_geometry; }
    bool isGlass() const { return m_substrate == Substrate::Glass; }
    // Glass holds no water: capillary capacity is multiplied by this (0 or 1).
    float capacityScale() const { return isGlass() ? 0.0f : 1.0f; }
    // Height of the relief at h = 1 over h = 0, mm (drives the water's paper slope).
    double reliefMm() const;
    // The largest downhill sum of a cell: how far (0..4, in normalised height) it stands above
    // its lower neighbours, summed over its four faces. The steepest donor of the granulation
    // drift (see ops::paperTransferPasses).
    float maxDownhillSum() const { return m_maxDownhillSum; }
    // Reflectance of bare paper (white), or of the light table diffuser seen through glass.
    double whiteness() const;

    // Channels Height (0..1, 0.5 flat glass) and Absorbency (0..1, 0 glass).
    const TiledGrid& grid() const { return m_grid; }
    float height(int x, int y) const { return m_grid.at(Height, x, y); }
    float absorbency(int x, int y) const { return m_grid.at(Absorbency, x, y); }

    // The continuous texture, for any point in mm.
    static float sampleHeight(Substrate s, std::uint32_t seed, double xMm, double yMm);
    static float sampleAbsorbency(Substrate s, std::uint32_t seed, double xMm, double yMm);

private:
    Substrate m_substrate;
    std::uint32_t m_seed;
    CanvasGeometry m_geometry;
    TiledGrid m_grid;
    float m_maxDownhillSum = 0.0f;
};

} // namespace ug::sim

#pragma once
// The paint of one layer of one frame: a TiledGrid whose channels have names and meaning.
//
// The channel set is defined here, once, for every backend, the document and the file
// format: a fixed set of per-cell channels followed by two channels per pigment slot.
// Velocities live on a staggered (MAC) grid: VelocityU of cell (x, y) is the velocity on
// the face between cells x-1 and x; VelocityV the face between rows y-1 and y. Faces on
// the canvas border are closed (zero).
#include "TiledGrid.h"

#include <string>
#include <string_view>

namespace ug::sim {

enum class Channel : int {
    Water = 0,    // depth of the shallow water layer, mm
    VelocityU,    // x velocity on the left face, mm/s
    VelocityV,    // y velocity on the top face, mm/s
    Pressure,     // shallow-water potential (hydrostatic + edge term), mm^2/s^2
    Capillary,    // water held in the paper, mm
    PaintVolume,  // wet impasto paint height, mm
    Wetness,      // drying clock: 1 wet, 0 dry
    WetMask,      // 1 where the shallow water layer exists (M in Curtis)
    DryVolume,    // dried impasto paint height, mm (no longer pushable)
    Count
};
inline constexpr int kFixedChannels = int(Channel::Count);
inline constexpr int kChannelsPerPigment = 2; // suspended, deposited
inline constexpr int kMaxPigmentSlots = 16;

// Physical and cell size of a canvas; physics parameters are per millimetre.
struct CanvasGeometry
{
    int width = 0;          // cells
    int height = 0;         // cells
    double widthMm = 0.0;
    double heightMm = 0.0;
    double cellSizeMm() const { return width > 0 ? widthMm / width : 0.0; }
    // 1..kMaxGridSide cells and (0, kMaxMm] mm a side.
    bool isValid() const;
    static constexpr double kMaxMm = 10000.0; // 10 m of glass
    bool operator==(const CanvasGeometry&) const = default;
};

class CanvasState
{
public:
    CanvasState() = default;
    // Throws std::invalid_argument for a bad size or pigment slot count.
    CanvasState(int width, int height, int pigmentSlots);

    static int channelCountFor(int pigmentSlots) { return kFixedChannels + kChannelsPerPigment * pigmentSlots; }
    static int channelOf(Channel c) { return int(c); }
    static int suspendedChannel(int slot) { return kFixedChannels + kChannelsPerPigment * slot; }
    static int depositedChannel(int slot) { return kFixedChannels + kChannelsPerPigment * slot + 1; }
    // Stable names used in files and exports: "water", "suspended.0", "deposited.3", ...
    static std::string channelName(int channel);
    // -1 when the name is unknown.
    static int channelFromName(std::string_view name);

    int width() const { return m_grid.width(); }
    int height() const { return m_grid.height(); }
    int pigmentSlots() const { return m_pigmentSlots; }
    int channelCount() const { return m_grid.channels(); }
    bool isNull() const { return m_grid.isNull(); }

    const TiledGrid& grid() const { return m_grid; }
    TiledGrid& grid() { return m_grid; }

    float at(Channel c, int x, int y) const { return m_grid.at(int(c), x, y); }
    void set(Channel c, int x, int y, float v) { m_grid.set(int(c), x, y, v); }
    double total(Channel c) const { return m_grid.sum(int(c)); }
    double totalSuspended(int slot) const { return m_grid.sum(suspendedChannel(slot)); }
    double totalDeposited(int slot) const { return m_grid.sum(depositedChannel(slot)); }

    bool operator==(const CanvasState& o) const { return m_pigmentSlots == o.m_pigmentSlots && m_grid == o.m_grid; }

private:
    int m_pigmentSlots = 0;
    TiledGrid m_grid;
};

} // namespace ug::sim

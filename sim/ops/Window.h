#pragma once
// A padded copy of one channel of one tile plus a halo of its neighbours.
//
// Every simulation stage is a pure function from windows of the previous state to the
// tile's new planes, the way a GL compute shader reads its work group's tile plus halo
// into shared memory. Cells outside the grid read as zero; whether a cell takes part at
// all is a separate "open" window (inside the grid, in a stepped tile, not masked).
#include "TiledGrid.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace ug::sim::ops {

inline constexpr int kMaxHalo = 20;

struct Window
{
    int halo = 0;
    int stride = 0;
    float* base = nullptr; // cell (0, 0) of the tile; valid for -halo <= x, y < kTileSize + halo
    const float* row(int y) const { return base + std::ptrdiff_t(y) * stride; }
    float* row(int y) { return base + std::ptrdiff_t(y) * stride; }
    float at(int x, int y) const { return base[std::ptrdiff_t(y) * stride + x]; }
};

// Per-thread scratch from which windows are cut; reset before each tile.
class WindowArena
{
public:
    Window alloc(int halo);
    void reset() { m_used = 0; }
    static WindowArena& local();

private:
    std::vector<float> m_buffer;
    std::size_t m_used = 0;
    std::vector<std::vector<float>> m_overflow;
};

// Tile origin and extent of tile `tile` in grid `g`.
struct TileInfo
{
    int tile = 0;
    int tx = 0, ty = 0;
    int x0 = 0, y0 = 0; // first cell
    int w = 0, h = 0;   // cells inside the grid
};
TileInfo tileInfo(const TiledGrid& g, int tile);

// std::max and std::min on values, the same result for every input (NaN and signed zeros
// included): std::max(a, b) is (a < b) ? b : a, std::min(a, b) is (b < a) ? b : a. They take
// references, and GCC sometimes keeps that as a select between two addresses, one of them a
// constant spilled to the stack, which does not vectorise.
inline float maxSelect(float a, float b)
{
    return a < b ? b : a;
}
inline float minSelect(float a, float b)
{
    return b < a ? b : a;
}

// std::clamp(v, lo, hi) written as two selects, so loops that use it vectorise; the same
// result for every input, NaN and lo > hi included.
inline float clampSelect(float v, float lo, float hi)
{
    const float t = hi < v ? hi : v;
    return v < lo ? lo : t;
}

// c ? a : b with both operands read, as a bit blend: the compiler vectorises it where a
// select between two loads would become a branch.
inline float blend(bool c, float a, float b)
{
    std::uint32_t ua, ub;
    std::memcpy(&ua, &a, sizeof ua);
    std::memcpy(&ub, &b, sizeof ub);
    const std::uint32_t m = 0u - std::uint32_t(c);
    const std::uint32_t r = (ua & m) | (ub & ~m);
    float out;
    std::memcpy(&out, &r, sizeof out);
    return out;
}

// Whether any of row[lo, hi) is > 0, as a count of comparisons, so it vectorises (a max
// reduction of floats does not: its order matters for NaN).
[[gnu::always_inline]] inline bool anyPositive(const float* __restrict row, int lo, int hi)
{
    int n = 0;
    for (int x = lo; x < hi; ++x)
        n += row[x] > 0.0f ? 1 : 0;
    return n > 0;
}

void gather(Window& win, const TiledGrid& g, int channel, int tile);
// Several windows of one tile, the same result as a gather of each: the tile's own rows of
// all of them are copied row by row in turn, so that their planes stream from memory at once
// instead of one after another (a core keeps more reads in flight over several streams:
// copying 16 KB planes from memory one at a time ran at 1.5 us each, five at a time row by row
// at 1.0 us, on this project's VM; the wet step at 1024² 2-3% faster), and each row is asked
// for (software prefetch) eight rows ahead of its copy, with the first line of the right
// neighbour's row (its halo columns, up to 16) and, past the last row, up to eight halo rows of
// the neighbour below (another 9-11% at 1024²: the hardware prefetcher alone keeps too few reads
// in flight). The halos are copied window by window after the rows; those of the left and upper
// neighbours, gathered a moment ago, are usually in cache. gather() is a set of one. Throws
// std::logic_error for a count outside [0, kMaxGatherSet].
struct GatherSource
{
    Window* win;
    const TiledGrid* grid;
    int channel;
};
inline constexpr int kMaxGatherSet = 24;
void gatherSet(const GatherSource* sources, int count, int tile);
// A window of one byte per cell, cut from the same layout as Window (same halo, same stride).
struct ByteWindow
{
    int halo = 0;
    int stride = 0;
    std::uint8_t* base = nullptr; // cell (0, 0) of the tile
};
// A per-tile byte store: tile t's cells at store[t * kTileCells + y * kTileSize + x].
// Copies tile `tile` and its halo into `win`; cells of tiles outside the grid or not stepped
// (stepped[t] == 0) read 0, whatever the store holds there.
void gatherBytes(ByteWindow& win, const TiledGrid& g, const std::uint8_t* store, const std::uint8_t* stepped,
                 int tile);

// Whether every cell of a tile plane is zero (either sign of zero; NaN is not): ORs the bits
// below the sign a block at a time, which vectorises, instead of a compare-and-exit per cell.
// A kernel variant: the stepper asks it of every plane a pass writes.
bool planeIsZero(const float* plane);

// Whether a kernel that finds all its outputs +0 may leave them unwritten (its caller, told so,
// treats them as zero planes) or writes the zeros.
enum class LeaveZeros : bool { No, Yes };
// 1 where the cell is inside the grid, its tile is stepped and the mask (channel 0 of
// `mask`, may be null) is below 0.5; else 0.
void gatherOpen(Window& win, const TiledGrid& g, int tile, const std::uint8_t* stepped,
                const TiledGrid* mask);

} // namespace ug::sim::ops

#include "Window.h"
#include "KernelDispatch.h"

#include <cstring>
#include <stdexcept>
#include <string>

namespace ug::sim::ops {

Window WindowArena::alloc(int halo)
{
    // A halo reaches into the eight neighbouring tiles at most (the stepper's passes rely on it).
    if (halo < 0 || halo > kMaxHalo)
        throw std::logic_error("WindowArena::alloc: halo " + std::to_string(halo) + " is outside [0, " +
                               std::to_string(kMaxHalo) + "]");
    const int stride = kTileSize + 2 * halo;
    const std::size_t need = std::size_t(stride) * std::size_t(stride);
    if (m_buffer.empty())
        m_buffer.resize(std::size_t(48) * (kTileSize + 2 * kMaxHalo) * (kTileSize + 2 * kMaxHalo));
    float* p;
    if (m_used + need <= m_buffer.size()) {
        p = m_buffer.data() + m_used;
        m_used += need;
    } else {
        m_overflow.emplace_back(need); // never reallocates windows already handed out
        p = m_overflow.back().data();
    }
    Window w;
    w.halo = halo;
    w.stride = stride;
    w.base = p + std::size_t(halo) * stride + halo;
    return w;
}

WindowArena& WindowArena::local()
{
    thread_local WindowArena arena;
    arena.reset();
    arena.m_overflow.clear();
    return arena;
}

TileInfo tileInfo(const TiledGrid& g, int tile)
{
    TileInfo t;
    t.tile = tile;
    t.tx = tile % g.tilesX();
    t.ty = tile / g.tilesX();
    t.x0 = t.tx * kTileSize;
    t.y0 = t.ty * kTileSize;
    t.w = g.tileWidth(tile);
    t.h = g.tileHeight(tile);
    return t;
}

namespace {
// The window split into 3x3 regions, one per neighbouring tile.
struct Span
{
    int lo, hi; // window coordinates [lo, hi)
};
UG_SIM_KERNEL_HELPER Span span(int d, int halo)
{
    if (d < 0)
        return {-halo, 0};
    if (d == 0)
        return {0, kTileSize};
    return {kTileSize, kTileSize + halo};
}

// Copies `rows` rows of `n` floats (source stride kTileSize), or zeroes them (src null). The
// halo strips are a few floats wide, and a library call per row of one to eight floats costs
// more than the copy: the widths the stages use are fixed-size loops the compiler unrolls
// (sim/CMakeLists.txt keeps GCC from turning them back into a call per row). A switch, not a
// table of function pointers: each case is inlined into the gather's kernel variants.
template <int N>
UG_SIM_KERNEL_HELPER void copyRowsFixed(float* __restrict dst, std::ptrdiff_t dstStride,
                                        const float* __restrict src, int rows)
{
    for (int y = 0; y < rows; ++y) {
        float* __restrict d = dst + std::ptrdiff_t(y) * dstStride;
        if (src) {
            const float* __restrict s = src + std::ptrdiff_t(y) * kTileSize;
            for (int x = 0; x < N; ++x)
                d[x] = s[x];
        } else {
            for (int x = 0; x < N; ++x)
                d[x] = 0.0f;
        }
    }
}

UG_SIM_KERNEL_HELPER void copyRows(float* dst, std::ptrdiff_t dstStride, const float* src, int rows, int n)
{
    switch (n) {
    case 1:
        return copyRowsFixed<1>(dst, dstStride, src, rows);
    case 2:
        return copyRowsFixed<2>(dst, dstStride, src, rows);
    case 3:
        return copyRowsFixed<3>(dst, dstStride, src, rows);
    case 4:
        return copyRowsFixed<4>(dst, dstStride, src, rows);
    case 5:
        return copyRowsFixed<5>(dst, dstStride, src, rows);
    case 6:
        return copyRowsFixed<6>(dst, dstStride, src, rows);
    case 7:
        return copyRowsFixed<7>(dst, dstStride, src, rows);
    case 8:
        return copyRowsFixed<8>(dst, dstStride, src, rows);
    case kTileSize:
        return copyRowsFixed<kTileSize>(dst, dstStride, src, rows);
    default:
        break;
    }
    const std::size_t bytes = std::size_t(n) * sizeof(float);
    for (int y = 0; y < rows; ++y) {
        float* d = dst + std::ptrdiff_t(y) * dstStride;
        if (src)
            std::memcpy(d, src + std::ptrdiff_t(y) * kTileSize, bytes);
        else
            std::memset(d, 0, bytes);
    }
}

// Sets `rows` rows of window cells [lo, hi) to `value`.
UG_SIM_KERNEL_HELPER void fillRows(Window& win, int y0, int y1, int lo, int hi, float value)
{
    for (int y = y0; y < y1; ++y) {
        float* __restrict d = win.row(y);
        for (int x = lo; x < hi; ++x)
            d[x] = value;
    }
}
// The non-empty regions of a window of halo `halo` around `tile`, one per neighbouring tile:
// fn(dx, dy, sy, sx, nt) with the neighbour's offset, the region's window rows and columns and
// the neighbour's tile index (-1 outside the grid).
template <class Fn> UG_SIM_KERNEL_HELPER void forEachRegion(const TiledGrid& g, int tile, int halo, Fn&& fn)
{
    const int tx = tile % g.tilesX(), ty = tile / g.tilesX();
    for (int dy = -1; dy <= 1; ++dy) {
        const Span sy = span(dy, halo);
        if (sy.lo == sy.hi)
            continue;
        for (int dx = -1; dx <= 1; ++dx) {
            const Span sx = span(dx, halo);
            if (sx.lo == sx.hi)
                continue;
            const int ntx = tx + dx, nty = ty + dy;
            const bool inside = ntx >= 0 && nty >= 0 && ntx < g.tilesX() && nty < g.tilesY();
            fn(dx, dy, sy, sx, inside ? g.tileIndex(ntx, nty) : -1);
        }
    }
}

// Offset of a region's first cell in neighbour (dx, dy)'s plane.
UG_SIM_KERNEL_HELPER int regionOffset(int dx, int dy, Span sy, Span sx)
{
    return (sy.lo - dy * kTileSize) * kTileSize + (sx.lo - dx * kTileSize);
}
} // namespace

UG_SIM_KERNEL_BODY void gatherSetImpl(const GatherSource* sources, int count, int tile)
{
    if (count < 0 || count > kMaxGatherSet)
        throw std::logic_error("gatherSet: " + std::to_string(count) + " windows, at most " +
                               std::to_string(kMaxGatherSet) + " in one set");
    // Per window: the tile's plane, and the planes of the neighbours to the right and below
    // (null where empty, outside the grid or not needed), whose halo cells come from memory too.
    const float* own[kMaxGatherSet];
    const float* right[kMaxGatherSet];
    const float* below[kMaxGatherSet];
    int halo[kMaxGatherSet];
    float* dst[kMaxGatherSet];
    std::ptrdiff_t stride[kMaxGatherSet];
    for (int k = 0; k < count; ++k) {
        const GatherSource& s = sources[k];
        const TiledGrid& g = *s.grid;
        const int tx = tile % g.tilesX(), ty = tile / g.tilesX();
        auto planeOrNull = [&](bool exists, int t) {
            return exists && !g.isEmpty(t, s.channel) ? g.plane(t, s.channel) : nullptr;
        };
        halo[k] = s.win->halo;
        own[k] = planeOrNull(true, tile);
        right[k] = planeOrNull(halo[k] > 0 && tx + 1 < g.tilesX(), tile + 1);
        below[k] = planeOrNull(halo[k] > 0 && ty + 1 < g.tilesY(), tile + g.tilesX());
        dst[k] = s.win->row(0);
        stride[k] = s.win->stride;
    }
    // Asks for row y of the set's stream: the tile's row y and the first line of the right
    // neighbour's (its halo columns, up to 16), and past the tile's last row the rows of the
    // neighbour below that the halo takes (the first kPrefetchRows of them).
    auto prefetchRow = [&](int k, int y) {
        constexpr int kLineFloats = 64 / int(sizeof(float));
        if (y < kTileSize) {
            if (own[k])
                for (int c = 0; c < kTileSize; c += kLineFloats)
                    __builtin_prefetch(own[k] + y * kTileSize + c, 0, 3);
            if (right[k])
                __builtin_prefetch(right[k] + y * kTileSize, 0, 3);
        } else if (below[k] && y - kTileSize < halo[k]) {
            for (int c = 0; c < kTileSize; c += kLineFloats)
                __builtin_prefetch(below[k] + (y - kTileSize) * kTileSize + c, 0, 3);
        }
    };
    // The tile's own rows, row by row over the windows, each kPrefetchRows rows behind its
    // prefetch; then the halos (copying them first measured the same without the prefetch).
    constexpr int kPrefetchRows = 8;
    for (int y = 0; y < kPrefetchRows; ++y)
        for (int k = 0; k < count; ++k)
            prefetchRow(k, y);
    for (int y = 0; y < kTileSize; ++y)
        for (int k = 0; k < count; ++k) {
            prefetchRow(k, y + kPrefetchRows);
            float* __restrict d = dst[k] + std::ptrdiff_t(y) * stride[k];
            if (const float* __restrict r = own[k]) {
                r += std::ptrdiff_t(y) * kTileSize;
                for (int x = 0; x < kTileSize; ++x)
                    d[x] = r[x];
            } else {
                for (int x = 0; x < kTileSize; ++x)
                    d[x] = 0.0f;
            }
        }
    for (int k = 0; k < count; ++k) {
        const GatherSource& s = sources[k];
        const TiledGrid& g = *s.grid;
        forEachRegion(g, tile, s.win->halo, [&](int dx, int dy, Span sy, Span sx, int nt) {
            if (dx == 0 && dy == 0)
                return;
            const float* from = (nt < 0 || g.isEmpty(nt, s.channel))
                                    ? nullptr
                                    : g.plane(nt, s.channel) + regionOffset(dx, dy, sy, sx);
            copyRows(s.win->row(sy.lo) + sx.lo, s.win->stride, from, sy.hi - sy.lo, sx.hi - sx.lo);
        });
    }
}

UG_SIM_KERNEL(void, gatherSet, (const GatherSource* sources, int count, int tile), gatherSetImpl,
              (sources, count, tile))

UG_SIM_KERNEL_BODY void gatherImpl(Window& win, const TiledGrid& g, int channel, int tile)
{
    const GatherSource s{&win, &g, channel};
    gatherSetImpl(&s, 1, tile);
}

UG_SIM_KERNEL(void, gather, (Window & win, const TiledGrid& g, int channel, int tile), gatherImpl,
              (win, g, channel, tile))

UG_SIM_KERNEL_BODY void gatherBytesImpl(ByteWindow& win, const TiledGrid& g, const std::uint8_t* store,
                                        const std::uint8_t* stepped, int tile)
{
    forEachRegion(g, tile, win.halo, [&](int dx, int dy, Span sy, Span sx, int nt) {
        const std::uint8_t* src = (nt >= 0 && stepped[nt])
                                      ? store + std::size_t(nt) * kTileCells + regionOffset(dx, dy, sy, sx)
                                      : nullptr;
        const int n = sx.hi - sx.lo;
        for (int y = 0; y < sy.hi - sy.lo; ++y) {
            std::uint8_t* __restrict d = win.base + std::ptrdiff_t(sy.lo + y) * win.stride + sx.lo;
            if (src) {
                const std::uint8_t* __restrict r = src + std::ptrdiff_t(y) * kTileSize;
                for (int x = 0; x < n; ++x)
                    d[x] = r[x];
            } else {
                for (int x = 0; x < n; ++x)
                    d[x] = 0;
            }
        }
    });
}

UG_SIM_KERNEL(void, gatherBytes,
              (ByteWindow & win, const TiledGrid& g, const std::uint8_t* store, const std::uint8_t* stepped,
               int tile),
              gatherBytesImpl, (win, g, store, stepped, tile))

UG_SIM_KERNEL_BODY bool planeIsZeroImpl(const float* __restrict p)
{
    constexpr int kBlock = 256;
    for (int b = 0; b < kTileCells; b += kBlock) {
        std::uint32_t acc = 0;
        for (int i = 0; i < kBlock; ++i) {
            std::uint32_t bits;
            std::memcpy(&bits, p + b + i, sizeof bits);
            acc |= bits & 0x7fffffffu;
        }
        if (acc != 0)
            return false;
    }
    return true;
}

UG_SIM_KERNEL(bool, planeIsZero, (const float* plane), planeIsZeroImpl, (plane))

UG_SIM_KERNEL_BODY void gatherOpenImpl(Window& win, const TiledGrid& g, int tile, const std::uint8_t* stepped,
                                       const TiledGrid* mask)
{
    forEachRegion(g, tile, win.halo, [&](int dx, int dy, Span sy, Span sx, int nt) {
        if (nt < 0 || !stepped[nt]) {
            fillRows(win, sy.lo, sy.hi, sx.lo, sx.hi, 0.0f);
            return;
        }
        const int nw = g.tileWidth(nt), nh = g.tileHeight(nt);
        const float* m = (mask && !mask->isEmpty(nt, 0)) ? mask->plane(nt, 0) : nullptr;
        if (!m && nw == kTileSize && nh == kTileSize) {
            // A whole, unmasked tile: every cell is open.
            fillRows(win, sy.lo, sy.hi, sx.lo, sx.hi, 1.0f);
            return;
        }
        for (int y = sy.lo; y < sy.hi; ++y) {
            const int ly = y - dy * kTileSize;
            float* dst = win.row(y);
            for (int x = sx.lo; x < sx.hi; ++x) {
                const int lx = x - dx * kTileSize;
                const bool in = lx < nw && ly < nh;
                const bool blocked = m && m[ly * kTileSize + lx] >= 0.5f;
                dst[x] = (in && !blocked) ? 1.0f : 0.0f;
            }
        }
    });
}

UG_SIM_KERNEL(void, gatherOpen,
              (Window & win, const TiledGrid& g, int tile, const std::uint8_t* stepped,
               const TiledGrid* mask),
              gatherOpenImpl, (win, g, tile, stepped, mask))

} // namespace ug::sim::ops

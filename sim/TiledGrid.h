#pragma once
// A 2-D grid of float channels stored as square tiles whose channel planes are shared
// copy-on-write.
//
// Copying a TiledGrid copies plane pointers, not cells: a frame made from its predecessor
// costs O(tiles) and only the planes that are later written get their own memory. A plane
// that was never written is empty (null) and reads as zero, so an unused pigment slot or a
// dry region costs nothing. Local cell (x, y) of a tile is at plane[y * kTileSize + x].
// Cells of an edge tile that fall outside the grid are padding and stay zero.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ug::sim {

inline constexpr int kTileSize = 64;
inline constexpr int kTileCells = kTileSize * kTileSize;
// Most cells along either side of a grid (tile counts and cell indices then fit an int).
inline constexpr int kMaxGridSide = 65536;
inline constexpr std::size_t kPlaneBytes = kTileCells * sizeof(float);

// One channel of one tile. Immutable once shared; it memoises its content key so that
// persistence hashes each distinct plane once, however many frames share it.
class Plane
{
public:
    Plane() { m_data.fill(0.0f); }
    Plane(const Plane& other) : m_data(other.m_data) {}
    Plane& operator=(const Plane&) = delete;

    const float* data() const { return m_data.data(); }
    float* data() { return m_data.data(); }
    bool isZero() const;

    using Key = std::array<std::uint8_t, 32>;
    bool cachedKey(Key& out) const;
    void setCachedKey(const Key& key) const;
    void invalidateKey() { m_hasKey.store(false, std::memory_order_release); }

private:
    std::array<float, kTileCells> m_data;
    mutable Key m_key{};
    mutable std::atomic<bool> m_hasKey{false};
};

using PlanePtr = std::shared_ptr<const Plane>;

class TiledGrid
{
public:
    TiledGrid() = default;
    // Throws std::invalid_argument for a non-positive size or channel count.
    TiledGrid(int width, int height, int channels);

    int width() const { return m_width; }
    int height() const { return m_height; }
    int channels() const { return m_channels; }
    int tilesX() const { return m_tilesX; }
    int tilesY() const { return m_tilesY; }
    int tileCount() const { return m_tilesX * m_tilesY; }
    bool isNull() const { return m_channels == 0; }
    int tileIndex(int tx, int ty) const { return ty * m_tilesX + tx; }
    // Cells of tile `tile` that lie inside the grid.
    int tileWidth(int tile) const;
    int tileHeight(int tile) const;

    // Read access: an empty plane reads as a shared block of zeros.
    const float* plane(int tile, int channel) const;
    bool isEmpty(int tile, int channel) const { return !slot(tile, channel); }
    bool isTileEmpty(int tile) const;
    const PlanePtr& planePtr(int tile, int channel) const { return slot(tile, channel); }
    // Writable plane: allocates a zero plane or detaches a shared one first.
    float* mutablePlane(int tile, int channel);
    void setPlane(int tile, int channel, PlanePtr plane);
    void clearPlane(int tile, int channel) { slotRef(tile, channel).reset(); }
    // Drops planes that hold only zeros, so they cost nothing.
    void compact();

    float at(int channel, int x, int y) const;
    void set(int channel, int x, int y, float value);
    void fill(int channel, float value);
    // Sum of one channel over the grid, in double.
    double sum(int channel) const;

    // Copies one channel into / out of a dense row-major width*height buffer.
    void readChannel(int channel, float* dense) const;
    void writeChannel(int channel, const float* dense);

    bool sharesPlane(const TiledGrid& other, int tile, int channel) const;
    int nonEmptyPlanes() const;
    // Bytes held by planes that this grid does not share with `other` (null: all planes).
    std::size_t uniqueBytes(const TiledGrid* other = nullptr) const;
    // Same size, channels and cell values, bit for bit (empty planes equal zero planes).
    bool operator==(const TiledGrid& other) const;

private:
    const PlanePtr& slot(int tile, int channel) const
    {
        return m_planes[std::size_t(tile) * std::size_t(m_channels) + std::size_t(channel)];
    }
    PlanePtr& slotRef(int tile, int channel)
    {
        return m_planes[std::size_t(tile) * std::size_t(m_channels) + std::size_t(channel)];
    }

    int m_width = 0;
    int m_height = 0;
    int m_channels = 0;
    int m_tilesX = 0;
    int m_tilesY = 0;
    std::vector<PlanePtr> m_planes; // tile-major: [tile * channels + channel]
};

} // namespace ug::sim

#include "TiledGrid.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ug::sim {

namespace {
const Plane& zeroPlane()
{
    static const Plane zero;
    return zero;
}
bool allZero(const float* p, int n)
{
    for (int i = 0; i < n; ++i)
        if (p[i] != 0.0f)
            return false;
    return true;
}
} // namespace

bool Plane::isZero() const
{
    return allZero(m_data.data(), kTileCells);
}

bool Plane::cachedKey(Key& out) const
{
    if (!m_hasKey.load(std::memory_order_acquire))
        return false;
    out = m_key;
    return true;
}

void Plane::setCachedKey(const Key& key) const
{
    // Racing writers compute the same key from the same immutable content.
    if (m_hasKey.load(std::memory_order_acquire))
        return;
    m_key = key;
    m_hasKey.store(true, std::memory_order_release);
}

TiledGrid::TiledGrid(int width, int height, int channels)
    : m_width(width), m_height(height), m_channels(channels)
{
    if (width <= 0 || height <= 0 || width > kMaxGridSide || height > kMaxGridSide)
        throw std::invalid_argument("grid size must be 1.." + std::to_string(kMaxGridSide) +
                                    " cells a side, got " + std::to_string(width) + "x" +
                                    std::to_string(height));
    if (channels <= 0)
        throw std::invalid_argument("grid channel count must be positive, got " + std::to_string(channels));
    m_tilesX = (width + kTileSize - 1) / kTileSize;
    m_tilesY = (height + kTileSize - 1) / kTileSize;
    m_planes.resize(std::size_t(m_tilesX) * std::size_t(m_tilesY) * std::size_t(channels));
}

int TiledGrid::tileWidth(int tile) const
{
    return std::min(kTileSize, m_width - (tile % m_tilesX) * kTileSize);
}

int TiledGrid::tileHeight(int tile) const
{
    return std::min(kTileSize, m_height - (tile / m_tilesX) * kTileSize);
}

const float* TiledGrid::plane(int tile, int channel) const
{
    const PlanePtr& p = slot(tile, channel);
    return p ? p->data() : zeroPlane().data();
}

bool TiledGrid::isTileEmpty(int tile) const
{
    for (int c = 0; c < m_channels; ++c)
        if (slot(tile, c))
            return false;
    return true;
}

float* TiledGrid::mutablePlane(int tile, int channel)
{
    PlanePtr& p = slotRef(tile, channel);
    if (!p)
        p = std::make_shared<Plane>();
    else if (p.use_count() > 1)
        p = std::make_shared<Plane>(*p);
    // Sole owner now: casting away const is how copy-on-write hands out the writable
    // plane. Its memoised content key goes stale with the write.
    auto* plane = const_cast<Plane*>(p.get());
    plane->invalidateKey();
    return plane->data();
}

void TiledGrid::setPlane(int tile, int channel, PlanePtr plane)
{
    slotRef(tile, channel) = std::move(plane);
}

void TiledGrid::compact()
{
    for (auto& p : m_planes)
        if (p && p->isZero())
            p.reset();
}

float TiledGrid::at(int channel, int x, int y) const
{
    const PlanePtr& p = slot(tileIndex(x / kTileSize, y / kTileSize), channel);
    return p ? p->data()[(y % kTileSize) * kTileSize + (x % kTileSize)] : 0.0f;
}

void TiledGrid::set(int channel, int x, int y, float value)
{
    const int tile = tileIndex(x / kTileSize, y / kTileSize);
    if (value == 0.0f && !slot(tile, channel))
        return;
    mutablePlane(tile, channel)[(y % kTileSize) * kTileSize + (x % kTileSize)] = value;
}

void TiledGrid::fill(int channel, float value)
{
    for (int tile = 0; tile < tileCount(); ++tile) {
        if (value == 0.0f) {
            clearPlane(tile, channel);
            continue;
        }
        float* p = mutablePlane(tile, channel);
        const int w = tileWidth(tile), h = tileHeight(tile);
        for (int y = 0; y < h; ++y)
            std::fill(p + y * kTileSize, p + y * kTileSize + w, value);
    }
}

double TiledGrid::sum(int channel) const
{
    double total = 0.0;
    for (int tile = 0; tile < tileCount(); ++tile) {
        const PlanePtr& p = slot(tile, channel);
        if (!p)
            continue;
        const float* d = p->data();
        double s = 0.0;
        for (int i = 0; i < kTileCells; ++i)
            s += double(d[i]);
        total += s;
    }
    return total;
}

void TiledGrid::readChannel(int channel, float* dense) const
{
    for (int tile = 0; tile < tileCount(); ++tile) {
        const int x0 = (tile % m_tilesX) * kTileSize, y0 = (tile / m_tilesX) * kTileSize;
        const int w = tileWidth(tile), h = tileHeight(tile);
        const float* src = plane(tile, channel);
        for (int y = 0; y < h; ++y)
            std::memcpy(dense + std::size_t(y0 + y) * std::size_t(m_width) + std::size_t(x0), src + y * kTileSize,
                        std::size_t(w) * sizeof(float));
    }
}

void TiledGrid::writeChannel(int channel, const float* dense)
{
    for (int tile = 0; tile < tileCount(); ++tile) {
        const int x0 = (tile % m_tilesX) * kTileSize, y0 = (tile / m_tilesX) * kTileSize;
        const int w = tileWidth(tile), h = tileHeight(tile);
        bool zero = true;
        for (int y = 0; y < h && zero; ++y)
            zero = allZero(dense + std::size_t(y0 + y) * std::size_t(m_width) + std::size_t(x0), w);
        if (zero) {
            clearPlane(tile, channel);
            continue;
        }
        float* dst = mutablePlane(tile, channel);
        for (int y = 0; y < h; ++y)
            std::memcpy(dst + y * kTileSize, dense + std::size_t(y0 + y) * std::size_t(m_width) + std::size_t(x0),
                        std::size_t(w) * sizeof(float));
    }
}

bool TiledGrid::sharesPlane(const TiledGrid& other, int tile, int channel) const
{
    if (other.m_planes.size() != m_planes.size() || other.m_channels != m_channels)
        return false;
    return slot(tile, channel) == other.slot(tile, channel);
}

int TiledGrid::nonEmptyPlanes() const
{
    return int(std::count_if(m_planes.begin(), m_planes.end(), [](const PlanePtr& p) { return bool(p); }));
}

std::size_t TiledGrid::uniqueBytes(const TiledGrid* other) const
{
    const bool comparable = other && other->m_planes.size() == m_planes.size();
    std::size_t bytes = 0;
    for (std::size_t i = 0; i < m_planes.size(); ++i) {
        if (!m_planes[i])
            continue;
        if (comparable && other->m_planes[i] == m_planes[i])
            continue;
        bytes += kPlaneBytes;
    }
    return bytes;
}

bool TiledGrid::operator==(const TiledGrid& other) const
{
    if (m_width != other.m_width || m_height != other.m_height || m_channels != other.m_channels)
        return false;
    for (std::size_t i = 0; i < m_planes.size(); ++i) {
        const PlanePtr& a = m_planes[i];
        const PlanePtr& b = other.m_planes[i];
        if (a == b)
            continue;
        const float* pa = a ? a->data() : zeroPlane().data();
        const float* pb = b ? b->data() : zeroPlane().data();
        if (std::memcmp(pa, pb, kPlaneBytes) != 0)
            return false;
    }
    return true;
}

} // namespace ug::sim

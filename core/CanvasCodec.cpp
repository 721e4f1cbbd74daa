#include "CanvasCodec.h"

#include <QCoreApplication>

#include <zstd.h>

#include <cstring>

namespace ug::core {

namespace {

QString tr(const char* s)
{
    return QCoreApplication::translate("ug::core::CanvasCodec", s);
}

constexpr char kMagic[4] = {'U', 'G', 'C', '1'};
constexpr int kHeaderInts = 5; // width, height, channels, pigment slots (-1: bare grid), tile count
constexpr std::int64_t kMaxRawBytes = std::int64_t(2) << 30;

QByteArray encodeRaw(const sim::TiledGrid& g, int slots)
{
    const int tiles = g.tileCount(), channels = g.channels();
    const std::size_t planes = std::size_t(tiles) * std::size_t(channels);
    std::size_t present = 0;
    for (int t = 0; t < tiles; ++t)
        for (int c = 0; c < channels; ++c)
            present += g.isEmpty(t, c) ? 0 : 1;
    QByteArray raw;
    raw.resize(qsizetype(sizeof kMagic + kHeaderInts * sizeof(std::int32_t) + planes + present * sim::kPlaneBytes));
    char* p = raw.data();
    std::memcpy(p, kMagic, sizeof kMagic);
    p += sizeof kMagic;
    const std::int32_t head[kHeaderInts] = {g.width(), g.height(), channels, slots, tiles};
    std::memcpy(p, head, sizeof head);
    p += sizeof head;
    char* bitmap = p;
    p += planes;
    for (int t = 0; t < tiles; ++t)
        for (int c = 0; c < channels; ++c) {
            const bool has = !g.isEmpty(t, c);
            *bitmap++ = has ? 1 : 0;
            if (has) {
                std::memcpy(p, g.plane(t, c), sim::kPlaneBytes);
                p += sim::kPlaneBytes;
            }
        }
    return raw;
}

QByteArray compress(const QByteArray& raw)
{
    QByteArray out;
    const std::size_t bound = ZSTD_compressBound(std::size_t(raw.size()));
    out.resize(qsizetype(bound));
    const std::size_t n = ZSTD_compress(out.data(), bound, raw.constData(), std::size_t(raw.size()), 3);
    if (ZSTD_isError(n))
        throw std::runtime_error(std::string("cannot compress canvas data: ") + ZSTD_getErrorName(n));
    out.resize(qsizetype(n));
    return out;
}

// The header of the data, decompressed alone (a few bytes, whatever the frame declares).
bool peekHeader(const QByteArray& bytes, std::int32_t (&head)[kHeaderInts], bool& magicOk)
{
    char buf[sizeof kMagic + sizeof head];
    ZSTD_DStream* ds = ZSTD_createDStream();
    if (!ds)
        return false;
    ZSTD_initDStream(ds);
    ZSTD_inBuffer in{bytes.constData(), std::size_t(bytes.size()), 0};
    ZSTD_outBuffer out{buf, sizeof buf, 0};
    while (out.pos < out.size && in.pos < in.size) {
        const std::size_t r = ZSTD_decompressStream(ds, &out, &in);
        if (ZSTD_isError(r) || r == 0)
            break;
    }
    ZSTD_freeDStream(ds);
    if (out.pos < out.size)
        return false;
    magicOk = std::memcmp(buf, kMagic, sizeof kMagic) == 0;
    std::memcpy(head, buf + sizeof kMagic, sizeof head);
    return true;
}

// The grid and the slot count (-1 for a bare grid) from `bytes`.
bool decodeRaw(const QByteArray& bytes, sim::TiledGrid& out, int& slots, QString* error, int wantW, int wantH)
{
    auto fail = [&](const QString& why) {
        if (error)
            *error = why;
        return false;
    };
    const unsigned long long size = ZSTD_getFrameContentSize(bytes.constData(), std::size_t(bytes.size()));
    if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN)
        return fail(tr("the canvas data is not a zstd frame"));
    if (size > std::uint64_t(kMaxRawBytes) || size < sizeof kMagic + kHeaderInts * sizeof(std::int32_t))
        return fail(tr("the canvas data declares %1 bytes").arg(size));
    {
        // Before allocating: the size it says it is, against the size it must be.
        std::int32_t head[kHeaderInts];
        bool magicOk = false;
        if (!peekHeader(bytes, head, magicOk))
            return fail(tr("the canvas data is damaged (its header cannot be read)"));
        if (!magicOk)
            return fail(tr("the canvas data has an unknown format"));
        const auto [w, h, channels, slotCount, tiles] = head;
        if (wantW > 0 && (w != wantW || h != wantH))
            return fail(tr("the canvas data is %1x%2 cells; the canvas is %3x%4").arg(w).arg(h).arg(wantW).arg(wantH));
        if (w < 1 || h < 1 || w > 65536 || h > 65536 || channels < 1 || channels > 1024 || tiles < 1)
            return fail(tr("the canvas data has a size of %1x%2 cells and %3 channels").arg(w).arg(h).arg(channels));
        const std::uint64_t tilesNeeded = std::uint64_t((w + sim::kTileSize - 1) / sim::kTileSize) *
                                          std::uint64_t((h + sim::kTileSize - 1) / sim::kTileSize);
        const std::uint64_t planes = tilesNeeded * std::uint64_t(channels);
        const std::uint64_t most = sizeof kMagic + kHeaderInts * sizeof(std::int32_t) + planes * (1 + sim::kPlaneBytes);
        if (std::uint64_t(tiles) != tilesNeeded || size > most || size < planes)
            return fail(tr("the canvas data declares %1 bytes for %2x%3 cells with %4 channels").arg(size).arg(w).arg(h).arg(channels));
    }
    QByteArray raw;
    raw.resize(qsizetype(size));
    const std::size_t n = ZSTD_decompress(raw.data(), std::size_t(size), bytes.constData(), std::size_t(bytes.size()));
    if (ZSTD_isError(n) || n != size)
        return fail(tr("the canvas data is damaged (%1)").arg(QString::fromUtf8(ZSTD_isError(n) ? ZSTD_getErrorName(n) : "short")));
    const char* p = raw.constData();
    const char* end = p + raw.size();
    if (std::memcmp(p, kMagic, sizeof kMagic) != 0)
        return fail(tr("the canvas data has an unknown format"));
    p += sizeof kMagic;
    std::int32_t head[kHeaderInts];
    std::memcpy(head, p, sizeof head);
    p += sizeof head;
    const auto [w, h, channels, slotCount, tiles] = head;
    if (w < 1 || h < 1 || w > 65536 || h > 65536)
        return fail(tr("the canvas data has a size of %1x%2 cells").arg(w).arg(h));
    if (channels < 1 || channels > 1024)
        return fail(tr("the canvas data has %1 channels").arg(channels));
    if (slotCount >= 0 && (slotCount > sim::kMaxPigmentSlots || sim::CanvasState::channelCountFor(slotCount) != channels))
        return fail(tr("the canvas data has %1 pigment slots and %2 channels").arg(slotCount).arg(channels));
    sim::TiledGrid g(w, h, channels);
    if (g.tileCount() != tiles)
        return fail(tr("the canvas data has %1 tiles where %2x%3 cells need %4").arg(tiles).arg(w).arg(h).arg(g.tileCount()));
    const std::size_t planes = std::size_t(tiles) * std::size_t(channels);
    if (std::size_t(end - p) < planes)
        return fail(tr("the canvas data is truncated"));
    const char* bitmap = p;
    p += planes;
    for (int t = 0; t < tiles; ++t)
        for (int c = 0; c < channels; ++c) {
            if (!*bitmap++)
                continue;
            if (std::size_t(end - p) < sim::kPlaneBytes)
                return fail(tr("the canvas data is truncated"));
            auto plane = std::make_shared<sim::Plane>();
            std::memcpy(plane->data(), p, sim::kPlaneBytes);
            p += sim::kPlaneBytes;
            g.setPlane(t, c, std::move(plane));
        }
    if (p != end)
        return fail(tr("the canvas data has %1 bytes too many").arg(end - p));
    out = std::move(g);
    slots = slotCount;
    return true;
}

} // namespace

QByteArray CanvasCodec::encode(const sim::TiledGrid& grid)
{
    return compress(encodeRaw(grid, -1));
}

QByteArray CanvasCodec::encode(const sim::CanvasState& state)
{
    return compress(encodeRaw(state.grid(), state.pigmentSlots()));
}

bool CanvasCodec::decode(const QByteArray& bytes, sim::TiledGrid& out, QString* error, int width, int height)
{
    int slots = -1;
    sim::TiledGrid g;
    if (!decodeRaw(bytes, g, slots, error, width, height))
        return false;
    if (slots >= 0) {
        if (error)
            *error = tr("the data holds a canvas, not a mask");
        return false;
    }
    out = std::move(g);
    return true;
}

bool CanvasCodec::decode(const QByteArray& bytes, sim::CanvasState& out, QString* error, int width, int height)
{
    int slots = -1;
    sim::TiledGrid g;
    if (!decodeRaw(bytes, g, slots, error, width, height))
        return false;
    if (slots < 0) {
        if (error)
            *error = tr("the data holds a mask, not a canvas");
        return false;
    }
    sim::CanvasState s(g.width(), g.height(), slots);
    s.grid() = std::move(g);
    out = std::move(s);
    return true;
}

} // namespace ug::core

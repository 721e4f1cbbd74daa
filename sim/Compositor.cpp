#include "Compositor.h"

#include "HugePages.h"
#include "SimParams.h"
#include "ThreadPool.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ug::sim {

namespace {

// Four cells at a time in plain float arithmetic (GCC/Clang vector extensions; SSE2 on
// x86-64, NEON on ARM). Nothing here calls libm, so a cell's value is the same bits on every
// machine and does not depend on which lane or thread computed it.
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

inline F4 splat(float v)
{
    return F4{v, v, v, v};
}
inline F4 load4(const float* p)
{
    F4 v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline void store4(float* p, F4 v)
{
    std::memcpy(p, &v, sizeof v);
}
inline F4 select(I4 mask, F4 a, F4 b)
{
    return F4(((I4)a & mask) | ((I4)b & ~mask));
}
inline bool any(I4 mask)
{
    return (mask[0] | mask[1] | mask[2] | mask[3]) != 0;
}
inline F4 sqrt4(F4 v)
{
#if defined(__SSE2__)
    return F4(_mm_sqrt_ps(__m128(v)));
#else
    F4 r{};
    for (int i = 0; i < 4; ++i)
        r[i] = std::sqrt(v[i]);
    return r;
#endif
}

// e^z and e^z - 1 for z <= 0, both to about an ulp: Cody-Waite reduction z = n ln2 + r with
// |r| <= ln2/2, a Taylor polynomial for e^r - 1, then e = 2^n (1 + p) and e - 1 = (2^n - 1) + 2^n p,
// so neither loses precision for small or large |z|. Below -87 (e^z < 2^-125) e is 0, em -1.
// NaN stays NaN.
inline void expAndExpm1(F4 z, F4& e, F4& em)
{
    const I4 under = z < splat(-87.0f);
    const F4 zc = select(under, splat(-87.0f), z);
    const F4 magic = splat(12582912.0f); // 1.5 * 2^23: adding it rounds to an integer
    const F4 t = zc * splat(1.44269504088896341f) + magic;
    const F4 n = t - magic;
    const F4 r = (zc - n * splat(0.693359375f)) - n * splat(-2.12194440e-4f);
    F4 q = splat(1.0f / 40320.0f);
    q = q * r + splat(1.0f / 5040.0f);
    q = q * r + splat(1.0f / 720.0f);
    q = q * r + splat(1.0f / 120.0f);
    q = q * r + splat(1.0f / 24.0f);
    q = q * r + splat(1.0f / 6.0f);
    q = q * r + splat(0.5f);
    const F4 p = r + r * r * q;
    const I4 ni = (I4)t - (I4)magic; // n, in [-126, 0]
    const F4 scale = (F4)((ni + 127) << 23);
    e = select(under, splat(0.0f), scale + scale * p);
    em = select(under, splat(-1.0f), (scale - splat(1.0f)) + scale * p);
}

// x^p for x in [0, 1] and p > 0, to a few ulps: e^{p ln x}, ln x from the exponent and an
// atanh series of the mantissa (normalised to [sqrt(1/2), sqrt(2))). x below the smallest
// normal float gives 0.
inline F4 powUnit4(F4 x, float p)
{
    const F4 one = splat(1.0f);
    const I4 tiny = x < splat(1.17549435e-38f);
    const F4 xs = select(tiny, one, x);
    const I4 bits = (I4)xs;
    I4 k = ((bits >> 23) & 0xff) - 127;
    F4 m = (F4)((bits & 0x007fffff) | 0x3f800000); // [1, 2)
    const I4 high = m > splat(1.41421356f);
    m = select(high, m * splat(0.5f), m);
    k -= high; // high is -1 where set
    const F4 f = (m - one) / (m + one);
    const F4 s = f * f;
    F4 q = splat(1.0f / 9.0f);
    q = q * s + splat(1.0f / 7.0f);
    q = q * s + splat(1.0f / 5.0f);
    q = q * s + splat(1.0f / 3.0f);
    const F4 lnm = splat(2.0f) * f + splat(2.0f) * f * s * q;
    const F4 kf = __builtin_convertvector(k, F4);
    const F4 lnx = kf * splat(0.693359375f) + (kf * splat(-2.12194440e-4f) + lnm);
    F4 e, em;
    expAndExpm1(splat(p) * lnx, e, em);
    return select(tiny, splat(0.0f), e);
}

// Kubelka-Munk R and T of four cells of one channel: the float mirror of KubelkaMunk::layer
// (same formula, same special cases), with 1 - e^{-2y} taken as -(e^{-y} - 1)(e^{-y} + 1) and
// divisions by a shared denominator as one reciprocal: within a few float ulps of it.
inline void kmLayer4(F4 K, F4 S, F4 x, F4& R, F4& T)
{
    const F4 zero = splat(0.0f), one = splat(1.0f);
    const I4 valid = (x > zero) & (K + S > zero);
    const I4 scatters = S > zero;
    const I4 absorbs = K > zero;
    const F4 Ssafe = select(scatters, S, one);
    const F4 q = K / Ssafe;
    // K/S beyond 1e18 would overflow q * (2 + q) (NaN from inf * 0 further on): such a lane is a
    // pure absorber to float precision, R below 1e-36 and T = e^{-(K + S) x}.
    const I4 huge = scatters & (q > splat(1.0e18f));
    const F4 a = one + q;
    const F4 b = sqrt4(select(scatters & absorbs & ~huge, q * (splat(2.0f) + q), one));
    const F4 y = select(huge, (K + S) * x, select(scatters, b * S * x, K * x));
    F4 e, em;
    expAndExpm1(-y, e, em);
    const F4 oneMinus = -(em * (splat(2.0f) + em));
    const F4 inv = one / (a * oneMinus + b * (one + e * e));
    const F4 Rg = oneMinus * inv;
    const F4 Tg = splat(2.0f) * b * e * inv;
    // The limits (no scattering, no absorption) need no work unless a lane takes them.
    F4 Rk = zero, Tk = zero;
    if (any(valid & scatters & ~absorbs)) {
        const F4 sx = S * x;
        Tk = one / (one + sx);
        Rk = sx * Tk;
    }
    R = select(valid & scatters & ~huge, select(absorbs, Rg, Rk), zero);
    T = select(valid, select(scatters & ~huge, select(absorbs, Tg, Tk), e), one);
}

struct Filler
{
    float S = 0.0f, K = 0.0f;
};
Filler fillerOf(const CompositeLayer& l)
{
    const SimParams p = SimParams::forMedium(l.medium);
    return {l.fillerScattering.value_or(float(p.fillerScattering)),
            l.fillerAbsorption.value_or(float(p.fillerAbsorption))};
}

} // namespace

struct CompositeCache::Private
{
    bool valid = false;
    std::vector<double> params;   // every input but the planes: sizes, settings, layers, pigments
    std::vector<TiledGrid> grids; // the visible layers' grids, holding their planes
    TiledGrid paper;
    std::vector<float> pixels;    // the last result, laid out as the image
    std::atomic<int> reused{0};
};

CompositeCache::CompositeCache() : d(std::make_unique<Private>()) {}
CompositeCache::~CompositeCache() = default;

int CompositeCache::reusedTiles() const
{
    return d->reused.load();
}

void CompositeCache::clear()
{
    d->valid = false;
    d->grids.clear();
    d->paper = TiledGrid();
    d->reused = 0;
}

Compositor::Compositor(int threads) : m_pool(std::make_unique<ThreadPool>(threads)) {}
Compositor::~Compositor() = default;

KmLayer Compositor::cellLayer(const CompositeLayer& layer, int x, int y)
{
    const CanvasState& s = *layer.state;
    const Filler f = fillerOf(layer);
    std::vector<const Pigment*> pig;
    std::vector<double> th;
    for (int k = 0; k < s.pigmentSlots(); ++k) {
        pig.push_back(&layer.pigments[std::size_t(k)]);
        th.push_back(double(s.grid().at(CanvasState::suspendedChannel(k), x, y)) +
                     double(s.grid().at(CanvasState::depositedChannel(k), x, y)));
    }
    KubelkaMunk::Mix m = KubelkaMunk::mix(pig.data(), th.data(), int(pig.size()));
    if (m.thickness > 0.0)
        for (int c = 0; c < 3; ++c) {
            m.K[std::size_t(c)] += f.K;
            m.S[std::size_t(c)] += f.S;
        }
    return KubelkaMunk::layerOfMix(m);
}

Image Compositor::composite(const std::vector<CompositeLayer>& layers, const Paper& paper,
                            const CompositeSettings& st) const
{
    Image img;
    composite(layers, paper, st, img);
    return img;
}

void Compositor::composite(const std::vector<CompositeLayer>& layers, const Paper& paper, const CompositeSettings& st,
                           Image& img) const
{
    compositeImpl(layers, paper, st, img, nullptr);
}

void Compositor::composite(const std::vector<CompositeLayer>& layers, const Paper& paper, const CompositeSettings& st,
                           Image& img, CompositeCache& cache) const
{
    compositeImpl(layers, paper, st, img, cache.d.get());
}

void Compositor::compositeImpl(const std::vector<CompositeLayer>& layers, const Paper& paper,
                               const CompositeSettings& st, Image& img, CompositeCache::Private* cache) const
{
    const CanvasGeometry& geo = paper.geometry();
    const int W = geo.width, H = geo.height;
    for (std::size_t i = 0; i < layers.size(); ++i) {
        const CompositeLayer& l = layers[i];
        if (!l.state || l.state->width() != W || l.state->height() != H)
            throw std::invalid_argument("composite layer " + std::to_string(i) + " size differs from the paper's");
        if (int(l.pigments.size()) < l.state->pigmentSlots())
            throw std::invalid_argument("composite layer " + std::to_string(i) + " has " +
                                        std::to_string(l.state->pigmentSlots()) + " slots but " +
                                        std::to_string(l.pigments.size()) + " pigments");
        if (!std::isfinite(l.opacity) || l.opacity < 0.0f || l.opacity > 1.0f)
            throw std::invalid_argument("composite layer " + std::to_string(i) + " opacity must be in [0, 1]");
    }
    img.width = W;
    img.height = H;
    img.channels = st.withAlpha ? 4 : 3;
    // Every pixel is written below, so the buffer needs no clearing first.
    resizeLarge(img.pixels, std::size_t(W) * std::size_t(H) * std::size_t(img.channels));

    std::vector<const CompositeLayer*> vis;
    for (const CompositeLayer& l : layers)
        if (l.visible && l.opacity > 0.0f)
            vis.push_back(&l);
    std::vector<Filler> fill;
    for (const CompositeLayer* l : vis)
        fill.push_back(fillerOf(*l));

    const bool glass = paper.isGlass();
    const float white = float(paper.whiteness());
    double L[3] = {st.lightDir[0], st.lightDir[1], st.lightDir[2]};
    const double ln = std::sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
    for (double& c : L)
        c /= ln > 0.0 ? ln : 1.0;
    double Hv[3] = {L[0], L[1], L[2] + 1.0};
    const double hn = std::sqrt(Hv[0] * Hv[0] + Hv[1] * Hv[1] + Hv[2] * Hv[2]);
    for (double& c : Hv)
        c /= hn;
    const float amb = float(st.ambient);
    const float flatShade = amb + (1.0f - amb) * float(std::max(0.0, L[2]));
    const float dxMm = float(geo.cellSizeMm());
    const float backlight = float(st.backlight), frontLight = float(st.frontLight);
    const float bump = float(st.bump), specular = float(st.specular), shininess = float(st.shininess);
    const int volCh = int(Channel::PaintVolume), dryCh = int(Channel::DryVolume), wetCh = int(Channel::Wetness);

    const TiledGrid& pg = paper.grid();
    const int tilesX = pg.tilesX();
    const std::size_t nc = std::size_t(img.channels);

    // The cache serves only if everything but the planes is as it was.
    bool cached = false;
    if (cache) {
        std::vector<double> params = {double(W), double(H), double(nc), double(glass), double(white),
                                      double(dxMm), double(st.withAlpha), st.backlight, st.frontLight,
                                      st.lightDir[0], st.lightDir[1], st.lightDir[2], st.ambient, st.specular,
                                      st.shininess, st.bump, double(st.impastoLighting), double(vis.size())};
        for (std::size_t li = 0; li < vis.size(); ++li) {
            const CompositeLayer& l = *vis[li];
            params.insert(params.end(), {double(l.opacity), double(fill[li].K), double(fill[li].S),
                                         double(l.state->grid().channels()), double(l.state->pigmentSlots())});
            for (int k = 0; k < l.state->pigmentSlots(); ++k)
                for (int c = 0; c < 3; ++c)
                    params.insert(params.end(), {double(l.pigments[std::size_t(k)].K[std::size_t(c)]),
                                                 double(l.pigments[std::size_t(k)].S[std::size_t(c)])});
        }
        // Bit for bit, so that NaN settings compare equal to themselves.
        cached = cache->valid && cache->params.size() == params.size() &&
                 std::memcmp(cache->params.data(), params.data(), params.size() * sizeof(double)) == 0 &&
                 cache->pixels.size() == img.pixels.size();
        cache->valid = false; // until this composite is done
        cache->params = std::move(params);
        resizeLarge(cache->pixels, img.pixels.size());
        cache->reused = 0;
    }
    // Whether a tile's inputs are the planes of last time: its own planes of every channel
    // read, and the paint height of its neighbours, which the lighting reads at its border.
    auto unchanged = [&](int tile) {
        const TiledGrid& ppg = cache->paper;
        if (pg.planePtr(tile, Paper::Height).get() != ppg.planePtr(tile, Paper::Height).get())
            return false;
        const int tx = tile % tilesX, ty = tile / tilesX;
        for (std::size_t li = 0; li < vis.size(); ++li) {
            const TiledGrid& g = vis[li]->state->grid();
            const TiledGrid& h = cache->grids[li];
            auto same = [&](int t, int ch) { return g.planePtr(t, ch).get() == h.planePtr(t, ch).get(); };
            for (int k = 0; k < vis[li]->state->pigmentSlots(); ++k)
                if (!same(tile, CanvasState::suspendedChannel(k)) || !same(tile, CanvasState::depositedChannel(k)))
                    return false;
            if (!same(tile, volCh) || !same(tile, dryCh) || !same(tile, wetCh))
                return false;
            if (st.impastoLighting)
                for (int ny = std::max(0, ty - 1); ny <= std::min(pg.tilesY() - 1, ty + 1); ++ny)
                    for (int nx = std::max(0, tx - 1); nx <= std::min(tilesX - 1, tx + 1); ++nx) {
                        const int n = pg.tileIndex(nx, ny);
                        if (!same(n, volCh) || !same(n, dryCh))
                            return false;
                    }
        }
        return true;
    };
    // Copies a tile's rows between the image and the cache.
    auto copyTile = [&](int tile, const float* from, float* to) {
        const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
        const int tw = std::min(kTileSize, W - x0), th = std::min(kTileSize, H - y0);
        for (int ly = 0; ly < th; ++ly) {
            const std::size_t at = (std::size_t(y0 + ly) * std::size_t(W) + std::size_t(x0)) * nc;
            std::memcpy(to + at, from + at, std::size_t(tw) * nc * sizeof(float));
        }
    };

    // One 64x64 tile per work item: the layers' planes are read where they lie and empty
    // planes and tiles are skipped. Each cell's arithmetic is the same whichever tile or
    // thread computes it, so the image does not depend on the thread count.
    constexpr int kPatch = kTileSize + 2; // paint height with a one-cell border
    m_pool->parallelFor(pg.tileCount(), [&](int tile) {
        if (cached && unchanged(tile)) {
            copyTile(tile, cache->pixels.data(), img.pixels.data());
            cache->reused.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        thread_local std::vector<float> scratch;
        scratch.resize(std::size_t(kTileCells) * 11 + std::size_t(kPatch) * kPatch);
        float* R = scratch.data();             // [c * kTileCells + i]: reflectance with the substrate
        float* T = R + 3 * kTileCells;         // transmission of the stack
        float* Rs = T + 3 * kTileCells;        // reflectance of the stack alone (alpha output)
        float* shade = Rs + 3 * kTileCells;
        float* spec = shade + kTileCells;
        float* hp = spec + kTileCells;         // [(ly + 1) * kPatch + lx + 1]

        const int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
        const int tw = std::min(kTileSize, W - x0), th = std::min(kTileSize, H - y0);
        const float* paperH = pg.plane(tile, Paper::Height);
        {
            const F4 zero = splat(0.0f), one = splat(1.0f), wv = splat(white);
            for (int i = 0; i < th * kTileSize; i += 4) { // padding too: it is read four cells at a time
                const F4 rb = glass ? zero : wv * (splat(0.9f) + splat(0.1f) * load4(paperH + i));
                for (int c = 0; c < 3; ++c) {
                    store4(R + c * kTileCells + i, rb);
                    store4(T + c * kTileCells + i, one);
                    store4(Rs + c * kTileCells + i, zero);
                }
                store4(shade + i, one);
                store4(spec + i, zero);
            }
        }

        for (std::size_t li = 0; li < vis.size(); ++li) {
            const CompositeLayer& l = *vis[li];
            const TiledGrid& g = l.state->grid();
            const int slots = l.state->pigmentSlots();
            const float op = l.opacity;
            const float* gp[kMaxPigmentSlots];
            const float* dp[kMaxPigmentSlots];
            const Pigment* pig[kMaxPigmentSlots];
            int used = 0;
            for (int k = 0; k < slots; ++k) {
                const bool eg = g.isEmpty(tile, CanvasState::suspendedChannel(k));
                const bool ed = g.isEmpty(tile, CanvasState::depositedChannel(k));
                if (eg && ed)
                    continue;
                gp[used] = g.plane(tile, CanvasState::suspendedChannel(k));
                dp[used] = g.plane(tile, CanvasState::depositedChannel(k));
                pig[used++] = &l.pigments[std::size_t(k)];
            }
            const bool lit = st.impastoLighting && (!g.isEmpty(tile, volCh) || !g.isEmpty(tile, dryCh));

            if (used > 0) {
                const Filler f = fill[li];
                const F4 zero = splat(0.0f), one = splat(1.0f), opv = splat(op);
                const F4 fK = splat(f.K), fS = splat(f.S);
                for (int ly = 0; ly < th; ++ly)
                    for (int lx = 0; lx < tw; lx += 4) { // padding cells hold no paint
                        const int i = ly * kTileSize + lx;
                        F4 X = zero, K[3] = {zero, zero, zero}, S[3] = {zero, zero, zero};
                        for (int u = 0; u < used; ++u) {
                            const F4 xk = load4(gp[u] + i) + load4(dp[u] + i);
                            const F4 xm = select(xk > zero, xk, zero);
                            X += xm;
                            for (int c = 0; c < 3; ++c) {
                                K[c] += xm * splat(pig[u]->K[std::size_t(c)]);
                                S[c] += xm * splat(pig[u]->S[std::size_t(c)]);
                            }
                        }
                        const I4 painted = X > splat(kMinCompositedPaint);
                        if (!any(painted))
                            continue;
                        const F4 invX = one / select(painted, X, one);
                        for (int c = 0; c < 3; ++c) {
                            F4 r, t;
                            kmLayer4(K[c] * invX + fK, S[c] * invX + fS, X, r, t);
                            r *= opv;
                            t = one - opv * (one - t);
                            const int j = c * kTileCells + i;
                            const F4 Rb = load4(R + j);
                            store4(R + j, select(painted, r + t * t * Rb / (one - r * Rb), Rb));
                            // Transmission of the stack alone (nothing below but glass).
                            const F4 Rsb = load4(Rs + j);
                            const F4 invDs = one / (one - r * Rsb);
                            const F4 Tb = load4(T + j);
                            store4(T + j, select(painted, t * Tb * invDs, Tb));
                            store4(Rs + j, select(painted, r + t * t * Rsb * invDs, Rsb));
                        }
                    }
            }

            if (lit) {
                // Paint height of the tile and the cells around it (clamped at the canvas edge).
                const float* vp = g.plane(tile, volCh);
                const float* yp = g.plane(tile, dryCh);
                auto heightAt = [&](int gx, int gy) {
                    gx = std::clamp(gx, 0, W - 1);
                    gy = std::clamp(gy, 0, H - 1);
                    return g.at(volCh, gx, gy) + g.at(dryCh, gx, gy);
                };
                for (int py = -1; py <= th; ++py) {
                    float* row = hp + (py + 1) * kPatch + 1;
                    if (py < 0 || py >= th) {
                        for (int px = -1; px <= tw; ++px)
                            row[px] = heightAt(x0 + px, y0 + py);
                    } else {
                        row[-1] = heightAt(x0 - 1, y0 + py);
                        for (int px = 0; px < tw; ++px)
                            row[px] = vp[py * kTileSize + px] + yp[py * kTileSize + px];
                        row[tw] = heightAt(x0 + tw, y0 + py);
                    }
                    for (int px = tw + 1; px <= kTileSize; ++px)
                        row[px] = 0.0f; // read by the last four cells of a narrow edge tile
                }
                const float* wp = g.plane(tile, wetCh);
                const F4 zero = splat(0.0f), one = splat(1.0f), opv = splat(op);
                const F4 invStep = splat(1.0f / (2.0f * dxMm)), nb = splat(-bump);
                const F4 Lx = splat(float(L[0])), Ly = splat(float(L[1])), Lz = splat(float(L[2]));
                const F4 Hx = splat(float(Hv[0])), Hy = splat(float(Hv[1])), Hz = splat(float(Hv[2]));
                const F4 ambv = splat(amb), diff = splat(1.0f - amb), invFlat = splat(1.0f / flatShade);
                const F4 specv = splat(specular);
                const bool fastPow = shininess > 0.0f && std::isfinite(shininess);
                for (int ly = 0; ly < th; ++ly)
                    for (int lx = 0; lx < tw; lx += 4) {
                        const float* c = hp + (ly + 1) * kPatch + lx + 1;
                        const F4 hc = load4(c);
                        // No paint, no cover: the lighting would change nothing.
                        F4 cover = hc * splat(1.0f / 0.02f);
                        cover = select(cover > one, one, cover) * opv;
                        const I4 covered = (hc > zero) & (cover > zero);
                        if (!any(covered))
                            continue;
                        const F4 hx = (load4(c + 1) - load4(c - 1)) * invStep;
                        const F4 hy = (load4(c + kPatch) - load4(c - kPatch)) * invStep;
                        const F4 n0 = nb * hx, n1 = nb * hy;
                        const F4 inn = one / sqrt4(n0 * n0 + n1 * n1 + one);
                        const F4 nx = n0 * inn, ny = n1 * inn, nz = inn;
                        F4 ndl = nx * Lx + ny * Ly + nz * Lz;
                        ndl = select(ndl > zero, ndl, zero);
                        F4 ndh = nx * Hx + ny * Hy + nz * Hz;
                        ndh = select(ndh > zero, ndh, zero);
                        const F4 sh = (ambv + diff * ndl) * invFlat;
                        F4 pw;
                        if (fastPow) {
                            pw = powUnit4(select(ndh > one, one, ndh), shininess);
                        } else {
                            for (int k = 0; k < 4; ++k)
                                pw[k] = std::pow(ndh[k], shininess);
                        }
                        const int i = ly * kTileSize + lx;
                        const F4 sb = load4(shade + i), pb = load4(spec + i);
                        store4(shade + i, select(covered, sb * (one + cover * (sh - one)), sb));
                        store4(spec + i, select(covered, pb + cover * specv * (splat(0.3f) + splat(0.7f) * load4(wp + i)) * pw, pb));
                    }
            }
        }

        for (int ly = 0; ly < th; ++ly) {
            float* out = img.pixels.data() + (std::size_t(y0 + ly) * std::size_t(W) + std::size_t(x0)) * nc;
            const float* r0 = R + ly * kTileSize;
            const float* t0 = T + ly * kTileSize;
            const float* s0 = Rs + ly * kTileSize;
            const float* sh = shade + ly * kTileSize;
            const float* sp = spec + ly * kTileSize;
            if (st.withAlpha) {
                for (int lx = 0; lx < tw; ++lx, out += 4) {
                    const float a = 1.0f - (t0[lx] + t0[kTileCells + lx] + t0[2 * kTileCells + lx]) / 3.0f;
                    for (int c = 0; c < 3; ++c)
                        out[c] = s0[c * kTileCells + lx] * sh[lx] + sp[lx];
                    out[3] = std::clamp(a, 0.0f, 1.0f);
                }
            } else if (glass) {
                for (int lx = 0; lx < tw; ++lx, out += 3)
                    for (int c = 0; c < 3; ++c)
                        out[c] = (backlight * t0[c * kTileCells + lx] + frontLight * r0[c * kTileCells + lx]) * sh[lx] +
                                 sp[lx];
            } else {
                for (int lx = 0; lx < tw; ++lx, out += 3)
                    for (int c = 0; c < 3; ++c)
                        out[c] = r0[c * kTileCells + lx] * sh[lx] + sp[lx];
            }
        }
        if (cache)
            copyTile(tile, img.pixels.data(), cache->pixels.data());
    });

    if (cache) {
        cache->grids.clear();
        for (const CompositeLayer* l : vis)
            cache->grids.push_back(l->state->grid());
        cache->paper = pg;
        cache->valid = true;
    }
}

} // namespace ug::sim

#include "Compositor.h"

#include "SimParams.h"
#include "ThreadPool.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ug::sim {

namespace {

// Float mirror of KubelkaMunk::layer (same formula, same special cases).
inline void kmLayerF(float K, float S, float x, float& R, float& T)
{
    if (!(x > 0.0f) || !(K + S > 0.0f)) {
        R = 0.0f;
        T = 1.0f;
        return;
    }
    if (S <= 0.0f) {
        R = 0.0f;
        T = std::exp(-K * x);
        return;
    }
    if (K <= 0.0f) {
        R = S * x / (1.0f + S * x);
        T = 1.0f / (1.0f + S * x);
        return;
    }
    const float q = K / S;
    const float a = 1.0f + q;
    const float b = std::sqrt(q * (2.0f + q));
    const float y = b * S * x;
    const float e = std::exp(-y);
    const float oneMinus = -std::expm1(-2.0f * y);
    const float denom = a * oneMinus + b * (1.0f + e * e);
    R = oneMinus / denom;
    T = 2.0f * b * e / denom;
}

struct Filler
{
    float S = 0.0f, K = 0.0f;
};
Filler fillerOf(Medium m)
{
    const SimParams p = SimParams::forMedium(m);
    return {float(p.fillerScattering), float(p.fillerAbsorption)};
}

} // namespace

Compositor::Compositor(int threads) : m_pool(std::make_unique<ThreadPool>(threads)) {}
Compositor::~Compositor() = default;

KmLayer Compositor::cellLayer(const CompositeLayer& layer, int x, int y)
{
    const CanvasState& s = *layer.state;
    const Filler f = fillerOf(layer.medium);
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
    Image img;
    img.width = W;
    img.height = H;
    img.channels = st.withAlpha ? 4 : 3;
    img.pixels.assign(std::size_t(W) * std::size_t(H) * std::size_t(img.channels), 0.0f);

    std::vector<const CompositeLayer*> vis;
    for (const CompositeLayer& l : layers)
        if (l.visible && l.opacity > 0.0f)
            vis.push_back(&l);
    std::vector<Filler> fill;
    for (const CompositeLayer* l : vis)
        fill.push_back(fillerOf(l->medium));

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
    const int volCh = int(Channel::PaintVolume), dryCh = int(Channel::DryVolume), wetCh = int(Channel::Wetness);

    // One tile row of cells at a time: read planes directly.
    const TiledGrid& pg = paper.grid();
    const int tilesX = pg.tilesX();
    const int rows = pg.tilesY() * kTileSize;
    m_pool->parallelFor(std::min(rows, H), [&](int y) {
        const int ty = y / kTileSize, ly = y % kTileSize;
        std::vector<float> R(3 * std::size_t(W)), T(3 * std::size_t(W)), shade(std::size_t(W), 1.0f),
            spec(std::size_t(W), 0.0f);
        for (int x = 0; x < W; ++x) {
            const int tile = ty * tilesX + x / kTileSize;
            const float h = pg.plane(tile, Paper::Height)[ly * kTileSize + x % kTileSize];
            for (int c = 0; c < 3; ++c) {
                R[3 * std::size_t(x) + std::size_t(c)] = glass ? 0.0f : white * (0.9f + 0.1f * h);
                T[3 * std::size_t(x) + std::size_t(c)] = 1.0f;
            }
        }
        // Stack reflectance without substrate (for alpha output) and with it.
        std::vector<float> Rs(3 * std::size_t(W), 0.0f);
        for (std::size_t li = 0; li < vis.size(); ++li) {
            const CompositeLayer& l = *vis[li];
            const TiledGrid& g = l.state->grid();
            const int slots = l.state->pigmentSlots();
            const float op = l.opacity;
            for (int tx = 0; tx < tilesX; ++tx) {
                const int tile = ty * tilesX + tx;
                const float* gp[kMaxPigmentSlots];
                const float* dp[kMaxPigmentSlots];
                int used = 0;
                int idx[kMaxPigmentSlots];
                for (int k = 0; k < slots; ++k) {
                    const bool eg = g.isEmpty(tile, CanvasState::suspendedChannel(k));
                    const bool ed = g.isEmpty(tile, CanvasState::depositedChannel(k));
                    if (eg && ed)
                        continue;
                    gp[used] = g.plane(tile, CanvasState::suspendedChannel(k));
                    dp[used] = g.plane(tile, CanvasState::depositedChannel(k));
                    idx[used++] = k;
                }
                const bool lit = st.impastoLighting && (!g.isEmpty(tile, volCh) || !g.isEmpty(tile, dryCh));
                if (used == 0 && !lit)
                    continue;
                const int x0 = tx * kTileSize, x1 = std::min(W, x0 + kTileSize);
                for (int x = x0; x < x1; ++x) {
                    const int i = ly * kTileSize + (x - x0);
                    float X = 0.0f, K[3] = {0, 0, 0}, S[3] = {0, 0, 0};
                    for (int u = 0; u < used; ++u) {
                        const float xk = gp[u][i] + dp[u][i];
                        if (!(xk > 0.0f))
                            continue;
                        const Pigment& pig = l.pigments[std::size_t(idx[u])];
                        X += xk;
                        for (int c = 0; c < 3; ++c) {
                            K[c] += xk * pig.K[std::size_t(c)];
                            S[c] += xk * pig.S[std::size_t(c)];
                        }
                    }
                    if (X > 0.0f) {
                        for (int c = 0; c < 3; ++c) {
                            float r, t;
                            kmLayerF(K[c] / X + fill[li].K, S[c] / X + fill[li].S, X, r, t);
                            r *= op;
                            t = 1.0f - op * (1.0f - t);
                            const std::size_t j = 3 * std::size_t(x) + std::size_t(c);
                            const float Rb = R[j];
                            R[j] = r + t * t * Rb / (1.0f - r * Rb);
                            // Transmission of the stack alone (nothing below but glass).
                            const float Rsb = Rs[j];
                            const float ds = 1.0f - r * Rsb;
                            T[j] = t * T[j] / ds;
                            Rs[j] = r + t * t * Rsb / ds;
                        }
                    }
                    if (lit) {
                        auto height = [&](int gx, int gy) {
                            gx = std::clamp(gx, 0, W - 1);
                            gy = std::clamp(gy, 0, H - 1);
                            return g.at(volCh, gx, gy) + g.at(dryCh, gx, gy);
                        };
                        const float hc = height(x, y);
                        const float hx = (height(x + 1, y) - height(x - 1, y)) / (2.0f * dxMm);
                        const float hy = (height(x, y + 1) - height(x, y - 1)) / (2.0f * dxMm);
                        const float cover = std::clamp(hc / 0.02f, 0.0f, 1.0f) * op;
                        if (cover > 0.0f) {
                            float n[3] = {-float(st.bump) * hx, -float(st.bump) * hy, 1.0f};
                            const float nn = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
                            for (float& c : n)
                                c /= nn;
                            const float ndl = std::max(0.0f, float(n[0] * L[0] + n[1] * L[1] + n[2] * L[2]));
                            const float ndh = std::max(0.0f, float(n[0] * Hv[0] + n[1] * Hv[1] + n[2] * Hv[2]));
                            const float s = (amb + (1.0f - amb) * ndl) / flatShade;
                            const float wet = g.at(wetCh, x, y);
                            shade[std::size_t(x)] *= 1.0f + cover * (s - 1.0f);
                            spec[std::size_t(x)] += cover * float(st.specular) * (0.3f + 0.7f * wet) *
                                                    std::pow(ndh, float(st.shininess));
                        }
                    }
                }
            }
        }
        float* out = img.pixels.data() + std::size_t(y) * std::size_t(W) * std::size_t(img.channels);
        for (int x = 0; x < W; ++x) {
            float* px = out + std::size_t(x) * std::size_t(img.channels);
            const std::size_t j = 3 * std::size_t(x);
            if (st.withAlpha) {
                const float a = 1.0f - (T[j] + T[j + 1] + T[j + 2]) / 3.0f;
                for (int c = 0; c < 3; ++c)
                    px[c] = Rs[j + std::size_t(c)] * shade[std::size_t(x)] + spec[std::size_t(x)];
                px[3] = std::clamp(a, 0.0f, 1.0f);
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const float base = glass ? float(st.backlight) * T[j + std::size_t(c)] +
                                               float(st.frontLight) * R[j + std::size_t(c)]
                                         : R[j + std::size_t(c)];
                px[c] = base * shade[std::size_t(x)] + spec[std::size_t(x)];
            }
        }
    });
    return img;
}

} // namespace ug::sim

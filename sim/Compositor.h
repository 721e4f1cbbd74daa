#pragma once
// Turns a stack of layers into a scene-linear RGB(A) float image with Kubelka-Munk.
//
// Per cell and layer: pigment thickness x_k = suspended + deposited of slot k, K and S
// mixed by thickness share (plus the medium's white filler, which gives gouache its body),
// R and T of the layer, glazed bottom-up over the substrate. Paper: reflectance of the
// stack over textured paper white under front light. Glass: a light table below transmits
// through the stack (backlight * T) plus the room light it reflects (front * R). Impasto
// layers add lighting from their paint height (Lambert + Blinn-Phong, wet paint glossier).
#include "CanvasState.h"
#include "KubelkaMunk.h"
#include "Medium.h"
#include "Paper.h"
#include "Pigment.h"

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace ug::sim {

class ThreadPool;

// Less paint than this in a cell (the sum of its pigment amounts) composites as none. Amounts
// that small are what transport and deposition leave behind as subnormal floats; the mixture's
// K and S are those sums over the amount, and 1 / 4e-45 is inf (0 * inf: NaN). Kubelka-Munk
// tends to "no layer" as the amount goes to 0 (R -> 0, T -> 1), so this is its limit, not a
// cut in what shows. Both the CPU and the GL compositor use it.
inline constexpr float kMinCompositedPaint = 1e-20f;

struct CompositeLayer
{
    const CanvasState* state = nullptr;
    std::vector<Pigment> pigments; // slot k -> pigment
    Medium medium = Medium::Watercolour;
    float opacity = 1.0f;
    bool visible = true;
    // The white filler of the layer's paint (SimParams::fillerScattering, fillerAbsorption of
    // the parameters its stepper runs with); unset, its medium's preset (SimParams::forMedium).
    std::optional<float> fillerScattering, fillerAbsorption;
};

struct CompositeSettings
{
    bool withAlpha = false;     // RGBA; alpha = coverage, colour = stack reflectance (no substrate)
    double backlight = 1.0;     // light table under glass
    double frontLight = 0.15;   // room light reflected by paint on glass
    std::array<double, 3> lightDir{-0.45, -0.55, 0.70}; // towards the light, for impasto
    double ambient = 0.35;
    double specular = 0.3;
    double shininess = 40.0;
    double bump = 1.0;          // scales paint height gradients
    bool impastoLighting = true;
};

struct Image
{
    int width = 0;
    int height = 0;
    int channels = 3;
    std::vector<float> pixels; // row-major, interleaved
    float at(int x, int y, int c) const
    {
        return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)];
    }
};

// What the last composite of a sequence was made from, and its result, tile by tile: the
// next composite recomputes only the tiles whose inputs changed. Frames made from their
// predecessor share the planes they did not touch (TiledGrid is copy-on-write), and a
// tile's result depends on nothing but its inputs, so a result taken from here is the one
// that would be computed, bit for bit. It holds the planes it compares against, so a plane
// is never mistaken for a later one at the same address. One per sequence, one composite
// at a time.
class CompositeCache
{
public:
    CompositeCache();
    ~CompositeCache();
    CompositeCache(const CompositeCache&) = delete;
    CompositeCache& operator=(const CompositeCache&) = delete;

    // Tiles of the last composite that were taken from the cache.
    int reusedTiles() const;
    void clear();

private:
    friend class Compositor;
    struct Private;
    std::unique_ptr<Private> d;
};

class Compositor
{
public:
    explicit Compositor(int threads = 0);
    ~Compositor();

    // Throws std::invalid_argument when a layer's state does not match the paper's size or
    // names more slots than pigments.
    Image composite(const std::vector<CompositeLayer>& layers, const Paper& paper,
                    const CompositeSettings& settings = {}) const;
    // The same into `out`, reusing its storage (a sequence of frames then allocates once).
    void composite(const std::vector<CompositeLayer>& layers, const Paper& paper, const CompositeSettings& settings,
                   Image& out) const;
    // The same, reusing the tiles of the previous composite whose inputs are unchanged.
    void composite(const std::vector<CompositeLayer>& layers, const Paper& paper, const CompositeSettings& settings,
                   Image& out, CompositeCache& cache) const;

    // The reference (double) KM layer of one cell of a layer, before opacity.
    static KmLayer cellLayer(const CompositeLayer& layer, int x, int y);

private:
    void compositeImpl(const std::vector<CompositeLayer>& layers, const Paper& paper, const CompositeSettings& settings,
                       Image& out, CompositeCache::Private* cache) const;

    std::unique_ptr<ThreadPool> m_pool;
};

} // namespace ug::sim

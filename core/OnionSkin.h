#pragma once
// Onion skin: which neighbouring frames show around the live one, and how they are drawn.
//
// Neighbours are tinted (past and future apart) by how much paint they hold, faded with
// their distance, and laid under the live frame (multiplied, as stacked glass would be) or
// over it (blended). Frames are picked every `step` frames, or among keyframes only.
#include "Document.h"

#include <sim/Compositor.h>

#include <array>
#include <vector>

namespace ug::core {

struct OnionSkinSettings
{
    bool enabled = false;
    int before = 2;              // 0..10 frames before the live one
    int after = 1;               // 0..10 after
    float opacity = 0.5f;        // of the nearest neighbour
    float falloff = 0.6f;        // each further neighbour: opacity *= falloff
    std::array<float, 3> pastTint{0.85f, 0.25f, 0.2f};
    std::array<float, 3> futureTint{0.2f, 0.45f, 0.9f};
    int step = 1;                // every k-th frame
    bool keysOnly = false;
    bool over = false;           // draw over the live frame instead of under
    bool wetOverlay = false;     // outline the neighbours' wet areas
    // Empty when valid, else names the bad field.
    QString validate() const;
};

struct OnionFrame
{
    int frame = 0;      // index in the shot
    int offset = 0;     // negative: past
    float opacity = 0.f;
    std::array<float, 3> tint{};
};

class OnionSkin
{
public:
    // The neighbours to draw, nearest first on each side.
    static std::vector<OnionFrame> frames(const Shot& shot, int current, const OnionSkinSettings& s);
    // `live` and every neighbour: scene-linear RGB images of the same size. The result
    // replaces `live`. `backdrop` is the substrate colour with no paint (white on a light table).
    static void compose(sim::Image& live, const std::vector<std::pair<const sim::Image*, OnionFrame>>& neighbours,
                        const OnionSkinSettings& s, std::array<float, 3> backdrop = {1.f, 1.f, 1.f});
    // Marks wet cells (water above `threshold`) of `state` in the tint, over `image`.
    static void overlayWet(sim::Image& image, const sim::CanvasState& state, const std::array<float, 3>& tint,
                           float opacity, float threshold = 1e-4f);
};

// Whether two layer stacks turn the same canvases into the same picture: order, medium,
// visibility, opacity and pigments count; a rename, a lock, the mask or the drying do not
// (so the caches of composited frames keep them over such an edit).
bool layersComposeAlike(const std::vector<Layer>& a, const std::vector<Layer>& b);

} // namespace ug::core

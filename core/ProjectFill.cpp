#include "ProjectFill.h"

#include "Project.h"

#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <random>

namespace ug::core {

namespace {

// Paints soft blobs into the tiles listed (all tiles when `tiles` is empty).
void paintBlobs(sim::CanvasState& c, std::mt19937& rng, int blobs, float amount)
{
    const int w = c.width(), h = c.height();
    std::uniform_real_distribution<float> ux(0.0f, float(w)), uy(0.0f, float(h));
    std::uniform_real_distribution<float> ur(float(std::max(4, w / 24)), float(std::max(8, w / 8)));
    std::uniform_real_distribution<float> u01(0.0f, 1.0f);
    for (int b = 0; b < blobs; ++b) {
        const float cx = ux(rng), cy = uy(rng), r = ur(rng);
        const int slot = c.pigmentSlots() > 0 ? int(rng() % unsigned(c.pigmentSlots())) : -1;
        const float load = amount * (0.3f + 0.7f * u01(rng));
        const int x0 = std::max(0, int(cx - r)), x1 = std::min(w - 1, int(cx + r));
        const int y0 = std::max(0, int(cy - r)), y1 = std::min(h - 1, int(cy + r));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const float d = std::hypot(float(x) - cx, float(y) - cy) / r;
                if (d >= 1.0f)
                    continue;
                const float f = load * (1.0f - d * d);
                auto add = [&](int ch, float v) { c.grid().set(ch, x, y, c.grid().at(ch, x, y) + v); };
                add(int(sim::Channel::Water), f);
                add(int(sim::Channel::PaintVolume), 0.5f * f);
                c.grid().set(int(sim::Channel::Wetness), x, y, 1.0f);
                c.grid().set(int(sim::Channel::WetMask), x, y, 1.0f);
                if (slot >= 0) {
                    add(sim::CanvasState::suspendedChannel(slot), 0.2f * f);
                    add(sim::CanvasState::depositedChannel(slot), 0.05f * f);
                }
            }
    }
}

} // namespace

void fillProject(Project& project, std::uint32_t seed, double changedTileFraction)
{
    std::mt19937 rng(seed);
    for (const Scene& scene : project.scenes())
        for (const Shot& shot : scene.shots) {
            for (std::size_t l = 0; l < shot.layers.size(); ++l) {
                sim::CanvasState c = shot.frames.front().canvases[l];
                paintBlobs(c, rng, 6 + int(l) * 3, 1.0f);
                project.setCanvas(shot.id, shot.frames.front().id, shot.layers[l].id, c);
                for (std::size_t f = 1; f < shot.frames.size(); ++f) {
                    sim::CanvasState next = project.shot(shot.id)->frames[f - 1].canvases[l];
                    const int tiles = next.grid().tileCount();
                    const int change = std::max(1, int(std::lround(changedTileFraction * tiles)));
                    const int tx = next.grid().tilesX();
                    // A contiguous run of tiles, like a push that moves one region.
                    const int start = int(rng() % unsigned(tiles));
                    std::uniform_real_distribution<float> jitter(0.9f, 1.1f);
                    for (int k = 0; k < change; ++k) {
                        const int t = (start + k) % tiles;
                        const int x0 = (t % tx) * sim::kTileSize, y0 = (t / tx) * sim::kTileSize;
                        const float gain = jitter(rng);
                        for (int ch : {int(sim::Channel::Water), int(sim::Channel::VelocityU)}) {
                            float* p = next.grid().mutablePlane(t, ch);
                            const int w = next.grid().tileWidth(t), h = next.grid().tileHeight(t);
                            for (int y = 0; y < h; ++y)
                                for (int x = 0; x < w; ++x) {
                                    const float v = p[y * sim::kTileSize + x];
                                    p[y * sim::kTileSize + x] =
                                        v * gain + 0.01f * float(((x0 + x) * 7 + (y0 + y) * 13 + int(f)) % 17) / 17.0f;
                                }
                        }
                    }
                    project.setCanvas(shot.id, shot.frames[f].id, shot.layers[l].id, std::move(next));
                }
            }
        }
    project.undoStack()->clear();
}

} // namespace ug::core

#pragma once
// Composites frames that are not the live one (thumbnails, onion-skin neighbours, flipbook
// frames, ripple before/after views), off the GUI thread. It keeps one FrameSimulation
// whose paper and steppers are reused from frame to frame, so a frame costs one composite,
// not a new paper. Not thread-safe: each worker owns its own renderer.
#include <core/Document.h>

#include <sim/Compositor.h>

#include <QImage>
#include <QString>

#include <memory>

namespace ug::core {
class ColorConfig;
class FrameSimulation;
}

namespace ug::ui {

class FrameRenderer
{
public:
    explicit FrameRenderer(int threads = 1);
    ~FrameRenderer();

    // Scene-linear RGB of `frame` of `shot`; only layer `onlyLayer` when >= 0.
    sim::Image composite(const core::ProjectSettings& settings, const core::Shot& shot, int frame, int onlyLayer = -1);
    // The same for canvases that are in no document yet (one per layer of `shot`).
    sim::Image composite(const core::ProjectSettings& settings, const core::Shot& shot,
                         const std::vector<sim::CanvasState>& canvases);

    // Scene-linear RGB to an opaque 8-bit image through the display transform (sRGB
    // encoding when there is no config), scaled down by an integer factor (box filter).
    static QImage toDisplay(const sim::Image& image, const core::ColorConfig* config, const QString& display,
                            const QString& view, int downscale = 1);
    // A shot holding only one frame (copying a whole shot copies every frame's planes).
    static core::Shot oneFrameShot(const core::Shot& shot, int frame);

private:
    int m_threads;
    std::unique_ptr<core::FrameSimulation> m_sim;
};

} // namespace ug::ui

#pragma once
// The live simulation of one frame of a shot: one sim::Stepper per layer, fed with the
// document's canvases, masks and settings, driven by contacts through the ToolEngine.
//
// It is the one place where input meets the paint, for the GUI (on a worker thread, see
// ui/SimulationController), for replayed sessions and for re-simulation, so all three do
// the same arithmetic. Not thread-safe: one thread owns it. A stroke (first contact down
// to last contact up) is collected as a StrokeRecord that becomes one undo step.
#include "Document.h"
#include "ToolEngine.h"

#include <sim/Compositor.h>
#include <sim/Stepper.h>

#include <QString>

#include <memory>
#include <optional>
#include <vector>

namespace ug::core {

class Project;

// What one stroke changed on one layer: enough to push an undo step that swaps it back.
struct StrokeRecord
{
    int layer = -1;
    Id layerId = 0;
    sim::CanvasState before;
    sim::CanvasState after;
    bool layerChanged = false; // pigment slots or mask changed too
    Layer layerAfter;          // valid when layerChanged
    QString text;              // "Brush stroke", "Finger push", ...
};

class FrameSimulation
{
public:
    FrameSimulation(const ProjectSettings& settings, const Shot& shot, int frameIndex,
                    sim::Backend backend = sim::Backend::Cpu, int threads = 0);
    ~FrameSimulation();

    // Re-reads everything from the document (after undo, a frame switch, a load).
    void load(const ProjectSettings& settings, const Shot& shot, int frameIndex);
    // Re-reads only the layers' properties (visibility, opacity, medium, drying, masks).
    void updateLayers(const ProjectSettings& settings, const Shot& shot);

    Id shotId() const { return m_shotId; }
    Id frameId() const { return m_frameId; }
    int layerCount() const { return int(m_layers.size()); }
    void setActiveLayer(int index);
    int activeLayer() const { return m_active; }
    const Layer& layer(int index) const { return m_layers[std::size_t(index)]; }
    ToolEngine& tools() { return m_tools; }
    const ToolEngine& tools() const { return m_tools; }
    const sim::Paper& paper() const { return *m_paper; }
    const ProjectSettings& settings() const { return m_settings; }
    const char* backendName() const;

    struct ContactResult
    {
        bool applied = false;
        bool strokeEnded = false; // a StrokeRecord is ready: takeStroke()
        QString warning;          // e.g. a locked layer, no free pigment slot
    };
    ContactResult applyContact(const input::Contact& contact);
    bool hasPendingStroke() const { return m_pending.has_value(); }
    StrokeRecord takeStroke();
    bool isStrokeActive() const { return m_tools.activeContacts() > 0; }

    void step(double dt);
    void dryNow(int layer); // -1: every layer
    void setState(int layer, const sim::CanvasState& state);
    sim::CanvasState state(int layer) const;
    std::vector<sim::CanvasState> states() const;
    sim::Stepper& stepper(int layer) { return *m_steppers[std::size_t(layer)]; }

    // Scene-linear RGB (or RGBA when withAlpha) of the frame, all visible layers. Tiles
    // whose inputs are those of the previous composite (paint that did not move, a frame
    // sharing its predecessor's planes) are taken from that composite, bit for bit. One
    // composite at a time.
    sim::Image composite(bool withAlpha = false) const;
    // The pigments of a layer's slots, for compositing elsewhere.
    std::vector<sim::Pigment> slotPigments(int layer) const;
    // The same for any layer of a project: slot k -> palette entry (unused slots hold none).
    static std::vector<sim::Pigment> slotPigments(const ProjectSettings& settings, const Layer& layer);

private:
    sim::LayerSetup setupFor(const Layer& layer) const;
    int slotFor(int layer, int paletteIndex);
    void applyMaskOp(int layer, const sim::ToolOp& op, bool erase);

    ProjectSettings m_settings;
    sim::Backend m_backend;
    int m_threads;
    Id m_shotId = 0;
    Id m_frameId = 0;
    std::shared_ptr<const sim::Paper> m_paper;
    std::vector<Layer> m_layers; // the simulation's copy: slots and masks may change in a stroke
    std::vector<std::unique_ptr<sim::Stepper>> m_steppers;
    int m_active = 0;
    ToolEngine m_tools;
    std::unique_ptr<sim::Compositor> m_compositor;
    mutable sim::CompositeCache m_compositeCache; // the last composite's inputs and result

    struct Open
    {
        int layer;
        sim::CanvasState before;
        Layer layerBefore;
        ToolId tool;
    };
    std::optional<Open> m_open;
    std::optional<StrokeRecord> m_pending;
};

// Pushes a stroke onto the project's undo stack as one step (paint, and layer slots or mask).
void pushStroke(Project& project, Id shotId, Id frameId, const StrokeRecord& stroke);

} // namespace ug::core

#pragma once
// A core::PaintCommand that the UI pushes for strokes, stamps and "dry now". It keeps what
// it needs to make a fresh copy of itself (the before/after canvases are shared
// copy-on-write, so a copy costs no paint memory) and its cost, computed once: UndoBudget
// rebuilds the stack from these when the oldest steps must go.
#include <core/commands/LayerCommands.h>

namespace ug::ui {

class StrokeCommand : public core::PaintCommand
{
public:
    StrokeCommand(core::Project* project, core::Id shotId, core::Id frameId, core::Id layerId,
                  const sim::CanvasState& before, const sim::CanvasState& after, const QString& text);

    // The same step again, not yet on any stack. When `alreadyApplied`, the first redo()
    // (the one QUndoStack::push makes) does nothing: the document already shows it.
    StrokeCommand* clone(bool alreadyApplied) const;
    void redo() override;
    std::size_t cachedCostBytes() const { return m_cost; }

private:
    core::Project* m_project;
    core::Id m_shotId, m_frameId, m_layerId;
    sim::CanvasState m_beforeCopy, m_afterCopy;
    std::size_t m_cost = 0;
    bool m_skipRedo = false;
};

} // namespace ug::ui

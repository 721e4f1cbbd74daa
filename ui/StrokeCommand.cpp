#include "StrokeCommand.h"

namespace ug::ui {

StrokeCommand::StrokeCommand(core::Project* project, core::Id shotId, core::Id frameId, core::Id layerId,
                             const sim::CanvasState& before, const sim::CanvasState& after, const QString& text)
    : core::PaintCommand(project, shotId, frameId, layerId, before, after, text), m_project(project),
      m_shotId(shotId), m_frameId(frameId), m_layerId(layerId), m_beforeCopy(before), m_afterCopy(after)
{
    m_cost = costBytes();
}

StrokeCommand* StrokeCommand::clone(bool alreadyApplied) const
{
    auto* c = new StrokeCommand(m_project, m_shotId, m_frameId, m_layerId, m_beforeCopy, m_afterCopy, text());
    c->m_skipRedo = alreadyApplied;
    return c;
}

void StrokeCommand::redo()
{
    if (m_skipRedo) {
        m_skipRedo = false;
        return;
    }
    core::PaintCommand::redo();
}

} // namespace ug::ui

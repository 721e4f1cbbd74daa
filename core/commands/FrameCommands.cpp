#include "FrameCommands.h"

#include <core/Project.h>

#include <QCoreApplication>

#include <stdexcept>

namespace ug::core {

namespace {
QString trc(const char* s)
{
    return QCoreApplication::translate("ug::core::Commands", s);
}
// A refused edit: the text reaches the user (after "No new frame: ", say), so it is
// translated; what() holds it as UTF-8.
[[noreturn]] void refuse(const QString& why)
{
    throw std::invalid_argument(why.toStdString());
}
const Shot& requireShot(const Project* p, Id shotId)
{
    const Shot* s = p->shot(shotId);
    if (!s)
        refuse(trc("no shot with id %1").arg(shotId));
    return *s;
}
// Keeps the shot's guides as they are (for undo) and moves their keys with a frame edit.
template <typename Shift> void shiftGuides(Project* p, Id shotId, std::vector<Guide>& before, Shift shift)
{
    before = requireShot(p, shotId).guides;
    if (before.empty())
        return;
    std::vector<Guide> after = before;
    for (Guide& g : after)
        shift(g);
    if (after != before)
        p->setGuides(shotId, after);
}
void restoreGuides(Project* p, Id shotId, const std::vector<Guide>& before)
{
    if (requireShot(p, shotId).guides != before)
        p->setGuides(shotId, before);
}
} // namespace

InsertFrameCommand::InsertFrameCommand(Project* project, Id shotId, int index, Source source, Id sourceFrameId)
    : m_project(project), m_shotId(shotId), m_index(index)
{
    const Shot& shot = requireShot(project, shotId);
    if (index < 0 || index > int(shot.frames.size()))
        refuse(trc("frame index %1 is outside 0..%2").arg(index).arg(shot.frames.size()));
    if (source == CopyOf) {
        const Frame* src = project->frame(shotId, sourceFrameId);
        if (!src)
            refuse(trc("no frame with id %1").arg(sourceFrameId));
        // Copy-on-write: the canvases share every plane with the source until painted.
        m_frame.canvases = src->canvases;
        setText(trc("New frame"));
    } else {
        m_frame.canvases.assign(shot.layers.size(), project->emptyCanvas());
        setText(trc("Insert blank frame"));
    }
    m_frame.id = project->allocateId();
}

void InsertFrameCommand::redo()
{
    m_project->insertFrame(m_shotId, m_index, m_frame);
    shiftGuides(m_project, m_shotId, m_guidesBefore, [this](Guide& g) { g.frameInserted(m_index); });
}

void InsertFrameCommand::undo()
{
    m_frame = m_project->takeFrame(m_shotId, m_index);
    restoreGuides(m_project, m_shotId, m_guidesBefore);
}

RemoveFrameCommand::RemoveFrameCommand(Project* project, Id shotId, Id frameId)
    : m_project(project), m_shotId(shotId), m_frameId(frameId)
{
    const Shot& shot = requireShot(project, shotId);
    if (project->frameIndex(shotId, frameId) < 0)
        refuse(trc("no frame with id %1").arg(frameId));
    if (shot.frames.size() <= 1)
        refuse(trc("a shot keeps at least one frame"));
    setText(trc("Delete frame"));
}

void RemoveFrameCommand::redo()
{
    m_index = m_project->frameIndex(m_shotId, m_frameId);
    m_frame = m_project->takeFrame(m_shotId, m_index);
    const int left = int(requireShot(m_project, m_shotId).frames.size());
    shiftGuides(m_project, m_shotId, m_guidesBefore,
                [this, left](Guide& g) { g.frameRemoved(m_index, left); });
}

void RemoveFrameCommand::undo()
{
    m_project->insertFrame(m_shotId, m_index, std::move(m_frame));
    restoreGuides(m_project, m_shotId, m_guidesBefore);
}

MoveFrameCommand::MoveFrameCommand(Project* project, Id shotId, int from, int to)
    : m_project(project), m_shotId(shotId), m_from(from), m_to(to)
{
    const int n = int(requireShot(project, shotId).frames.size());
    if (from < 0 || from >= n || to < 0 || to >= n)
        refuse(trc("frame move %1 -> %2 is outside 0..%3").arg(from).arg(to).arg(n - 1));
    setText(trc("Move frame"));
}

void MoveFrameCommand::redo()
{
    m_project->moveFrame(m_shotId, m_from, m_to);
    shiftGuides(m_project, m_shotId, m_guidesBefore, [this](Guide& g) { g.frameMoved(m_from, m_to); });
}

void MoveFrameCommand::undo()
{
    m_project->moveFrame(m_shotId, m_to, m_from);
    restoreGuides(m_project, m_shotId, m_guidesBefore);
}

SetFrameMetaCommand::SetFrameMetaCommand(Project* project, Id shotId, Id frameId, int hold, bool isKey,
                                         const QString& keyLabel)
    : m_project(project), m_shotId(shotId), m_frameId(frameId), m_newHold(hold), m_newKey(isKey),
      m_newLabel(keyLabel)
{
    const Frame* f = project->frame(shotId, frameId);
    if (!f)
        refuse(trc("no frame with id %1").arg(frameId));
    if (hold < 1 || hold > 1000)
        refuse(trc("hold %1 is outside 1..1000").arg(hold));
    m_oldHold = f->hold;
    m_oldKey = f->isKey;
    m_oldLabel = f->keyLabel;
    // Named by what changes: the key mark, the hold, the key's label, or (both of the last
    // two, or nothing) the frame.
    const bool holdChanges = hold != m_oldHold, labelChanges = keyLabel != m_oldLabel;
    if (isKey != m_oldKey)
        setText(isKey ? trc("Mark key") : trc("Unmark key"));
    else if (holdChanges && !labelChanges)
        setText(trc("Change frame hold"));
    else if (labelChanges && !holdChanges)
        setText(trc("Change key label"));
    else
        setText(trc("Change frame"));
}

void SetFrameMetaCommand::redo()
{
    m_project->setFrameMeta(m_shotId, m_frameId, m_newHold, m_newKey, m_newLabel);
}

void SetFrameMetaCommand::undo()
{
    m_project->setFrameMeta(m_shotId, m_frameId, m_oldHold, m_oldKey, m_oldLabel);
}

} // namespace ug::core

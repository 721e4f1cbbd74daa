#include "FrameOperations.h"

#include "ProjectSession.h"
#include "SimulationController.h"

#include <core/Project.h>
#include <core/Resimulator.h>
#include <core/commands/FrameCommands.h>

#include <QUndoStack>

#include <stdexcept>

namespace ug::ui {

FrameOperations::FrameOperations(ProjectSession* session, SimulationController* sim, QObject* parent)
    : QObject(parent), m_session(session), m_sim(sim)
{
}

bool FrameOperations::ready() const
{
    return m_session->project() && m_session->shot() && m_session->frameIndex() >= 0;
}

bool FrameOperations::refusedWhileRehearsing()
{
    // What a rehearsal shows is neither kept nor dropped behind the artist's back, nor does its
    // input go into a recording.
    if (!m_sim->isRehearsing())
        return false;
    Q_EMIT message(tr("Keep or discard the rehearsal first"));
    return true;
}

bool FrameOperations::insert(int at, bool copy, bool go, bool record)
{
    core::Project* p = m_session->project();
    if (refusedWhileRehearsing())
        return false;
    // No step between the copy and what a recording says was copied.
    m_sim->commitForNewFrame();
    m_sim->storeRecording();
    const bool before = at == m_session->frameIndex();
    core::Id id = 0;
    const core::Id source = m_session->frameId();
    try {
        auto* cmd = new core::InsertFrameCommand(p, m_session->shotId(), at,
                                                 copy ? core::InsertFrameCommand::CopyOf : core::InsertFrameCommand::Blank,
                                                 m_session->frameId());
        cmd->setText(copy ? (record ? tr("New frame from this one") : tr("Duplicate frame")) : tr("New blank frame"));
        p->undoStack()->push(cmd);
        id = cmd->frameId();
        // A duplicate right after its source is that frame held: a ripple passes through it
        // unchanged (copied again from the re-run source) instead of stopping at it.
        const core::Shot* shot = m_session->shot();
        if (copy && !record && at > 0 && shot && shot->frames[std::size_t(at - 1)].id == source)
            p->setRecordedInput(m_session->shotId(), id,
                                core::Resimulator::holdRecording(p->settings(), source, shot->layers));
    } catch (const std::exception& e) {
        m_sim->frameInserted(0, before, !copy, go, false); // lets the steps go on
        Q_EMIT message(tr("No new frame: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    m_sim->frameInserted(id, before, !copy, go, go && record);
    if (go) {
        // The copy holds the paint as it was committed above; the predecessor must too,
        // or the new frame's recording would not start from its predecessor.
        m_sim->skipNextLeaveCommit();
        m_sim->arriveLive();
        m_session->setFrameIndex(p->frameIndex(m_session->shotId(), id));
        if (record)
            m_sim->startRecording(m_session->shotId(), id);
    }
    return true;
}

void FrameOperations::newFrameFromThis()
{
    if (!ready())
        return;
    if (!insert(m_session->frameIndex() + 1, true, true, true))
        return;
    if (m_freeze && m_sim->isRunning()) {
        m_sim->setRunning(false);
        Q_EMIT timeFrozen();
    }
}

void FrameOperations::newBlankFrame()
{
    if (ready())
        insert(m_session->frameIndex() + 1, false, true, false);
}

void FrameOperations::insertBlankFrame()
{
    if (ready())
        insert(m_session->frameIndex(), false, true, false);
}

void FrameOperations::duplicateFrame()
{
    if (ready())
        insert(m_session->frameIndex() + 1, true, false, false);
}

void FrameOperations::deleteFrame()
{
    core::Project* p = m_session->project();
    if (!ready() || m_session->frameCount() <= 1 || refusedWhileRehearsing())
        return;
    m_sim->commitLive();
    // The frame goes with all of its recording (an undo brings it back whole; the part not yet
    // stored was lost, and a re-run then found no input or an older one).
    m_sim->storeRecording();
    p->undoStack()->push(new core::RemoveFrameCommand(p, m_session->shotId(), m_session->frameId()));
}

void FrameOperations::moveFrame(int delta)
{
    core::Project* p = m_session->project();
    if (!ready())
        return;
    const int from = m_session->frameIndex();
    const int to = std::clamp(from + delta, 0, m_session->frameCount() - 1);
    if (to == from)
        return;
    m_sim->commitLive();
    p->undoStack()->push(new core::MoveFrameCommand(p, m_session->shotId(), from, to));
}

void FrameOperations::setHold(int exposures)
{
    core::Project* p = m_session->project();
    if (!ready() || exposures < 1)
        return;
    m_sim->commitLive();
    const core::Frame* f = p->frame(m_session->shotId(), m_session->frameId());
    if (f->hold == exposures)
        return;
    p->undoStack()->push(
        new core::SetFrameMetaCommand(p, m_session->shotId(), f->id, exposures, f->isKey, f->keyLabel));
}

void FrameOperations::toggleKey()
{
    core::Project* p = m_session->project();
    if (!ready())
        return;
    m_sim->commitLive();
    const core::Frame* f = p->frame(m_session->shotId(), m_session->frameId());
    p->undoStack()->push(new core::SetFrameMetaCommand(p, m_session->shotId(), f->id, f->hold, !f->isKey,
                                                       f->isKey ? QString() : f->keyLabel));
}

void FrameOperations::setKeyLabel(const QString& label)
{
    core::Project* p = m_session->project();
    if (!ready())
        return;
    m_sim->commitLive();
    const core::Frame* f = p->frame(m_session->shotId(), m_session->frameId());
    if (f->isKey && f->keyLabel == label)
        return;
    p->undoStack()->push(new core::SetFrameMetaCommand(p, m_session->shotId(), f->id, f->hold, true, label));
}

void FrameOperations::jumpToKey(int direction)
{
    const core::Shot* s = m_session->shot();
    if (!ready())
        return;
    for (int i = m_session->frameIndex() + direction; i >= 0 && i < int(s->frames.size()); i += direction)
        if (s->frames[std::size_t(i)].isKey) {
            goToFrame(i);
            return;
        }
    Q_EMIT message(direction > 0 ? tr("No keyframe after this one") : tr("No keyframe before this one"));
}

void FrameOperations::goToFrame(int index)
{
    m_session->setFrameIndex(index);
}

} // namespace ug::ui

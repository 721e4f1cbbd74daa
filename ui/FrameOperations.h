#pragma once
// The frame edits of the Frame menu, the timeline's context menu and their shortcuts, in one
// place: each pushes one undo command (core/commands/FrameCommands) and first writes the
// live paint into the document, so what the artist sees is what gets copied, moved or kept.
// "Next frame from this one" also starts the new frame's recording (for ripple re-runs).
#include <core/Document.h>

#include <QObject>

namespace ug::ui {

class ProjectSession;
class SimulationController;

class FrameOperations : public QObject
{
    Q_OBJECT
public:
    FrameOperations(ProjectSession* session, SimulationController* sim, QObject* parent = nullptr);

    // Freeze time: the simulation pauses when a new frame is made from this one, so the
    // paint waits for the artist's pushes instead of drying on across the frame change.
    void setFreezeTimeOnNewFrame(bool on) { m_freeze = on; }
    bool freezeTimeOnNewFrame() const { return m_freeze; }

    void newFrameFromThis();  // copy-on-write copy after this one, then push it on
    void newBlankFrame();     // after this one
    void insertBlankFrame();  // before this one
    void duplicateFrame();    // a copy after this one; stays here
    void deleteFrame();
    void moveFrame(int delta);
    void setHold(int exposures);
    void toggleKey();
    void setKeyLabel(const QString& label);
    void jumpToKey(int direction); // -1 previous, +1 next keyframe
    void goToFrame(int index);

Q_SIGNALS:
    void timeFrozen();
    void message(const QString& text);

private:
    bool ready() const;
    bool insert(int at, bool copy, bool go, bool record); // false: no frame was made
    bool refusedWhileRehearsing();

    ProjectSession* m_session;
    SimulationController* m_sim;
    bool m_freeze = false;
};

} // namespace ug::ui

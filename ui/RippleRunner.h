#pragma once
// "Re-run forward": after an earlier frame was edited, every later frame of the shot is
// replayed from its recorded input on the new state of its predecessor. The replay runs on
// a worker thread on a snapshot of the shot (core::Resimulator::computeRipple), with a
// progress dialog that can cancel it; the result lands on the GUI thread as one undo step
// (applyRipple), or not at all. A dialog then shows what changed, frame by frame, filled in
// as its own worker composites the pictures.
#include <core/Resimulator.h>

#include <QObject>

#include <functional>

class QWidget;

namespace ug::core {
class ColorConfig;
}

namespace ug::ui {

class ProjectSession;
class SimulationController;

class RippleRunner : public QObject
{
    Q_OBJECT
public:
    RippleRunner(ProjectSession* session, SimulationController* sim, QWidget* dialogParent);

    void setShowDifferences(bool on) { m_showDiff = on; }
    void setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display, const QString& view);
    // For tests: the worker stops (as if cancelled) once this many frames are done.
    void setCancelAfter(int frames) { m_cancelAfter = frames; }
    // For tests: called on the difference dialog's worker before each row's composites.
    void setBeforeDiffRow(std::function<void(int)> f) { m_beforeDiffRow = std::move(f); }
    // Replays the frames after `editedFrame` (the current frame when -1). Blocks in a local
    // event loop while the worker runs; the window keeps repainting.
    core::Resimulator::Result run(int editedFrame = -1);
    bool isRunning() const { return m_running; }

Q_SIGNALS:
    void finished(bool applied);

private:
    ProjectSession* m_session;
    SimulationController* m_sim;
    QWidget* m_parent;
    bool m_showDiff = true;
    bool m_running = false;
    int m_cancelAfter = -1;
    std::function<void(int)> m_beforeDiffRow;
    std::shared_ptr<const core::ColorConfig> m_config;
    QString m_display, m_view;
};

} // namespace ug::ui

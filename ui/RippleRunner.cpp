#include "RippleRunner.h"

#include "ProjectSession.h"
#include "RippleDiffDialog.h"
#include "SimulationController.h"

#include <core/Project.h>

#include <QApplication>
#include <QEventLoop>
#include <QMessageBox>
#include <QPointer>
#include <QProgressDialog>
#include <QTimer>

#include <atomic>
#include <thread>

namespace ug::ui {

RippleRunner::RippleRunner(ProjectSession* session, SimulationController* sim, QWidget* dialogParent)
    : QObject(dialogParent), m_session(session), m_sim(sim), m_parent(dialogParent)
{
}

void RippleRunner::setColorConfig(std::shared_ptr<const core::ColorConfig> config, const QString& display,
                                  const QString& view)
{
    m_config = std::move(config);
    m_display = display;
    m_view = view;
}

core::Resimulator::Result RippleRunner::run(int editedFrame)
{
    core::Resimulator::Result result;
    core::Project* p = m_session->project();
    const core::Shot* shot = m_session->shot();
    if (m_running || !p || !shot) {
        result.error = tr("nothing to re-run");
        return result;
    }
    if (m_sim->isRehearsing()) {
        result.error = tr("keep or discard the rehearsal first");
        if (m_showDiff)
            QMessageBox::information(m_parent, tr("Re-run forward"),
                                     tr("Keep or discard the rehearsal first."));
        return result;
    }
    if (editedFrame < 0)
        editedFrame = m_session->frameIndex();
    if (editedFrame + 1 >= int(shot->frames.size())) {
        result.error = tr("there are no frames after frame %1").arg(editedFrame + 1);
        return result;
    }
    // The document must hold what the artist sees, and the live frame's recording.
    m_sim->commitLive();
    m_sim->storeRecording();
    shot = m_session->shot();
    const core::ProjectSettings settings = p->settings();
    const core::Shot snapshot = *shot; // copy-on-write: the planes are shared, not copied
    const int total = int(snapshot.frames.size()) - editedFrame - 1;

    m_running = true;
    // The window's events go on while it runs (a load that finishes may replace the project):
    // what the re-run made is applied only to the project it was made from, if it is still there.
    const QPointer<core::Project> guard(p);
    std::atomic<int> done{0};
    std::atomic<bool> cancel{false}, over{false};
    core::Resimulator::Ripple ripple;
    const int cancelAfter = m_cancelAfter;
    // The pictures of what changed are not made here: the difference dialog comes up as soon
    // as the re-run is in place and composites them on its own worker.
    std::thread worker([&] {
        result = core::Resimulator::computeRipple(settings, snapshot, editedFrame, &ripple, [&](int d, int) {
            done = d;
            return !cancel.load() && !(cancelAfter >= 0 && d >= cancelAfter);
        });
        over = true;
    });

    QProgressDialog progress(tr("Re-running frames %1\u2013%2 from their recorded input\u2026")
                                 .arg(editedFrame + 2)
                                 .arg(editedFrame + 1 + total),
                             tr("Cancel"), 0, total, m_parent);
    progress.setObjectName(QStringLiteral("rippleProgress"));
    progress.setWindowTitle(tr("Re-run forward"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    progress.setAutoReset(false);
    progress.setAutoClose(false);
    QEventLoop loop;
    QTimer poll;
    connect(&poll, &QTimer::timeout, &loop, [&] {
        progress.setValue(std::min(done.load(), progress.maximum()));
        if (progress.wasCanceled())
            cancel = true;
        if (over.load())
            loop.quit();
    });
    poll.start(20);
    loop.exec();
    worker.join();
    progress.reset();
    m_running = false;

    bool applied = false;
    if (result.ok && (!guard || m_session->project() != p)) {
        result.ok = false;
        result.error = tr("the project was closed while its frames were re-run");
    }
    if (result.ok) {
        if (core::Resimulator::applyRipple(*p, ripple)) {
            applied = true;
            if (result.stoppedAt >= 0 && m_showDiff)
                QMessageBox::information(
                    m_parent, tr("Re-run forward"),
                    tr("Frames %1\u2013%2 were re-run. Frame %3 was not: %4. It and the frames after it are "
                       "left as they were.")
                        .arg(editedFrame + 2)
                        .arg(result.stoppedAt)
                        .arg(result.stoppedAt + 1)
                        .arg(result.stopReason));
            if (m_showDiff) {
                RippleDiffDialog::Job job{settings, snapshot, std::move(ripple), m_config, m_display, m_view};
                RippleDiffDialog dialog(std::move(job), m_parent, m_beforeDiffRow);
                dialog.exec();
            }
        } else {
            result.ok = false;
            result.error = tr("the shot changed while its frames were re-run");
        }
    }
    if (!result.ok && !result.cancelled && m_showDiff)
        QMessageBox::warning(m_parent, tr("Re-run forward"), result.error);
    Q_EMIT finished(applied);
    return result;
}

} // namespace ug::ui

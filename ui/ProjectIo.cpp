#include "ProjectIo.h"

#include <core/Project.h>

#include <QCoreApplication>
#include <QFileInfo>
#include <QProgressDialog>
#include <QThread>
#include <QUndoStack>
#include <QtConcurrent>

namespace ug::ui {

ProjectIo::ProjectIo(QWidget* dialogParent, QObject* parent) : QObject(parent), m_dialogParent(dialogParent)
{
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, &ProjectIo::onFinished);
    m_poll.setInterval(50);
    connect(&m_poll, &QTimer::timeout, this, &ProjectIo::updateProgress);
}

ProjectIo::~ProjectIo()
{
    if (m_busy) { // the worker may have ended with a loaded project not yet handed over
        cancel();
        m_watcher.waitForFinished();
        delete m_watcher.result().project;
    }
}

void ProjectIo::start(const QString& label)
{
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_done = std::make_shared<std::atomic<qint64>>(0);
    m_total = std::make_shared<std::atomic<qint64>>(0);
    delete m_dialog;
    m_dialog = new QProgressDialog(label, tr("Cancel"), 0, 1000, m_dialogParent);
    m_dialog->setObjectName(QStringLiteral("ioProgress"));
    m_dialog->setWindowModality(Qt::WindowModal);
    m_dialog->setMinimumDuration(400);
    m_dialog->setAutoClose(false);
    m_dialog->setAutoReset(false);
    m_dialog->setValue(0);
    connect(m_dialog, &QProgressDialog::canceled, this, &ProjectIo::cancel);
    m_poll.start();
}

bool ProjectIo::save(core::Project* project, const QString& path, core::ProjectStore::SaveMode mode)
{
    if (isBusy() || !project)
        return false;
    m_busy = true;
    m_saving = true;
    m_path = path;
    m_saveProject = project;
    m_saveRevision = project->revision();
    start(tr("Saving %1\u2026").arg(QFileInfo(path).fileName()));
    core::DocumentSnapshot snap = core::ProjectStore::snapshot(*project);
    auto cancel = m_cancel;
    auto done = m_done;
    auto total = m_total;
    m_watcher.setFuture(QtConcurrent::run([snap = std::move(snap), path, cancel, done, total, mode] {
        Outcome o;
        o.result = core::ProjectStore::save(
            snap, path,
            [=](qint64 d, qint64 t) {
                done->store(d);
                total->store(t);
                return !cancel->load();
            },
            mode);
        return o;
    }));
    return true;
}

bool ProjectIo::load(const QString& path)
{
    if (isBusy())
        return false;
    m_busy = true;
    m_saving = false;
    m_path = path;
    start(tr("Opening %1\u2026").arg(QFileInfo(path).fileName()));
    auto cancel = m_cancel;
    auto done = m_done;
    auto total = m_total;
    QThread* gui = QCoreApplication::instance()->thread();
    m_watcher.setFuture(QtConcurrent::run([path, cancel, done, total, gui] {
        Outcome o;
        std::unique_ptr<core::Project> project;
        o.result = core::ProjectStore::load(path, project, [=](qint64 d, qint64 t) {
            done->store(d);
            total->store(t);
            return !cancel->load();
        });
        if (o.result.ok && project) {
            project->moveToThread(gui); // made here, lives there
            o.project = project.release();
        }
        return o;
    }));
    return true;
}

void ProjectIo::cancel()
{
    if (m_cancel)
        m_cancel->store(true);
}

void ProjectIo::waitForFinished()
{
    m_watcher.waitForFinished();
    QCoreApplication::processEvents();
}

void ProjectIo::updateProgress()
{
    if (!m_dialog || !m_total)
        return;
    const qint64 t = m_total->load(), d = m_done->load();
    m_dialog->setValue(t > 0 ? int(std::min<qint64>(1000, d * 1000 / t)) : 0);
}

void ProjectIo::onFinished()
{
    m_poll.stop();
    if (m_dialog) {
        m_dialog->hide();
        m_dialog->deleteLater();
        m_dialog = nullptr;
    }
    Outcome o = m_watcher.result();
    // A copy: a receiver may start the next save or open, which sets m_path.
    const QString path = m_path;
    if (m_saving) {
        if (o.result.ok && m_saveProject) {
            m_saveProject->setFilePath(m_path);
            // The serial the save wrote: the next save into this file checks for it.
            m_saveProject->setSaveSerial(o.result.serial);
            // Clean only if nothing was edited while the save ran (a merged edit included).
            if (m_saveProject->revision() == m_saveRevision)
                m_saveProject->undoStack()->setClean();
        }
        m_busy = false;
        Q_EMIT saved(path, o.result);
    } else {
        m_busy = false;
        Q_EMIT loaded(path, o.project, o.result);
    }
}

const core::Project* ProjectIo::savedProject() const
{
    return m_saveProject.data();
}

} // namespace ug::ui

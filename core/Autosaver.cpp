#include "Autosaver.h"

#include "Project.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

namespace ug::core {

namespace {
// A save that committed before anything waited for it: the project learns the file's new save
// serial at once, not when the finished signal arrives, so a save its caller starts next (Save
// right after cancelAndWait()) carries it and is not refused.
void adoptSerial(Project* project, const QString& savedPath, const ProjectStore::Result& r)
{
    if (r.ok && project && savedPath == project->filePath())
        project->setSaveSerial(r.serial);
}
} // namespace

Autosaver::Autosaver(QObject* parent) : QObject(parent)
{
    m_timer.setSingleShot(false);
    connect(&m_timer, &QTimer::timeout, this, &Autosaver::saveNow);
    connect(&m_watcher, &QFutureWatcher<ProjectStore::Result>::finished, this, &Autosaver::onFinished);
    setIntervalSeconds(m_intervalSeconds);
}

Autosaver::~Autosaver()
{
    cancelAndWait();
}

void Autosaver::setProject(Project* project)
{
    cancelAndWait();
    discardRecovery();
    m_project = project;
    m_hasSaved = project != nullptr;
    m_savedRevision = project ? project->revision() : 0;
}

void Autosaver::setIntervalSeconds(int seconds)
{
    m_intervalSeconds = std::max(0, seconds);
    if (m_intervalSeconds == 0)
        m_timer.stop();
    else
        m_timer.start(m_intervalSeconds * 1000);
}

QString Autosaver::recoveryDirectory()
{
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

QStringList Autosaver::recoverableFiles()
{
    QDir dir(recoveryDirectory());
    QStringList out;
    for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("*.ugproj")}, QDir::Files, QDir::Time)) {
        // A live session holds the lock of its copy; a copy without a live lock is orphaned.
        QLockFile lock(fi.absoluteFilePath() + QStringLiteral(".lock"));
        lock.setStaleLockTime(0);
        if (lock.tryLock(0)) {
            lock.unlock();
            out << fi.absoluteFilePath();
        }
    }
    return out;
}

void Autosaver::saveNow()
{
    if (!m_project || m_watcher.isRunning() || (m_holdWhile && m_holdWhile()))
        return;
    if (m_beforeSnapshot)
        m_beforeSnapshot();
    const quint64 revision = m_project->revision();
    const bool unchanged = m_hasSaved && revision == m_savedRevision;
    if (unchanged && !m_project->filePath().isEmpty())
        return;
    if (unchanged && m_project->undoStack()->isClean() && !m_dirtyWithoutEdits)
        return;
    QString path = m_project->filePath();
    if (path.isEmpty()) {
        if (m_recoveryPath.isEmpty()) {
            QDir().mkpath(recoveryDirectory());
            m_recoveryPath = recoveryDirectory() + QStringLiteral("/untitled-%1-%2.ugproj")
                                                       .arg(QCoreApplication::applicationPid())
                                                       .arg(QDateTime::currentMSecsSinceEpoch());
            m_lock = std::make_unique<QLockFile>(m_recoveryPath + QStringLiteral(".lock"));
            m_lock->tryLock(0);
        }
        path = m_recoveryPath;
    }
    m_pendingRevision = revision;
    m_pendingPath = path;
    DocumentSnapshot snap = ProjectStore::snapshot(*m_project);
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    m_watcher.setFuture(QtConcurrent::run([snap = std::move(snap), path, cancel = m_cancel] {
        return ProjectStore::save(snap, path,
                                  [cancel](std::int64_t, std::int64_t) { return !cancel->load(); });
    }));
}

void Autosaver::onFinished()
{
    const ProjectStore::Result r = m_watcher.result();
    if (r.cancelled)
        return; // superseded (cancelAndWait): the file keeps what it held
    if (!r.ok) {
        Q_EMIT failed(r.error);
        return;
    }
    m_savedRevision = m_pendingRevision;
    m_hasSaved = true;
    if (m_pendingPath == m_recoveryPath) {
        m_dirtyWithoutEdits = false;
        if (!m_oldRecovery.isEmpty() && m_oldRecovery != m_recoveryPath)
            QFile::remove(m_oldRecovery);
        m_oldRecovery.clear();
    }
    // Committed to the project's own file: the document on disk now equals this state.
    if (m_project && m_pendingPath == m_project->filePath()) {
        // The file's new save serial: the next save into it checks for it.
        adoptSerial(m_project, m_pendingPath, r);
        if (m_project->revision() == m_pendingRevision)
            m_project->undoStack()->setClean();
    }
    Q_EMIT saved(m_pendingPath);
}

void Autosaver::waitForFinished()
{
    if (!m_watcher.isRunning())
        return;
    m_watcher.waitForFinished();
    adoptSerial(m_project, m_pendingPath, m_watcher.result());
}

void Autosaver::cancelAndWait()
{
    if (!m_watcher.isRunning())
        return;
    if (m_cancel)
        m_cancel->store(true);
    m_watcher.waitForFinished();
    adoptSerial(m_project, m_pendingPath, m_watcher.result());
}

void Autosaver::protectRecovered(const QString& oldCopy)
{
    m_oldRecovery = oldCopy;
    m_dirtyWithoutEdits = true;
    saveNow();
}

void Autosaver::discardRecovery()
{
    cancelAndWait();
    if (!m_oldRecovery.isEmpty()) {
        QFile::remove(m_oldRecovery);
        m_oldRecovery.clear();
        m_dirtyWithoutEdits = false;
    }
    if (m_recoveryPath.isEmpty())
        return;
    QFile::remove(m_recoveryPath);
    m_lock.reset();
    QFile::remove(m_recoveryPath + QStringLiteral(".lock"));
    m_recoveryPath.clear();
}

} // namespace ug::core

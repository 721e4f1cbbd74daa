#include "Autosaver.h"

#include "Project.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QStandardPaths>
#include <QUndoStack>
#include <QtConcurrent/QtConcurrentRun>

namespace ug::core {

namespace {
QString originFile(const QString& copy)
{
    return copy + QStringLiteral(".origin");
}
// Beside a copy whose project's file holds all it has (saved since): kept by its live session
// so that the next autosave only adds what changed, never offered for recovery.
QString dormantFile(const QString& copy)
{
    return copy + QStringLiteral(".dormant");
}
// When a file was last written (ms since the epoch); 0 for none.
qint64 fileStamp(const QString& path)
{
    const QFileInfo fi(path);
    return !path.isEmpty() && fi.exists() ? fi.lastModified().toMSecsSinceEpoch() : 0;
}
// A copy's origin file: the project file (empty: none or unreadable) and its time then.
struct Origin
{
    QString file;
    qint64 stamp = 0;
    bool hasStamp = false;
};
Origin readOrigin(const QString& copy)
{
    Origin o;
    QFile f(originFile(copy));
    if (!f.open(QIODevice::ReadOnly))
        return o;
    o.file = QString::fromUtf8(f.readLine(8192)).trimmed();
    o.stamp = f.readLine(64).trimmed().toLongLong(&o.hasStamp);
    return o;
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
    m_fileRevision = project ? project->revision() : 0; // as opened (or made: nothing to lose)
    m_fileStamp = project ? fileStamp(project->filePath()) : 0;
    m_copyValid = false;
    m_dirtyWithoutEdits = false;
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
            if (QFileInfo::exists(dormantFile(fi.absoluteFilePath())))
                removeCopy(fi.absoluteFilePath()); // its file held everything: nothing to recover
            else
                out << fi.absoluteFilePath();
        }
    }
    // What a first copy that was never written (a crash, failure or cancel in the session's
    // first autosave) leaves beside it: its origin, marker and lock, without the copy.
    for (const QFileInfo& fi :
         dir.entryInfoList({QStringLiteral("*.ugproj.origin"), QStringLiteral("*.ugproj.dormant"),
                            QStringLiteral("*.ugproj.lock")},
                           QDir::Files)) {
        const QString name = fi.absoluteFilePath();
        const QString copy = name.left(name.lastIndexOf(QLatin1Char('.')));
        if (QFileInfo::exists(copy))
            continue;
        QLockFile lock(copy + QStringLiteral(".lock"));
        lock.setStaleLockTime(0);
        if (lock.tryLock(0)) { // no live session is about to write it
            lock.unlock();
            removeCopy(copy);
        }
    }
    return out;
}

QString Autosaver::originOf(const QString& copy)
{
    return readOrigin(copy).file;
}

bool Autosaver::originSavedSince(const QString& copy)
{
    const Origin o = readOrigin(copy);
    const qint64 now = fileStamp(o.file);
    if (!o.hasStamp || now == 0)
        return false; // a file gone since has nothing newer to lose
    return now != o.stamp;
}

void Autosaver::removeCopy(const QString& copy)
{
    QFile::remove(copy);
    QFile::remove(copy + QStringLiteral(".lock"));
    QFile::remove(originFile(copy));
    QFile::remove(dormantFile(copy));
}

void Autosaver::saveNow()
{
    if (!m_project || m_watcher.isRunning() || (m_holdWhile && m_holdWhile()))
        return;
    if (m_beforeSnapshot)
        m_beforeSnapshot();
    const quint64 revision = m_project->revision();
    // The file the copy is of: the project's, or for recovered work the one it was autosaved for.
    const QString file = m_project->filePath().isEmpty()
                             ? m_recoveredOrigin
                             : QFileInfo(m_project->filePath()).absoluteFilePath();
    if (m_project->undoStack()->isClean() && revision == m_fileRevision && !m_dirtyWithoutEdits) {
        // Its file holds what it shows (or, untitled, there is nothing to lose): a copy of
        // this session's is of changes undone, and would only be offered after a crash.
        // (Changes that are no undo step, paint drying and recordings, raise the revision.)
        if (!m_recoveryPath.isEmpty() && !m_dormant)
            makeDormant();
        return;
    }
    if (m_copyValid && revision == m_copyRevision && !m_dormant)
        return; // the copy holds this already
    // A copy kept since the last save (dormant) takes only what changed since it was written;
    // it stays dormant until this save is done (onFinished), so that a crash meanwhile never
    // offers what it held before that save.
    if (m_recoveryPath.isEmpty() || m_copyFor != file) {
        if (!m_recoveryPath.isEmpty())
            discardRecovery(); // the project has another file since (Save As)
        QDir().mkpath(recoveryDirectory());
        // Named after the file (its first 64 characters: the name stays well inside a file
        // system's limit with what follows), so that a look into the folder says whose it is.
        const QString base =
            file.isEmpty() ? QStringLiteral("untitled") : QFileInfo(file).completeBaseName().left(64);
        const QString copy = recoveryDirectory() + QStringLiteral("/%1-%2-%3.ugproj")
                                                       .arg(base)
                                                       .arg(QCoreApplication::applicationPid())
                                                       .arg(QDateTime::currentMSecsSinceEpoch());
        if (!writeOrigin(copy, file))
            return;
        m_recoveryPath = copy;
        m_lock = std::make_unique<QLockFile>(m_recoveryPath + QStringLiteral(".lock"));
        m_lock->tryLock(0);
        m_copyValid = false;
        m_copyFor = file;
    }
    const QString path = m_recoveryPath;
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
    if (m_pendingPath != m_recoveryPath)
        return; // a copy discarded while it was written
    m_copyRevision = m_pendingRevision;
    m_copyValid = true;
    // Awake again only if the copy holds changes its file lacks (a save of the file may have
    // finished while this autosave did), and then it names that file.
    if (m_dormant && m_pendingRevision > m_fileRevision) {
        // Marker first: a copy without an origin is still offered (as untitled work), one
        // still marked dormant would be deleted.
        QFile::remove(dormantFile(m_recoveryPath));
        m_dormant = false;
        if (!writeOrigin(m_recoveryPath, m_copyFor))
            return;
    }
    if (!m_oldRecovery.isEmpty() && m_oldRecovery != m_recoveryPath)
        removeCopy(m_oldRecovery);
    m_oldRecovery.clear();
    Q_EMIT saved(m_pendingPath);
}

void Autosaver::waitForFinished()
{
    if (!m_watcher.isRunning())
        return;
    m_watcher.waitForFinished();
}

void Autosaver::cancelAndWait()
{
    if (!m_watcher.isRunning())
        return;
    if (m_cancel)
        m_cancel->store(true);
    m_watcher.waitForFinished();
}

void Autosaver::protectRecovered(const QString& oldCopy, bool sameFile)
{
    m_oldRecovery = oldCopy;
    m_recoveredOrigin = sameFile ? originOf(oldCopy) : QString();
    m_fileStamp = sameFile ? readOrigin(oldCopy).stamp : 0; // the file as the crashed session knew it
    m_dirtyWithoutEdits = true;
    m_copyValid = false;
    saveNow();
}

bool Autosaver::writeOrigin(const QString& copy, const QString& file)
{
    if (file.isEmpty()) {
        QFile::remove(originFile(copy));
        return true;
    }
    // The file, and when it was written as this document knows it (opened or saved by this
    // session): if the file was written since, by anyone, the copy's changes are not to be
    // recovered over it (recovery says so). Written whole or not at all.
    const QByteArray text = file.toUtf8() + '\n' + QByteArray::number(m_fileStamp) + '\n';
    QSaveFile origin(originFile(copy));
    if (!origin.open(QIODevice::WriteOnly) || origin.write(text) != text.size() || !origin.commit()) {
        Q_EMIT failed(tr("could not write '%1': %2").arg(originFile(copy), origin.errorString()));
        return false;
    }
    return true;
}

void Autosaver::makeDormant()
{
    QFile marker(dormantFile(m_recoveryPath));
    if (!marker.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        discardRecovery(); // no marker, no copy: it must not be offered after a crash
        return;
    }
    marker.close();
    QFile::remove(originFile(m_recoveryPath));
    m_dormant = true;
}

void Autosaver::fileSaved(quint64 revision)
{
    cancelAndWait();
    if (!m_oldRecovery.isEmpty()) {
        removeCopy(m_oldRecovery);
        m_oldRecovery.clear();
    }
    m_dirtyWithoutEdits = false;
    m_recoveredOrigin.clear();
    m_fileRevision = revision;
    m_fileStamp = fileStamp(m_project ? m_project->filePath() : QString());
    const QString file = m_project && !m_project->filePath().isEmpty()
                             ? QFileInfo(m_project->filePath()).absoluteFilePath()
                             : QString();
    if (m_recoveryPath.isEmpty())
        return;
    if (m_copyFor != file) {
        discardRecovery(); // of another file (Save As): the next copy is named after this one
        m_fileRevision = revision;
        m_fileStamp = fileStamp(m_project ? m_project->filePath() : QString());
        return;
    }
    if (!m_dormant)
        makeDormant();
}

void Autosaver::discardRecovery()
{
    cancelAndWait();
    if (!m_oldRecovery.isEmpty()) {
        removeCopy(m_oldRecovery);
        m_oldRecovery.clear();
    }
    m_dirtyWithoutEdits = false; // saved, closed or replaced: the recovered work is in a file or gone
    m_recoveredOrigin.clear();
    m_copyValid = false;
    m_copyFor.clear();
    m_dormant = false;
    if (m_recoveryPath.isEmpty())
        return;
    m_lock.reset();
    removeCopy(m_recoveryPath);
    m_recoveryPath.clear();
}

} // namespace ug::core

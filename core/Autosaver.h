#pragma once
// Saves a project on a timer without blocking the GUI: the document is snapshotted on the
// GUI thread (cheap, planes are shared) and written on a worker, to a recovery copy in the
// user's data folder, which `recoverableFiles()` offers again after a crash. The project's
// own file is never written by an autosave: it changes only when the user saves, so closing
// without saving leaves it as it was, and the document stays modified until then. A copy
// is made only of changes its file (or, untitled, nothing) does not hold, and it names the
// file it belongs to (originOf()).
#include "ProjectStore.h"

#include <QFutureWatcher>
#include <QLockFile>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>

namespace ug::core {

class Project;

class Autosaver : public QObject
{
    Q_OBJECT
public:
    explicit Autosaver(QObject* parent = nullptr);
    ~Autosaver() override;

    void setProject(Project* project);
    // 0 turns autosave off.
    void setIntervalSeconds(int seconds);
    int intervalSeconds() const { return m_intervalSeconds; }
    // Where the project is autosaved (empty until the first autosave).
    QString recoveryPath() const { return m_recoveryPath; }
    bool isSaving() const { return m_watcher.isRunning(); }

    // Saves now if the project changed since the last (auto)save, unless `holdWhile` says an
    // explicit save or load is under way (the next tick tries again).
    void saveNow();
    void setHoldWhile(std::function<bool()> busy) { m_holdWhile = std::move(busy); }
    // Called before a save looks at the project (to bring into it what lives elsewhere).
    void setBeforeSnapshot(std::function<void()> f) { m_beforeSnapshot = std::move(f); }
    // Waits for a save in flight.
    void waitForFinished();
    // Stops a save in flight and waits the moment it takes to stop (a plane at most): the
    // file it was writing keeps what it held before, since ProjectStore commits only a
    // complete save. For when something supersedes that save: an explicit save of the same
    // project, another project, closing. Emits neither saved() nor failed() for it.
    void cancelAndWait();
    // Deletes this session's recovery copy (after a normal save or close), and the recovered
    // copy protectRecovered() was given if it is still there.
    void discardRecovery();
    // The project's file now holds the document as it was at `revision` (a save of it just
    // succeeded): later changes, edits or not (drying, recordings), get a copy again. This
    // session's copy stays, marked as holding nothing to recover (never offered after a
    // crash), so that the next autosave writes only what changed since.
    void fileSaved(quint64 revision);
    // The project was recovered from `oldCopy` and has no file: it gets a recovery copy of
    // this session now, without waiting for an edit, and `oldCopy` is deleted only once that
    // copy is written (a second crash before then still finds the old one). The new copy names
    // the file the old one did, until the work is saved.
    // sameFile false: the work is recovered apart from the file the old copy names (that file
    // was saved since), and the new copy names none.
    void protectRecovered(const QString& oldCopy, bool sameFile = true);

    static QString recoveryDirectory();
    // Recovery copies left by sessions that did not end normally.
    static QStringList recoverableFiles();
    // The project file a recovery copy was autosaved for; empty for an untitled project.
    static QString originOf(const QString& copy);
    // Whether that file was saved again after the copy was begun (its changes were superseded,
    // or the file was written by someone else since): recovering them over it would lose that.
    static bool originSavedSince(const QString& copy);
    // Deletes a recovery copy and what goes with it (its lock and origin files).
    static void removeCopy(const QString& copy);

Q_SIGNALS:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    void onFinished();
    bool writeOrigin(const QString& copy, const QString& file);
    void makeDormant();

    QPointer<Project> m_project;
    QTimer m_timer;
    int m_intervalSeconds = 120;
    quint64 m_copyRevision = 0; // Project::revision() the recovery copy holds
    quint64 m_fileRevision = 0; // Project::revision() the project's file holds (as opened or saved)
    qint64 m_fileStamp = 0;     // that file's modification time then (ms), for the copy's origin
    bool m_copyValid = false;   // m_copyRevision means something
    bool m_dormant = false;     // the copy holds nothing its file lacks (fileSaved())
    quint64 m_pendingRevision = 0;
    bool m_dirtyWithoutEdits = false; // protectRecovered(): in no file but its copy, edits or not
    QString m_oldRecovery;
    QString m_recoveredOrigin; // the file the recovered copy protectRecovered() was given is of
    QString m_pendingPath;
    QString m_recoveryPath;
    QString m_copyFor; // the project file the copy at m_recoveryPath is of (absolute; empty: untitled)
    std::unique_ptr<QLockFile> m_lock;
    std::function<bool()> m_holdWhile;
    std::function<void()> m_beforeSnapshot;
    std::shared_ptr<std::atomic<bool>> m_cancel; // of the save in flight
    QFutureWatcher<ProjectStore::Result> m_watcher;
};

} // namespace ug::core

#pragma once
// Saves a project on a timer without blocking the GUI: the document is snapshotted on the
// GUI thread (cheap, planes are shared) and written on a worker. A project that has a file
// is committed to that file; an untitled one goes to a recovery copy in the user's data
// folder, which `recoverableFiles()` offers again after a crash.
#include "ProjectStore.h"

#include <QFutureWatcher>
#include <QLockFile>
#include <QObject>
#include <QPointer>
#include <QTimer>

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
    // Where an untitled project is autosaved (empty until the first autosave).
    QString recoveryPath() const { return m_recoveryPath; }
    bool isSaving() const { return m_watcher.isRunning(); }

    // Saves now if the project changed since the last (auto)save.
    void saveNow();
    // Waits for a save in flight (application shutdown).
    void waitForFinished();
    // Deletes this session's recovery copy (after a normal save or close).
    void discardRecovery();

    static QString recoveryDirectory();
    // Recovery copies left by sessions that did not end normally.
    static QStringList recoverableFiles();

Q_SIGNALS:
    void saved(const QString& path);
    void failed(const QString& message);

private:
    void onFinished();

    QPointer<Project> m_project;
    QTimer m_timer;
    int m_intervalSeconds = 120;
    int m_savedIndex = -1;
    int m_pendingIndex = -1;
    QString m_pendingPath;
    QString m_recoveryPath;
    std::unique_ptr<QLockFile> m_lock;
    QFutureWatcher<ProjectStore::Result> m_watcher;
};

} // namespace ug::core

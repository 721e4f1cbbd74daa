#pragma once
// Opening and saving without blocking the GUI: the document is snapshotted on the GUI
// thread (cheap, the planes are shared), ProjectStore runs on a QtConcurrent worker, and a
// QProgressDialog shows its progress with Cancel (the store's progress callback returns
// false then, and a cancelled save leaves the last committed one whole). A loaded project
// is handed back to the GUI thread before anyone sees it.
#include <core/ProjectStore.h>

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QTimer>

#include <atomic>
#include <memory>

class QProgressDialog;
class QWidget;

namespace ug::core {
class Project;
}

namespace ug::ui {

class ProjectIo : public QObject
{
    Q_OBJECT
public:
    // The dialog's parent; progress shows after a short delay so quick saves don't flash.
    explicit ProjectIo(QWidget* dialogParent, QObject* parent = nullptr);
    ~ProjectIo() override;

    // From save() or load() until the result has been taken on the GUI thread, just before
    // saved() or loaded() (whose receivers may start the next one): not only while the worker
    // runs, as a save or open started after the worker but before its result would be lost.
    bool isBusy() const { return m_busy; }
    // Busy with a save (not a load).
    bool isSaving() const { return isBusy() && m_saving; }
    // Project::revision() of the document the last save wrote (its snapshot's).
    quint64 savedRevision() const { return m_saveRevision; }
    // The project the last save was of (null once it is gone).
    const core::Project* savedProject() const;
    // False when busy. The result comes with saved(). Replace mode writes a new file beside
    // `path` and renames it over whatever is there (Save As onto another file); Update mode
    // saves into the project's own file as a transaction.
    bool save(core::Project* project, const QString& path,
              core::ProjectStore::SaveMode mode = core::ProjectStore::SaveMode::Update);
    // False when busy. The result comes with loaded().
    bool load(const QString& path);
    void cancel();
    void waitForFinished();

Q_SIGNALS:
    void saved(const QString& path, const ug::core::ProjectStore::Result& result);
    // On success `project` is the loaded project (the receiver takes it), else null.
    void loaded(const QString& path, ug::core::Project* project, const ug::core::ProjectStore::Result& result);

private:
    struct Outcome
    {
        core::ProjectStore::Result result;
        core::Project* project = nullptr;
    };
    void start(const QString& label);
    void onFinished();
    void updateProgress();

    QPointer<QWidget> m_dialogParent;
    QProgressDialog* m_dialog = nullptr;
    QTimer m_poll;
    QFutureWatcher<Outcome> m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<std::atomic<qint64>> m_done;
    std::shared_ptr<std::atomic<qint64>> m_total;
    bool m_busy = false;
    bool m_saving = false;
    QString m_path;
    QPointer<core::Project> m_saveProject;
    quint64 m_saveRevision = 0;
};

} // namespace ug::ui

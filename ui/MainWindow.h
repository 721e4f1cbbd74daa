#pragma once
// The application window: the live canvas in the middle, docks around it (tools, palette,
// layers, drying, history, paint library) whose layout is remembered, menus and toolbar,
// and the status bar (canvas size, zoom, simulation rate and backend, frame, drying).
// It wires the pieces together and owns the file workflow: new, open, save, save as,
// recent files, autosave and crash recovery, the unsaved-changes prompt.
#include "SimulationController.h"

#include <core/Document.h>

#include <QMainWindow>
#include <QPointer>

#include <functional>
#include <memory>

class QAction;
class QLabel;
class QMenu;
class QTimer;
class QUndoView;

namespace ug::core {
class Autosaver;
class ColorConfig;
class Project;
}
namespace ug::input {
class InputRegistry;
class InputRouter;
class InputSource;
class FtirSource;
class UsbDiscovery;
}

namespace ug::ui {

class CameraTableDialog;
class CanvasView;
class DryingDock;
class FlipbookCache;
class FlipbookPlayer;
class FrameOperations;
class GuidesDock;
class OnionSkinCache;
class OnionSkinDock;
class RippleRunner;
class TimelineDock;
class LayersDock;
class PaintLibrary;
class PaintLibraryDock;
class PaletteDock;
class ProjectIo;
class ProjectSession;
class SimulationController;
class ToolsDock;
class UndoBudget;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // A fresh default project (used at start and by tests).
    void newDefaultProject();
    void setProject(std::unique_ptr<core::Project> project);
    // Opens a file through the worker; the result arrives later (projectOpened / ioFailed).
    bool openFile(const QString& path);
    // Saves to `path` (empty: the project's own file, or ask); false when nothing was started.
    // While a save runs, this one is queued (the latest request) and starts when it is done.
    bool saveTo(const QString& path);
    // Asks about recovery copies left by a crashed session (called once at start).
    void offerRecovery();
    // Offers the recovery copy `copy` (older: how many more wait for the next start);
    // justOpened: its file was just opened.
    void offerCopy(const QString& copy, int older, bool justOpened);
    // File > Record Session without the file dialog (tests, scripts); false with a message shown.
    bool startSessionRecording(const QString& path);
    bool stopSessionRecording();
    // Input > Camera Table (null in a build without the FTIR source); made on first use.
    CameraTableDialog* cameraTable();
    input::FtirSource* ftirSource() const { return m_ftir; }
    // The simulation backend for this run (the Canvas menu's choice, `--backend`).
    void setBackendChoice(SimulationController::BackendChoice choice);
    // The project's brushes replaced as one undo step (the brush dialog's OK); false when unchanged.
    bool applyBrushPresets(const std::vector<sim::brush::BrushPreset>& presets);

    ProjectSession* session() const { return m_session; }
    SimulationController* simulation() const { return m_sim; }
    CanvasView* canvas() const { return m_canvas; }
    ToolsDock* toolsDock() const { return m_tools; }
    PaletteDock* paletteDock() const { return m_palette; }
    LayersDock* layersDock() const { return m_layers; }
    DryingDock* dryingDock() const { return m_drying; }
    PaintLibraryDock* paintLibraryDock() const { return m_libraryDock; }
    UndoBudget* undoBudget() const { return m_budget; }
    TimelineDock* timelineDock() const { return m_timeline; }
    FrameOperations* frameOperations() const { return m_frames; }
    OnionSkinCache* onionSkin() const { return m_onion; }
    OnionSkinDock* onionSkinDock() const { return m_onionDock; }
    FlipbookCache* flipbookCache() const { return m_flipCache; }
    FlipbookPlayer* flipbookPlayer() const { return m_player; }
    GuidesDock* guidesDock() const { return m_guides; }
    RippleRunner* ripple() const { return m_ripple; }
    ProjectIo* io() const { return m_io; }
    core::Autosaver* autosaver() const { return m_autosaver; }
    QList<input::InputSource*> inputSources() const;
    QAction* action(const QString& objectName) const;
    bool isFlipping() const;

    static QStringList recentFiles();

Q_SIGNALS:
    void projectOpened(const QString& path);
    void projectSaved(const QString& path);
    void ioFailed(const QString& message);

protected:
    void closeEvent(QCloseEvent* e) override;
    // Keeps the History view from moving the undo index while a stroke is in progress.
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void createActions();
    void createMenus();
    void createDocks();
    void createStatusBar();
    void connectProject(core::Project* project);
    void updateTitle();
    void updateStatus();
    void updateMaskOverlay();
    void updateReference();
    void updateRecentMenu();
    void addRecentFile(const QString& path);
    // true: go on (discarded, or nothing to save). A Save started here runs `retry` once it
    // succeeds (the action asks again then, should the project have changed during the save).
    bool maybeSave(std::function<void()> retry = {});
    void fileNew();
    void fileOpen();
    void openRecent(const QString& path);
    void startQueuedSave();
    // What waited for the save that just succeeded: the close, or the action maybeSave() put off.
    void continueAfterSave();
    bool fileSave();
    bool fileSaveAs();
    void importReference();
    void exportSequence();
    void toggleSessionRecording(bool on);
    void updateRecordingUi();
    void refreshBrushes();
    void showCameraTable();
    void showBackend(const QString& backend, const QString& reason);
    void editBrushes();
    void notify(const QString& title, const QString& text);
    void setReferenceOpacity();
    void toggleReferenceAbove(bool above);
    void setUndoBudgetDialog();
    void setAutosaveDialog();
    void stepFrame(int delta);
    void newFrame(bool copy);
    void deleteFrame();
    void toggleFlip();
    void showFlipFrame(int frameIndex);
    void commitForSave();
    void showShortcuts();
    void about();
    void setDisplayView(const QString& display, const QString& view);
    QAction* makeAction(const QString& name, const QString& text, const QKeySequence& key = {});

    ProjectSession* m_session;
    SimulationController* m_sim = nullptr;
    CanvasView* m_canvas = nullptr;
    ToolsDock* m_tools = nullptr;
    PaletteDock* m_palette = nullptr;
    LayersDock* m_layers = nullptr;
    DryingDock* m_drying = nullptr;
    PaintLibraryDock* m_libraryDock = nullptr;
    QUndoView* m_history = nullptr;
    std::unique_ptr<PaintLibrary> m_library;
    UndoBudget* m_budget = nullptr;
    ProjectIo* m_io = nullptr;
    core::Autosaver* m_autosaver = nullptr;
    std::unique_ptr<input::InputRegistry> m_registry;
    input::InputRouter* m_router = nullptr;
    QList<QPointer<input::InputSource>> m_sources;
    input::FtirSource* m_ftir = nullptr;
    input::UsbDiscovery* m_usb = nullptr;
    bool m_usbStarted = false;
    CameraTableDialog* m_cameraDialog = nullptr;
    std::shared_ptr<const core::ColorConfig> m_color;
    QString m_display, m_view;
    TimelineDock* m_timeline = nullptr;
    FrameOperations* m_frames = nullptr;
    OnionSkinCache* m_onion = nullptr;
    OnionSkinDock* m_onionDock = nullptr;
    FlipbookCache* m_flipCache = nullptr;
    FlipbookPlayer* m_player = nullptr;
    GuidesDock* m_guides = nullptr;
    RippleRunner* m_ripple = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_displayMenu = nullptr;
    QLabel* m_sizeLabel = nullptr;
    QLabel* m_zoomLabel = nullptr;
    QLabel* m_rateLabel = nullptr;
    QLabel* m_backendLabel = nullptr;
    QLabel* m_recordLabel = nullptr;
    QLabel* m_frameLabel = nullptr;
    QLabel* m_dryingLabel = nullptr;
    QString m_recoveredOrigin;     // the file recovered work was autosaved for (Save As offers it)
    QString m_flipWaitMessage;     // on the status bar while the flipbook waits for a frame
    bool m_closeAfterSave = false; // a close waits for the save in flight, then asks again
    bool m_closeAfterLoad = false; // a close cancelled the load in flight and waits for it
    bool m_recoveredUnsaved = false;
    std::function<void()> m_afterSave; // put off by the prompt's Save: runs when that save succeeds
    QString m_queuedSave;              // a save asked for while another ran
    QPointer<core::Project> m_queuedSaveProject;
};

} // namespace ug::ui

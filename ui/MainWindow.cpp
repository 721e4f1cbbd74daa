#include "MainWindow.h"

#include "ExportDialog.h"

#include "BrushPresetDialog.h"
#include "CameraTableDialog.h"
#include "CanvasView.h"
#include "DryingDock.h"
#include "FlipbookCache.h"
#include "FlipbookPlayer.h"
#include "FrameOperations.h"
#include "GuidesDock.h"
#include "OnionSkinCache.h"
#include "OnionSkinDock.h"
#include "RippleRunner.h"
#include "TimelineDock.h"
#include "LayersDock.h"
#include "NewProjectDialog.h"
#include "PaintLibrary.h"
#include "PaintLibraryDock.h"
#include "PaletteDock.h"
#include "ProjectIo.h"
#include "ProjectSession.h"
#include "SimulationController.h"
#include "ToolsDock.h"
#include "UndoBudget.h"

#include <core/Autosaver.h>
#include <core/ColorConfig.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/commands/FrameCommands.h>
#include <core/commands/StructureCommands.h>
#include <input/InputRegistry.h>
#include <input/UsbDiscovery.h>
#include <ftir/FtirSource.h>
#include <input/InputRouter.h>
#include <input/InputSource.h>

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageReader>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QtPlugin>

#include <utility>

// The pointer input plugins, built static; see ui/CMakeLists.txt.
Q_IMPORT_PLUGIN(MousePlugin)
Q_IMPORT_PLUGIN(TabletPlugin)
Q_IMPORT_PLUGIN(TouchPlugin)
Q_IMPORT_PLUGIN(FtirPlugin)

namespace ug::ui {

namespace {
constexpr int kStateVersion = 1;
constexpr int kMaxRecent = 8;
const QString kFileFilter()
{
    return QCoreApplication::translate("ug::ui::MainWindow", "Underglass projects (*.ugproj)");
}
} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_session(new ProjectSession(this)), m_library(std::make_unique<PaintLibrary>())
{
    setObjectName(QStringLiteral("MainWindow"));
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
    m_canvas = new CanvasView(this);
    setCentralWidget(m_canvas);
    m_sim = new SimulationController(m_session, this);
    m_budget = new UndoBudget(this);
    // Said, not done behind the artist's back: steps that can no longer be undone.
    connect(m_budget, &UndoBudget::trimmed, this, [this](int dropped) {
        statusBar()->showMessage(tr("The undo history reached its %1 MiB budget (Edit > Undo Memory Budget): "
                                    "the oldest %n step(s) can no longer be undone",
                                    nullptr, dropped)
                                     .arg(m_budget->budgetBytes() >> 20),
                                 20000);
    });
    m_io = new ProjectIo(this, this);
    m_autosaver = new core::Autosaver(this);
    // Not while the project is being saved or opened: the same file, or a document on its way out.
    m_autosaver->setHoldWhile([this] { return m_io->isBusy(); });
    // The live frame's recording goes into the document it writes (a recovered project's
    // frames replay to what they show).
    m_autosaver->setBeforeSnapshot([this] { m_sim->storeRecording(); });
    connect(m_autosaver, &core::Autosaver::failed, this, [this](const QString& message) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(message), 15000);
        Q_EMIT ioFailed(message);
    });
    m_frames = new FrameOperations(m_session, m_sim, this);
    m_onion = new OnionSkinCache(m_session, m_sim, this);
    m_flipCache = new FlipbookCache(this);
    m_player = new FlipbookPlayer(this);
    m_ripple = new RippleRunner(m_session, m_sim, this);

    QString colorError;
    m_color = core::ColorConfig::load(&colorError);
    if (m_color && !m_color->sourceConversionError().isEmpty()) {
        // A config the canvas's pixels cannot be brought into shows nothing right.
        colorError = m_color->sourceConversionError();
        m_color = nullptr;
    }
    if (!m_color) {
        // Shown in the status bar below: the canvas and the export still need a config.
        m_color = core::ColorConfig::builtin();
        colorError = tr("%1; using the built-in configuration instead").arg(colorError);
    }
    if (m_color) {
        m_display = m_color->defaultDisplay();
        m_view = m_color->defaultView(m_display);
        m_sim->setColorConfig(m_color, m_display, m_view);
    }

    createDocks();
    m_timeline->setColorConfig(m_color, m_display, m_view);
    m_flipCache->setColorConfig(m_color, m_display, m_view);
    m_ripple->setColorConfig(m_color, m_display, m_view);
    createActions();
    createMenus();
    createStatusBar();

    // Input: every pointer plugin attaches to the canvas; contacts reach the simulation
    // through the router, the same path a recorded session replays through.
    m_registry = std::make_unique<input::InputRegistry>();
    m_router = new input::InputRouter(this);
    m_router->setSink(m_sim);
    for (const QString& id : {QStringLiteral("mouse"), QStringLiteral("tablet"), QStringLiteral("touch")}) {
        if (!m_registry->contains(id))
            continue;
        if (input::InputSource* s = m_registry->create(id, this)) {
            m_canvas->addInputSource(s);
            m_router->addSource(s);
            m_sources.append(s);
        }
    }

    // The camera table: made now, started from Input > Camera Table; its contacts take the
    // router's path like the pointers'. USB discovery offers and drops cameras as they come.
    if (m_registry->contains(QStringLiteral("ftir")))
        m_ftir = qobject_cast<input::FtirSource*>(m_registry->create(QStringLiteral("ftir"), this));
    if (m_ftir) {
        CameraTableDialog::restoreSettings(m_ftir);
        m_router->addSource(m_ftir);
        m_sources.append(m_ftir);
    }
    m_usb = new input::UsbDiscovery(this);
    connect(m_usb, &input::UsbDiscovery::deviceArrived, this, [this](const input::UsbDeviceInfo& d) {
        if (d.category == input::UsbDeviceInfo::Category::Camera && m_usbStarted)
            statusBar()->showMessage(tr("Camera '%1' connected: Input > Camera Table uses it").arg(d.displayName()), 6000);
    });
    connect(m_usb, &input::UsbDiscovery::deviceLeft, this, [this](const input::UsbDeviceInfo& d) {
        if (d.category != input::UsbDeviceInfo::Category::Camera)
            return;
        statusBar()->showMessage(tr("Camera '%1' disconnected").arg(d.displayName()), 6000);
        // A live table whose camera is gone stops now, rather than when its reads fail.
        if (m_ftir && m_ftir->isRunning() && m_ftir->videoFile().isEmpty() &&
            m_usb->devices(input::UsbDeviceInfo::Category::Camera).isEmpty())
            m_ftir->stop();
    });
    QTimer::singleShot(0, this, [this] {
        m_usb->start();
        m_usbStarted = true;
    });

    connect(m_sim, &SimulationController::imageReady, this, [this] {
        if (!m_player->isPlaying()) // the flipbook owns the view while it plays
            m_canvas->setImage(m_sim->latestImage());
    });
    connect(m_sim, &SimulationController::rateChanged, this, &MainWindow::updateStatus);
    connect(m_sim, &SimulationController::backendChanged, this, &MainWindow::showBackend);
    connect(m_sim, &SimulationController::warning, this,
            [this](const QString& w) { statusBar()->showMessage(w, 4000); });
    connect(m_sim, &SimulationController::sessionRecordingStopped, this, [this](const QString& path, const QString& why) {
        updateRecordingUi();
        notify(tr("Record Session"), tr("The session recording stopped: %1.\nEverything up to there is in %2.")
                                          .arg(why, QDir::toNativeSeparators(path)));
    });
    connect(m_canvas, &CanvasView::viewChanged, this, &MainWindow::updateStatus);
    connect(m_session, &ProjectSession::projectChanged, this, &MainWindow::connectProject);
    connect(m_session, &ProjectSession::currentFrameChanged, this, [this] {
        updateStatus();
        updateReference();
        // Scrubbing: show the frame at once from the flipbook cache while the live
        // simulation loads it. The cache follows the current shot (and keeps its images
        // while the shot stays the same), before it is asked for the frame.
        if (m_session->project())
            m_flipCache->setProject(m_session->project(), m_session->shotId());
        const QImage cached = m_flipCache->image(m_session->frameIndex());
        if (!cached.isNull() && !m_player->isPlaying())
            m_canvas->setImage(std::make_shared<const QImage>(cached));
    });
    connect(m_player, &FlipbookPlayer::frameDue, this, &MainWindow::showFlipFrame);
    // A frame not composited yet is waited for, so that each frame is seen for its whole
    // exposure even while the cache fills; the status bar says why playback stands still.
    // A frame the cache dropped since the play began (its paint changed, the cache was
    // cleared) is asked for again; one that cannot be composited stops the play.
    m_player->setReady([this](int frameIndex) {
        if (m_flipCache->contains(frameIndex))
            return true;
        m_flipCache->request(frameIndex);
        return false;
    });
    connect(m_flipCache, &FlipbookCache::frameFailed, this, [this](int frameIndex, const QString& message) {
        const auto [first, last] = m_timeline->flipRange();
        if (!m_player->isPlaying() || frameIndex < first || frameIndex > last)
            return; // a render left over from an earlier play, or another range
        m_player->stop();
        statusBar()->showMessage(tr("The flipbook stopped: drawing %1 could not be composited: %2")
                                     .arg(frameIndex + 1)
                                     .arg(message),
                                 10000);
    });
    connect(m_flipCache, &FlipbookCache::frameCached, m_player, [this](int frameIndex) {
        if (frameIndex == m_player->awaitedFrame())
            m_player->tick();
    });
    connect(m_player, &FlipbookPlayer::waiting, this, [this](int frameIndex) {
        const QString previous = std::exchange(m_flipWaitMessage, QString());
        if (frameIndex >= 0) {
            m_flipWaitMessage = tr("Flipbook waits for drawing %1 to be composited").arg(frameIndex + 1);
            statusBar()->showMessage(m_flipWaitMessage);
        } else if (!previous.isEmpty() && statusBar()->currentMessage() == previous) {
            statusBar()->clearMessage();
        }
    });
    // Painting, or a change of the frames, ends the flipbook: the stroke lands where it is seen,
    // and a play never shows frames that are no longer there.
    connect(m_sim, &SimulationController::contactStarted, this, [this] {
        if (m_player->isPlaying())
            toggleFlip();
    });
    connect(m_player, &FlipbookPlayer::stopped, this, [this] {
        action(QStringLiteral("actionFlip"))->setChecked(false);
        m_timeline->setPlayhead(-1);
        m_canvas->setImage(m_sim->latestImage());
    });
    connect(m_frames, &FrameOperations::timeFrozen, this,
            [this] { action(QStringLiteral("actionPauseSimulation"))->setChecked(true); });
    connect(m_frames, &FrameOperations::message, this, [this](const QString& m) { statusBar()->showMessage(m, 3000); });
    connect(m_sim, &SimulationController::rehearsalChanged, this, [this](bool on) {
        action(QStringLiteral("actionRehearse"))->setChecked(on);
        action(QStringLiteral("actionKeepRehearsal"))->setEnabled(on);
        action(QStringLiteral("actionDiscardRehearsal"))->setEnabled(on);
        statusBar()->showMessage(on ? tr("Rehearsing: strokes are not kept until you choose Keep") : QString(), on ? 0 : 1);
    });
    connect(m_session, &ProjectSession::activeLayerChanged, this, &MainWindow::updateMaskOverlay);
    connect(m_tools, &ToolsDock::activeToolChanged, this, [this](core::ToolId t) {
        m_sim->setActiveTool(t);
        m_canvas->setFootprint(m_tools->settings(t).sizeMm, m_tools->settings(t).hardness);
    });
    connect(m_tools, &ToolsDock::settingsChanged, this, [this](core::ToolId t, const core::ToolSettings& s) {
        m_sim->setToolSettings(t, s);
        if (t == m_tools->activeTool())
            m_canvas->setFootprint(s.sizeMm, s.hardness);
    });
    connect(m_palette, &PaletteDock::pigmentSelected, m_tools, &ToolsDock::setPigment);
    connect(m_tools, &ToolsDock::activeBrushChanged, m_sim, &SimulationController::setActiveBrush);
    connect(m_tools, &ToolsDock::keepBrushLoadChanged, m_sim, &SimulationController::setKeepBrushLoad);
    connect(m_tools, &ToolsDock::reloadBrushRequested, this, [this] {
        m_sim->reloadBrush();
        statusBar()->showMessage(tr("The brush is loaded again from the palette"), 2500);
    });
    connect(m_tools, &ToolsDock::cleanBrushRequested, this, [this] {
        m_sim->cleanBrush();
        statusBar()->showMessage(tr("The brush is clean: the next stroke carries water only"), 2500);
    });
    connect(m_tools, &ToolsDock::editBrushesRequested, this, &MainWindow::editBrushes);
    connect(m_layers, &LayersDock::maskToolRequested, this, [this](bool erase) {
        m_tools->setActiveTool(erase ? core::ToolId::MaskEraser : core::ToolId::MaskBrush);
        action(QStringLiteral("actionShowMask"))->setChecked(true);
    });
    // The dock's "Show" box and View > Show Mask Overlay are one setting: each follows the other.
    connect(m_layers, &LayersDock::maskOverlayToggled, action(QStringLiteral("actionShowMask")),
            &QAction::setChecked);
    connect(m_drying, &DryingDock::dryNowRequested, m_sim, &SimulationController::dryNow);
    connect(m_drying, &DryingDock::statusChanged, this, &MainWindow::updateStatus);
    connect(m_io, &ProjectIo::saved, this, [this](const QString& path, const core::ProjectStore::Result& r) {
        if (!r.ok) {
            // What waited for this save waits no more: the user stays on this project.
            const bool putOff = bool(m_afterSave);
            m_afterSave = nullptr;
            m_queuedSave.clear();
            m_queuedSaveProject = nullptr;
            m_closeAfterSave = false;
            if (!r.cancelled) {
                QMessageBox::warning(this, tr("Save failed"), r.error);
                Q_EMIT ioFailed(r.error);
                if (putOff)
                    statusBar()->showMessage(tr("Not saved: the project stays open."), 5000);
            } else {
                statusBar()->showMessage(
                    putOff ? tr("Save cancelled: the project stays open, and the file on disk is as it was.")
                           : tr("Save cancelled; the file on disk is as it was."),
                    5000);
            }
            return;
        }
        m_recoveredUnsaved = false;
        m_recoveredOrigin.clear();
        // (The save of a project that another replaced meanwhile says nothing of this one.)
        if (m_io->savedProject() == m_session->project())
            m_autosaver->fileSaved(m_io->savedRevision());
        addRecentFile(path);
        updateTitle();
        statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 3000);
        Q_EMIT projectSaved(path);
        // A save asked for during this one holds later edits: the close or the put-off action
        // waits for it too. (It starts from the event loop, not inside the worker's signal.)
        if (!m_queuedSave.isEmpty())
            QTimer::singleShot(0, this, &MainWindow::startQueuedSave);
        else
            continueAfterSave();
    });
    connect(m_io, &ProjectIo::loaded, this,
            [this](const QString& path, core::Project* project, const core::ProjectStore::Result& r) {
                if (m_closeAfterLoad) {
                    m_closeAfterLoad = false;
                    QTimer::singleShot(0, this, &QWidget::close);
                }
                if (!r.ok || !project) {
                    delete project;
                    if (!r.cancelled) {
                        QMessageBox::warning(this, tr("Cannot open"), r.error);
                        Q_EMIT ioFailed(r.error);
                    }
                    return;
                }
                setProject(std::unique_ptr<core::Project>(project));
                addRecentFile(path);
                statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 3000);
                Q_EMIT projectOpened(path);
                // Changes to this file that a session which did not close normally autosaved:
                // offered now, not only when Underglass starts without a file.
                const QString opened = QFileInfo(path).absoluteFilePath();
                for (const QString& copy : core::Autosaver::recoverableFiles())
                    if (core::Autosaver::originOf(copy) == opened) {
                        QTimer::singleShot(0, this, [this, copy] { offerCopy(copy, 0, true); });
                        break;
                    }
            });

    QSettings settings;
    m_budget->setBudgetBytes(std::size_t(settings.value(QStringLiteral("undo/budgetMB"), 1024).toLongLong()) << 20);
    m_autosaver->setIntervalSeconds(settings.value(QStringLiteral("autosave/seconds"), 120).toInt());
    m_tools->restoreSettings();
    SimulationController::BackendChoice choice = SimulationController::BackendChoice::Auto;
    SimulationController::choiceFromKey(settings.value(QStringLiteral("simulation/backend"), QStringLiteral("auto")).toString(), choice);
    setBackendChoice(choice);
    m_sim->setActiveTool(m_tools->activeTool());
    m_sim->setActiveBrush(m_tools->activeBrush());
    m_sim->setKeepBrushLoad(m_tools->keepBrushLoad());
    for (int t = 0; t < core::kToolCount; ++t)
        m_sim->setToolSettings(core::ToolId(t), m_tools->settings(core::ToolId(t)));
    m_canvas->setFootprint(m_tools->settings(m_tools->activeTool()).sizeMm,
                           m_tools->settings(m_tools->activeTool()).hardness);
    // First start: fill the screen (a window manager may still maximize it its own way).
    if (!restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray())) {
        const QScreen* s = QGuiApplication::primaryScreen();
        resize(s ? s->availableGeometry().size() : QSize(1500, 920));
    }
    if (!restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray(), kStateVersion))
        resizeDocks({m_timeline}, {240}, Qt::Vertical); // first start: the canvas keeps the height
    updateRecentMenu();
    newDefaultProject();
    if (!colorError.isEmpty())
        statusBar()->showMessage(tr("Colour configuration: %1").arg(colorError), 20000);
}

MainWindow::~MainWindow()
{
    m_io->waitForFinished();
    m_autosaver->cancelAndWait();
    // The worker thread goes before the project it reads from.
    delete m_sim;
    m_sim = nullptr;
}

QList<input::InputSource*> MainWindow::inputSources() const
{
    QList<input::InputSource*> out;
    for (const auto& s : m_sources)
        if (s)
            out << s.data();
    return out;
}

QAction* MainWindow::action(const QString& objectName) const
{
    return findChild<QAction*>(objectName);
}

bool MainWindow::isFlipping() const
{
    return m_player->isPlaying();
}

// --- construction -------------------------------------------------------------------------

QAction* MainWindow::makeAction(const QString& name, const QString& text, const QKeySequence& key)
{
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    if (!key.isEmpty())
        a->setShortcut(key);
    a->setShortcutContext(Qt::WindowShortcut);
    addAction(a);
    return a;
}

void MainWindow::createDocks()
{
    m_tools = new ToolsDock(this);
    m_palette = new PaletteDock(m_session, this);
    m_layers = new LayersDock(m_session, this);
    m_drying = new DryingDock(m_session, this);
    m_libraryDock = new PaintLibraryDock(m_session, m_library.get(), m_sim, this);
    auto* history = new QDockWidget(tr("History"), this);
    history->setObjectName(QStringLiteral("HistoryDock"));
    m_history = new QUndoView(history);
    m_history->setObjectName(QStringLiteral("historyView"));
    m_history->setEmptyLabel(tr("<opened>"));
    history->setWidget(m_history);
    m_history->installEventFilter(this);
    m_history->viewport()->installEventFilter(this);

    addDockWidget(Qt::LeftDockWidgetArea, m_tools);
    addDockWidget(Qt::LeftDockWidgetArea, m_palette);
    addDockWidget(Qt::RightDockWidgetArea, m_layers);
    addDockWidget(Qt::RightDockWidgetArea, m_drying);
    addDockWidget(Qt::RightDockWidgetArea, history);
    tabifyDockWidget(history, m_libraryDock);
    m_timeline = new TimelineDock(m_session, this);
    // The side docks keep the full height; the timeline sits under the canvas only.
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
    addDockWidget(Qt::BottomDockWidgetArea, m_timeline);
    m_onionDock = new OnionSkinDock(m_onion, this);
    m_guides = new GuidesDock(m_session, m_canvas, this);
    // Beside the timeline they belong to (a tab each), where their width costs no column.
    addDockWidget(Qt::BottomDockWidgetArea, m_onionDock);
    addDockWidget(Qt::BottomDockWidgetArea, m_guides);
    tabifyDockWidget(m_timeline, m_onionDock);
    tabifyDockWidget(m_onionDock, m_guides);
    history->raise();
    m_timeline->raise();
    connect(m_libraryDock, &PaintLibraryDock::message, this,
            [this](const QString& m) { statusBar()->showMessage(m, 3000); });
}

void MainWindow::createActions()
{
    // File
    connect(makeAction(QStringLiteral("actionNew"), tr("&New\u2026"), QKeySequence::New), &QAction::triggered, this,
            &MainWindow::fileNew);
    connect(makeAction(QStringLiteral("actionOpen"), tr("&Open\u2026"), QKeySequence::Open), &QAction::triggered,
            this, &MainWindow::fileOpen);
    connect(makeAction(QStringLiteral("actionSave"), tr("&Save"), QKeySequence::Save), &QAction::triggered, this,
            &MainWindow::fileSave);
    connect(makeAction(QStringLiteral("actionSaveAs"), tr("Save &As\u2026"), QKeySequence::SaveAs),
            &QAction::triggered, this, &MainWindow::fileSaveAs);
    connect(makeAction(QStringLiteral("actionExport"), tr("&Export Image Sequence\u2026"), QKeySequence(tr("Ctrl+E"))),
            &QAction::triggered, this, &MainWindow::exportSequence);
    connect(makeAction(QStringLiteral("actionImportReference"), tr("Import &Reference Image\u2026")),
            &QAction::triggered, this, &MainWindow::importReference);
    connect(makeAction(QStringLiteral("actionCameraTable"), tr("Camera &Table…")), &QAction::triggered, this,
            &MainWindow::showCameraTable);
    QAction* rec = makeAction(QStringLiteral("actionRecordSession"), tr("Record &Session…"));
    rec->setCheckable(true);
    rec->setToolTip(tr("Record everything you do from this frame on into a session file that "
                       "underglass-cli replay turns back into the same project"));
    connect(rec, &QAction::triggered, this, &MainWindow::toggleSessionRecording);
    connect(makeAction(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit), &QAction::triggered, this,
            &QWidget::close);

    // Edit
    QAction* undo = makeAction(QStringLiteral("actionUndo"), tr("&Undo"), QKeySequence::Undo);
    QAction* redo = makeAction(QStringLiteral("actionRedo"), tr("&Redo"), QKeySequence::Redo);
    // Not during a stroke: the stroke in progress began from the canvas the undo would replace,
    // and would bring the undone paint back when it ends.
    auto strokeInProgress = [this] {
        if (!m_sim->isStrokeActive())
            return false;
        statusBar()->showMessage(tr("Finish the stroke before undoing or redoing"), 4000);
        return true;
    };
    connect(undo, &QAction::triggered, this, [this, strokeInProgress] {
        if (!m_session->project() || strokeInProgress())
            return;
        m_sim->storeRecording(); // an undone insert takes the recorded frame away with its recording
        m_session->project()->undoStack()->undo();
    });
    connect(redo, &QAction::triggered, this, [this, strokeInProgress] {
        if (!m_session->project() || strokeInProgress())
            return;
        m_sim->storeRecording();
        m_session->project()->undoStack()->redo();
    });
    connect(makeAction(QStringLiteral("actionUndoBudget"), tr("Undo &Memory Budget\u2026")), &QAction::triggered,
            this, &MainWindow::setUndoBudgetDialog);
    connect(makeAction(QStringLiteral("actionAutosave"), tr("&Autosave Interval\u2026")), &QAction::triggered, this,
            &MainWindow::setAutosaveDialog);

    // View
    connect(makeAction(QStringLiteral("actionZoomIn"), tr("Zoom &In"), QKeySequence::ZoomIn), &QAction::triggered,
            m_canvas, &CanvasView::zoomIn);
    connect(makeAction(QStringLiteral("actionZoomOut"), tr("Zoom &Out"), QKeySequence::ZoomOut),
            &QAction::triggered, m_canvas, &CanvasView::zoomOut);
    connect(makeAction(QStringLiteral("actionFit"), tr("&Fit Canvas"), QKeySequence(Qt::CTRL | Qt::Key_0)),
            &QAction::triggered, m_canvas, &CanvasView::fitToView);
    connect(makeAction(QStringLiteral("actionZoom100"), tr("Actual &Size"), QKeySequence(Qt::CTRL | Qt::Key_1)),
            &QAction::triggered, this, [this] { m_canvas->setZoom(1.0); });
    connect(makeAction(QStringLiteral("actionRotateLeft"), tr("Rotate &Left"), QKeySequence(Qt::CTRL | Qt::Key_BracketLeft)),
            &QAction::triggered, this, [this] { m_canvas->setRotationDeg(m_canvas->rotationDeg() - 15.0); });
    connect(makeAction(QStringLiteral("actionRotateRight"), tr("Rotate &Right"),
                       QKeySequence(Qt::CTRL | Qt::Key_BracketRight)),
            &QAction::triggered, this, [this] { m_canvas->setRotationDeg(m_canvas->rotationDeg() + 15.0); });
    connect(makeAction(QStringLiteral("actionResetRotation"), tr("Reset R&otation")), &QAction::triggered, m_canvas,
            &CanvasView::resetRotation);
    QAction* mask = makeAction(QStringLiteral("actionShowMask"), tr("Show &Mask Overlay"));
    mask->setCheckable(true);
    mask->setChecked(true);
    connect(mask, &QAction::toggled, this, [this](bool on) {
        m_canvas->setMaskOverlayVisible(on);
        m_layers->setMaskOverlayShown(on);
    });
    QAction* ref = makeAction(QStringLiteral("actionShowReference"), tr("Show R&eference Image"));
    ref->setCheckable(true);
    ref->setChecked(true);
    connect(ref, &QAction::toggled, m_canvas, &CanvasView::setReferenceVisible);
    QAction* above = makeAction(QStringLiteral("actionReferenceAbove"), tr("Reference &Above Paint"));
    above->setCheckable(true);
    connect(above, &QAction::triggered, this, &MainWindow::toggleReferenceAbove);
    connect(makeAction(QStringLiteral("actionReferenceOpacity"), tr("Reference O&pacity\u2026")),
            &QAction::triggered, this, &MainWindow::setReferenceOpacity);
    QAction* full = makeAction(QStringLiteral("actionFullScreen"), tr("F&ull Screen"), QKeySequence::FullScreen);
    full->setCheckable(true);
    connect(full, &QAction::toggled, this, [this](bool on) { on ? showFullScreen() : showNormal(); });

    // Canvas
    QAction* pause = makeAction(QStringLiteral("actionPauseSimulation"), tr("&Pause Simulation"),
                                QKeySequence(Qt::Key_P));
    pause->setCheckable(true);
    connect(pause, &QAction::toggled, this, [this](bool on) {
        m_sim->setRunning(!on);
        updateStatus();
    });
    connect(makeAction(QStringLiteral("actionDryNow"), tr("&Dry Now"), QKeySequence(Qt::CTRL | Qt::Key_D)),
            &QAction::triggered, m_sim, &SimulationController::dryNow);
    QAction* pauseDrying = makeAction(QStringLiteral("actionPauseDrying"), tr("Pause Dr&ying"));
    pauseDrying->setCheckable(true);
    connect(pauseDrying, &QAction::triggered, m_drying, &DryingDock::setPaused);
    connect(makeAction(QStringLiteral("actionBiggerTool"), tr("&Bigger Tool"), QKeySequence(Qt::Key_BracketRight)),
            &QAction::triggered, this, [this] { m_tools->scaleSize(1.2); });
    connect(makeAction(QStringLiteral("actionSmallerTool"), tr("&Smaller Tool"), QKeySequence(Qt::Key_BracketLeft)),
            &QAction::triggered, this, [this] { m_tools->scaleSize(1.0 / 1.2); });

    // Layer
    connect(makeAction(QStringLiteral("actionAddLayer"), tr("&New Layer"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N)),
            &QAction::triggered, m_layers, &LayersDock::addLayer);
    connect(makeAction(QStringLiteral("actionDuplicateLayer"), tr("&Duplicate Layer"), QKeySequence(Qt::CTRL | Qt::Key_J)),
            &QAction::triggered, m_layers, &LayersDock::duplicateLayer);
    connect(makeAction(QStringLiteral("actionRemoveLayer"), tr("De&lete Layer")), &QAction::triggered, m_layers,
            &LayersDock::removeLayer);
    connect(makeAction(QStringLiteral("actionRaiseLayer"), tr("Move Layer &Up"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_BracketRight)),
            &QAction::triggered, this, [this] { m_layers->moveLayer(+1); });
    connect(makeAction(QStringLiteral("actionLowerLayer"), tr("Move Layer Do&wn"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_BracketLeft)),
            &QAction::triggered, this, [this] { m_layers->moveLayer(-1); });
    connect(makeAction(QStringLiteral("actionLockLayer"), tr("&Lock / Unlock Layer")), &QAction::triggered, m_layers,
            &LayersDock::toggleLock);
    connect(makeAction(QStringLiteral("actionHideLayer"), tr("&Hide / Show Layer")), &QAction::triggered, m_layers,
            &LayersDock::toggleVisible);
    connect(makeAction(QStringLiteral("actionPaintMask"), tr("&Paint Mask")), &QAction::triggered, this,
            [this] { m_tools->setActiveTool(core::ToolId::MaskBrush); });
    connect(makeAction(QStringLiteral("actionEraseMask"), tr("&Erase Mask")), &QAction::triggered, this,
            [this] { m_tools->setActiveTool(core::ToolId::MaskEraser); });
    connect(makeAction(QStringLiteral("actionInvertMask"), tr("&Invert Mask")), &QAction::triggered, m_layers,
            &LayersDock::invertMask);
    QAction* maskOn = makeAction(QStringLiteral("actionEnableMask"), tr("E&nable Mask"));
    connect(maskOn, &QAction::triggered, this, [this] {
        const core::Layer* l = m_session->activeLayer();
        m_layers->setMaskEnabled(!(l && l->maskEnabled));
    });
    connect(makeAction(QStringLiteral("actionClearMask"), tr("&Clear Mask")), &QAction::triggered, m_layers,
            &LayersDock::clearMask);

    // Frame
    connect(makeAction(QStringLiteral("actionPreviousFrame"), tr("&Previous Frame"), QKeySequence(Qt::Key_Comma)),
            &QAction::triggered, this, [this] { stepFrame(-1); });
    connect(makeAction(QStringLiteral("actionNextFrame"), tr("&Next Frame"), QKeySequence(Qt::Key_Period)),
            &QAction::triggered, this, [this] { stepFrame(+1); });
    connect(makeAction(QStringLiteral("actionNewFrame"), tr("New Frame from &This One"), QKeySequence(Qt::Key_N)),
            &QAction::triggered, this, [this] { newFrame(true); });
    connect(makeAction(QStringLiteral("actionBlankFrame"), tr("New &Blank Frame"), QKeySequence(Qt::SHIFT | Qt::Key_N)),
            &QAction::triggered, this, [this] { newFrame(false); });
    connect(makeAction(QStringLiteral("actionInsertFrame"), tr("&Insert Blank Frame Before"), QKeySequence(Qt::Key_Insert)),
            &QAction::triggered, m_frames, &FrameOperations::insertBlankFrame);
    connect(makeAction(QStringLiteral("actionDuplicateFrame"), tr("D&uplicate Frame"), QKeySequence(Qt::SHIFT | Qt::Key_D)),
            &QAction::triggered, m_frames, &FrameOperations::duplicateFrame);
    connect(makeAction(QStringLiteral("actionDeleteFrame"), tr("&Delete Frame"), QKeySequence(Qt::CTRL | Qt::Key_Delete)),
            &QAction::triggered, this, &MainWindow::deleteFrame);
    connect(makeAction(QStringLiteral("actionMoveFrameLeft"), tr("Move Frame &Earlier"), QKeySequence(Qt::ALT | Qt::Key_Comma)),
            &QAction::triggered, this, [this] { m_frames->moveFrame(-1); });
    connect(makeAction(QStringLiteral("actionMoveFrameRight"), tr("Move Frame &Later"), QKeySequence(Qt::ALT | Qt::Key_Period)),
            &QAction::triggered, this, [this] { m_frames->moveFrame(+1); });
    connect(makeAction(QStringLiteral("actionHoldFrame"), tr("&Hold\u2026"), QKeySequence(Qt::Key_H)), &QAction::triggered,
            this, [this] {
                const core::Frame* f = m_session->project() ? m_session->project()->frame(m_session->shotId(), m_session->frameId()) : nullptr;
                if (!f)
                    return;
                bool ok = false;
                const int n = QInputDialog::getInt(this, tr("Hold"), tr("Expose this drawing for (frames)"), f->hold, 1, 1000, 1, &ok);
                if (ok)
                    m_frames->setHold(n);
            });
    connect(makeAction(QStringLiteral("actionToggleKey"), tr("&Keyframe"), QKeySequence(Qt::Key_K)), &QAction::triggered,
            m_frames, &FrameOperations::toggleKey);
    connect(makeAction(QStringLiteral("actionKeyLabel"), tr("Key &Label\u2026"), QKeySequence(Qt::SHIFT | Qt::Key_K)),
            &QAction::triggered, this, [this] {
                const core::Frame* f = m_session->project() ? m_session->project()->frame(m_session->shotId(), m_session->frameId()) : nullptr;
                if (!f)
                    return;
                bool ok = false;
                const QString label = QInputDialog::getText(this, tr("Key pose"), tr("Label"), QLineEdit::Normal, f->keyLabel, &ok);
                if (ok)
                    m_frames->setKeyLabel(label);
            });
    connect(makeAction(QStringLiteral("actionPreviousKey"), tr("Pre&vious Keyframe"), QKeySequence(Qt::CTRL | Qt::Key_Comma)),
            &QAction::triggered, this, [this] { m_frames->jumpToKey(-1); });
    connect(makeAction(QStringLiteral("actionNextKey"), tr("Next Ke&yframe"), QKeySequence(Qt::CTRL | Qt::Key_Period)),
            &QAction::triggered, this, [this] { m_frames->jumpToKey(+1); });
    QAction* freeze = makeAction(QStringLiteral("actionFreezeTime"), tr("&Freeze Time on New Frame"));
    freeze->setCheckable(true);
    freeze->setToolTip(tr("Pause the simulation when a new frame is made, instead of letting wet paint dry on"));
    connect(freeze, &QAction::toggled, m_frames, &FrameOperations::setFreezeTimeOnNewFrame);
    connect(makeAction(QStringLiteral("actionRerunForward"), tr("&Re-run Forward"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R)),
            &QAction::triggered, this, [this] { m_ripple->run(); });
    QAction* rehearse = makeAction(QStringLiteral("actionRehearse"), tr("Re&hearse"), QKeySequence(Qt::Key_R));
    rehearse->setCheckable(true);
    rehearse->setToolTip(tr("Try pushes on a scratch copy of this frame, then keep or discard them"));
    connect(rehearse, &QAction::triggered, this, [this](bool on) {
        if (on)
            m_sim->startRehearsal();
        else
            m_sim->discardRehearsal();
    });
    QAction* keep = makeAction(QStringLiteral("actionKeepRehearsal"), tr("&Keep Rehearsal"), QKeySequence(Qt::SHIFT | Qt::Key_R));
    keep->setEnabled(false);
    connect(keep, &QAction::triggered, this, [this] { m_sim->keepRehearsal(); });
    QAction* discard = makeAction(QStringLiteral("actionDiscardRehearsal"), tr("D&iscard Rehearsal"), QKeySequence(Qt::ALT | Qt::Key_R));
    discard->setEnabled(false);
    connect(discard, &QAction::triggered, this, [this] { m_sim->discardRehearsal(); });
    QAction* onion = makeAction(QStringLiteral("actionOnionSkin"), tr("&Onion Skin"), QKeySequence(Qt::Key_O));
    onion->setCheckable(true);
    connect(onion, &QAction::toggled, m_onion, &OnionSkinCache::setEnabled);
    connect(m_onion, &OnionSkinCache::settingsChanged, onion,
            [onion](const core::OnionSkinSettings& s) { onion->setChecked(s.enabled); });
    QAction* flip = makeAction(QStringLiteral("actionFlip"), tr("&Flip"), QKeySequence(Qt::Key_Space));
    flip->setCheckable(true);
    flip->setToolTip(tr("Flip through the shot's frames at the project's frame rate"));
    connect(flip, &QAction::triggered, this, &MainWindow::toggleFlip);

    // Help
    connect(makeAction(QStringLiteral("actionShortcuts"), tr("&Keyboard Shortcuts"), QKeySequence::HelpContents),
            &QAction::triggered, this, &MainWindow::showShortcuts);
    connect(makeAction(QStringLiteral("actionAbout"), tr("&About Underglass")), &QAction::triggered, this,
            &MainWindow::about);
}

void MainWindow::createMenus()
{
    auto add = [this](QMenu* m, const char* name) { m->addAction(action(QLatin1String(name))); };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    add(file, "actionNew");
    add(file, "actionOpen");
    m_recentMenu = file->addMenu(tr("Open &Recent"));
    m_recentMenu->setObjectName(QStringLiteral("menuRecent"));
    file->addSeparator();
    add(file, "actionSave");
    add(file, "actionSaveAs");
    file->addSeparator();
    add(file, "actionExport");
    add(file, "actionImportReference");
    add(file, "actionRecordSession");
    file->addSeparator();
    add(file, "actionQuit");

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    add(edit, "actionUndo");
    add(edit, "actionRedo");
    edit->addSeparator();
    add(edit, "actionUndoBudget");
    add(edit, "actionAutosave");

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    for (const char* a : {"actionZoomIn", "actionZoomOut", "actionFit", "actionZoom100"})
        add(m_viewMenu, a);
    m_viewMenu->addSeparator();
    for (const char* a : {"actionRotateLeft", "actionRotateRight", "actionResetRotation"})
        add(m_viewMenu, a);
    m_viewMenu->addSeparator();
    for (const char* a : {"actionShowMask", "actionShowReference", "actionReferenceAbove", "actionReferenceOpacity"})
        add(m_viewMenu, a);
    m_viewMenu->addSeparator();
    m_displayMenu = m_viewMenu->addMenu(tr("&Display Transform"));
    if (m_color) {
        auto* group = new QActionGroup(this);
        for (const QString& display : m_color->displays()) {
            for (const QString& view : m_color->views(display)) {
                QAction* a = m_displayMenu->addAction(tr("%1 \u2014 %2").arg(display, view));
                a->setCheckable(true);
                a->setChecked(display == m_display && view == m_view);
                group->addAction(a);
                connect(a, &QAction::triggered, this, [this, display, view] { setDisplayView(display, view); });
            }
        }
    }
    QMenu* docks = m_viewMenu->addMenu(tr("D&ocks"));
    for (QDockWidget* d : findChildren<QDockWidget*>())
        docks->addAction(d->toggleViewAction());
    add(m_viewMenu, "actionFullScreen");

    QMenu* canvas = menuBar()->addMenu(tr("&Canvas"));
    for (const char* a : {"actionPauseSimulation", "actionDryNow", "actionPauseDrying"})
        add(canvas, a);
    QMenu* backend = canvas->addMenu(tr("Simulation &Backend"));
    backend->setObjectName(QStringLiteral("menuBackend"));
    auto* group = new QActionGroup(this);
    using Choice = SimulationController::BackendChoice;
    for (auto [choice, text, tip] :
         {std::tuple{Choice::Auto, tr("&Automatic"), tr("The GPU when it is a real one, else the CPU")},
          std::tuple{Choice::Cpu, tr("&CPU (reference)"), tr("The reference simulator on the processor's cores")},
          std::tuple{Choice::Gl, tr("&GPU (OpenGL compute)"), tr("OpenGL 4.3 compute shaders, even on a software renderer")}}) {
        QAction* a = backend->addAction(text);
        a->setObjectName(QStringLiteral("actionBackend-%1").arg(SimulationController::choiceKey(choice)));
        a->setToolTip(tip);
        a->setCheckable(true);
        a->setChecked(choice == m_sim->backendChoice());
        group->addAction(a);
        connect(a, &QAction::triggered, this, [this, choice = choice] {
            setBackendChoice(choice);
            if (m_sim->backendChoice() == choice)
                QSettings().setValue(QStringLiteral("simulation/backend"), SimulationController::choiceKey(choice));
        });
    }
    canvas->addSeparator();
    add(canvas, "actionBiggerTool");
    add(canvas, "actionSmallerTool");

    QMenu* layer = menuBar()->addMenu(tr("&Layer"));
    for (const char* a : {"actionAddLayer", "actionDuplicateLayer", "actionRemoveLayer", "actionRaiseLayer",
                          "actionLowerLayer", "actionLockLayer", "actionHideLayer"})
        add(layer, a);
    QMenu* mask = layer->addMenu(tr("&Mask"));
    for (const char* a : {"actionPaintMask", "actionEraseMask", "actionInvertMask", "actionEnableMask", "actionClearMask"})
        add(mask, a);

    QMenu* frame = menuBar()->addMenu(tr("F&rame"));
    for (const char* a : {"actionPreviousFrame", "actionNextFrame", "actionFlip"})
        add(frame, a);
    frame->addSeparator();
    for (const char* a : {"actionNewFrame", "actionBlankFrame", "actionInsertFrame", "actionDuplicateFrame",
                          "actionDeleteFrame", "actionMoveFrameLeft", "actionMoveFrameRight", "actionHoldFrame"})
        add(frame, a);
    frame->addSeparator();
    for (const char* a : {"actionToggleKey", "actionKeyLabel", "actionPreviousKey", "actionNextKey"})
        add(frame, a);
    frame->addSeparator();
    for (const char* a : {"actionOnionSkin", "actionFreezeTime", "actionRerunForward"})
        add(frame, a);
    frame->addSeparator();
    for (const char* a : {"actionRehearse", "actionKeepRehearsal", "actionDiscardRehearsal"})
        add(frame, a);
    QList<QAction*> context;
    for (const char* a : {"actionNewFrame", "actionBlankFrame", "actionInsertFrame", "actionDuplicateFrame",
                          "actionDeleteFrame", "", "actionMoveFrameLeft", "actionMoveFrameRight", "actionHoldFrame", "",
                          "actionToggleKey", "actionKeyLabel", "", "actionRerunForward"})
        context << (*a ? action(QLatin1String(a)) : nullptr);
    m_timeline->setContextActions(context);
    m_timeline->setFlipAction(action(QStringLiteral("actionFlip")));
    connect(m_timeline, &TimelineDock::labelRequested, action(QStringLiteral("actionKeyLabel")), &QAction::trigger);

    QMenu* inputMenu = menuBar()->addMenu(tr("&Input"));
    inputMenu->setObjectName(QStringLiteral("menuInput"));
    add(inputMenu, "actionCameraTable");
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    add(help, "actionShortcuts");
    add(help, "actionAbout");

    // Icons from the style for the generic file and edit actions; the rest read as words.
    const std::pair<const char*, QStyle::StandardPixmap> icons[] = {
        {"actionNew", QStyle::SP_FileIcon},          {"actionOpen", QStyle::SP_DialogOpenButton},
        {"actionSave", QStyle::SP_DialogSaveButton}, {"actionUndo", QStyle::SP_ArrowBack},
        {"actionRedo", QStyle::SP_ArrowForward},     {"actionPreviousFrame", QStyle::SP_MediaSkipBackward},
        {"actionNextFrame", QStyle::SP_MediaSkipForward}, {"actionFlip", QStyle::SP_MediaPlay},
        {"actionPauseSimulation", QStyle::SP_MediaPause}};
    for (const auto& [name, icon] : icons)
        action(QLatin1String(name))->setIcon(style()->standardIcon(icon));

    // The toolbar's buttons carry a word or two: the menus' full texts ("New Frame from This
    // One") ran past a 1600-pixel window in French and hid the last buttons behind the
    // overflow arrow. The full text stays the button's tooltip (QAction's default).
    const std::pair<const char*, QString> toolbarTexts[] = {
        {"actionNew", tr("New", "toolbar")},
        {"actionOpen", tr("Open", "toolbar")},
        {"actionSave", tr("Save", "toolbar")},
        {"actionUndo", tr("Undo", "toolbar")},
        {"actionRedo", tr("Redo", "toolbar")},
        {"actionPreviousFrame", tr("Previous", "toolbar: previous frame")},
        {"actionFlip", tr("Flip", "toolbar: play the frames")},
        {"actionNextFrame", tr("Next", "toolbar: next frame")},
        {"actionNewFrame", tr("New Frame", "toolbar: new frame from this one")},
        {"actionPauseSimulation", tr("Pause", "toolbar: pause the simulation")},
        {"actionDryNow", tr("Dry Now", "toolbar")},
        {"actionFit", tr("Fit", "toolbar: fit the canvas in the view")}};
    QToolBar* bar = addToolBar(tr("Main"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    bar->setObjectName(QStringLiteral("MainToolBar"));
    const QList<int> separatorsAfter = {2, 4, 8};
    for (int i = 0; i < int(std::size(toolbarTexts)); ++i) {
        QAction* a = action(QLatin1String(toolbarTexts[i].first));
        a->setIconText(toolbarTexts[i].second);
        bar->addAction(a);
        if (separatorsAfter.contains(i))
            bar->addSeparator();
    }
}

void MainWindow::createStatusBar()
{
    auto label = [this](const QString& name) {
        auto* l = new QLabel(this);
        l->setObjectName(name);
        l->setContentsMargins(6, 0, 6, 0);
        statusBar()->addPermanentWidget(l);
        return l;
    };
    m_frameLabel = label(QStringLiteral("statusFrame"));
    m_dryingLabel = label(QStringLiteral("statusDrying"));
    m_sizeLabel = label(QStringLiteral("statusSize"));
    m_zoomLabel = label(QStringLiteral("statusZoom"));
    m_rateLabel = label(QStringLiteral("statusRate"));
    m_backendLabel = label(QStringLiteral("statusBackend"));
    m_recordLabel = label(QStringLiteral("statusRecording"));
    m_recordLabel->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
    m_recordLabel->hide();
}

// --- camera table -------------------------------------------------------------------------

CameraTableDialog* MainWindow::cameraTable()
{
    if (!m_ftir)
        return nullptr;
    if (!m_cameraDialog) {
        m_cameraDialog = new CameraTableDialog(m_ftir, m_usb, this);
        if (const core::Project* p = m_session->project())
            m_cameraDialog->setCanvasSizeMm(QSizeF(p->settings().geometry.widthMm, p->settings().geometry.heightMm));
    }
    return m_cameraDialog;
}

void MainWindow::showCameraTable()
{
    CameraTableDialog* d = cameraTable();
    if (!d) {
        statusBar()->showMessage(tr("This build has no camera table input"), 4000);
        return;
    }
    d->show();
    d->raise();
    d->activateWindow();
}

// --- simulation backend -------------------------------------------------------------------

void MainWindow::setBackendChoice(SimulationController::BackendChoice choice)
{
    if (!m_sim->setBackendChoice(choice))
        choice = m_sim->backendChoice(); // refused (mid-stroke, rehearsing): the menu shows what runs
    if (QAction* a = action(QStringLiteral("actionBackend-%1").arg(SimulationController::choiceKey(choice))))
        a->setChecked(true);
}

void MainWindow::showBackend(const QString& backend, const QString& reason)
{
    m_backendLabel->setText(tr("Backend: %1").arg(backend));
    m_backendLabel->setToolTip(reason.isEmpty() ? tr("The simulation runs on %1").arg(backend)
                                                : tr("The simulation runs on %1: %2").arg(backend, reason));
    if (!reason.isEmpty())
        statusBar()->showMessage(tr("Simulation on the CPU: %1").arg(reason), 8000);
}

// --- brushes ------------------------------------------------------------------------------

void MainWindow::refreshBrushes()
{
    const core::Project* p = m_session->project();
    QStringList names;
    if (p)
        for (const sim::brush::BrushPreset& b : p->settings().brushPresets)
            names << ToolsDock::brushDisplayName(QString::fromStdString(b.name));
    m_tools->setBrushPresets(names);
}

void MainWindow::editBrushes()
{
    core::Project* p = m_session->project();
    if (!p)
        return;
    BrushPresetDialog dialog(p->settings().brushPresets, this);
    dialog.selectPreset(m_tools->activeBrush());
    if (dialog.exec() != QDialog::Accepted)
        return;
    applyBrushPresets(dialog.presets());
}

bool MainWindow::applyBrushPresets(const std::vector<sim::brush::BrushPreset>& presets)
{
    core::Project* p = m_session->project();
    if (!p || presets.empty() || presets == p->settings().brushPresets)
        return false;
    m_sim->commitLive();
    core::ProjectSettings s = p->settings();
    s.brushPresets = presets;
    p->undoStack()->push(new core::SetSettingsCommand(p, s, tr("Edit brushes")));
    return true;
}

// --- session recording --------------------------------------------------------------------

void MainWindow::notify(const QString& title, const QString& text)
{
    // Not modal: the artist may be mid-stroke, and scripted sessions must not stop here.
    qWarning("%s: %s", qPrintable(title), qPrintable(text));
    auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("recordingNotice"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

bool MainWindow::startSessionRecording(const QString& path)
{
    QString error;
    if (!m_sim->startSessionRecording(path, &error)) {
        statusBar()->showMessage(tr("Cannot record the session: %1").arg(error), 8000);
        notify(tr("Record Session"), tr("Cannot record the session: %1").arg(error));
        updateRecordingUi();
        return false;
    }
    statusBar()->showMessage(tr("Recording the session to %1").arg(QFileInfo(path).fileName()), 4000);
    updateRecordingUi();
    return true;
}

bool MainWindow::stopSessionRecording()
{
    if (!m_sim->isRecordingSession())
        return true;
    const QString path = m_sim->sessionRecordingPath();
    QString error;
    const bool ok = m_sim->stopSessionRecording(&error);
    if (ok)
        statusBar()->showMessage(tr("Session recorded to %1").arg(QFileInfo(path).fileName()), 6000);
    else
        notify(tr("Record Session"), tr("The session recording could not be finished: %1").arg(error));
    updateRecordingUi();
    return ok;
}

void MainWindow::toggleSessionRecording(bool on)
{
    if (!on) {
        stopSessionRecording();
        return;
    }
    QString dir = QSettings().value(QStringLiteral("session/lastDir")).toString();
    const QString path = QFileDialog::getSaveFileName(this, tr("Record Session"), dir,
                                                      tr("Underglass sessions (*.ugsession)"));
    if (path.isEmpty()) {
        updateRecordingUi();
        return;
    }
    QString file = path;
    if (QFileInfo(file).suffix().isEmpty())
        file += QStringLiteral(".ugsession");
    QSettings().setValue(QStringLiteral("session/lastDir"), QFileInfo(file).absolutePath());
    startSessionRecording(file);
}

void MainWindow::updateRecordingUi()
{
    const bool on = m_sim->isRecordingSession();
    if (QAction* a = action(QStringLiteral("actionRecordSession")))
        a->setChecked(on);
    m_recordLabel->setVisible(on);
    if (on)
        m_recordLabel->setText(tr("● REC %1").arg(QFileInfo(m_sim->sessionRecordingPath()).fileName()));
}

// --- project --------------------------------------------------------------------------------

void MainWindow::newDefaultProject()
{
    core::ProjectSettings s;
    s.name = tr("Untitled");
    s.geometry = sim::CanvasGeometry{1024, 768, 200.0, 150.0};
    s.palette = core::Palette::defaultPalette();
    setProject(core::Project::create(s, 1, 1, 1, 2));
}

void MainWindow::setProject(std::unique_ptr<core::Project> project)
{
    // What belonged to the document being replaced: recovered-and-unsaved, an action put off.
    m_recoveredUnsaved = false;
    m_recoveredOrigin.clear();
    m_afterSave = nullptr;
    if (m_player->isPlaying())
        toggleFlip();
    m_flipCache->setProject(nullptr, 0);
    m_autosaver->setProject(nullptr);
    m_budget->setStack(nullptr);
    m_history->setStack(nullptr);
    m_session->setProject(std::move(project));
}

void MainWindow::connectProject(core::Project* p)
{
    m_history->setStack(p ? p->undoStack() : nullptr);
    m_budget->setStack(p ? p->undoStack() : nullptr);
    m_autosaver->setProject(p);
    QAction* undo = action(QStringLiteral("actionUndo"));
    QAction* redo = action(QStringLiteral("actionRedo"));
    if (p) {
        QUndoStack* stack = p->undoStack();
        undo->setEnabled(stack->canUndo());
        redo->setEnabled(stack->canRedo());
        connect(stack, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
        connect(stack, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
        connect(stack, &QUndoStack::undoTextChanged, undo,
                [undo](const QString& t) { undo->setText(t.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(t)); });
        connect(stack, &QUndoStack::redoTextChanged, redo,
                [redo](const QString& t) { redo->setText(t.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(t)); });
        connect(stack, &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
        connect(p, &core::Project::filePathChanged, this, &MainWindow::updateTitle);
        connect(p, &core::Project::layersChanged, this, &MainWindow::updateMaskOverlay);
        connect(p, &core::Project::framesChanged, this, &MainWindow::updateStatus);
        connect(p, &core::Project::framesChanged, this, [this] {
            if (m_player->isPlaying())
                toggleFlip();
        });
        connect(p, &core::Project::referenceChanged, this, &MainWindow::updateReference);
        connect(p, &core::Project::settingsChanged, this, [this] {
            const core::Project* q = m_session->project();
            if (q)
                action(QStringLiteral("actionPauseDrying"))->setChecked(q->settings().dryingPaused);
            refreshBrushes();
        });
        refreshBrushes();
        const auto& g = p->settings().geometry;
        m_canvas->setCanvasSize(QSizeF(g.widthMm, g.heightMm), QSize(g.width, g.height));
        if (m_cameraDialog)
            m_cameraDialog->setCanvasSizeMm(QSizeF(g.widthMm, g.heightMm));
        m_canvas->setImage(nullptr);
        action(QStringLiteral("actionPauseDrying"))->setChecked(p->settings().dryingPaused);
    }
    updateTitle();
    updateStatus();
    updateMaskOverlay();
    updateReference();
}

void MainWindow::updateTitle()
{
    const core::Project* p = m_session->project();
    if (!p) {
        setWindowTitle(tr("Underglass"));
        return;
    }
    const QString name = p->filePath().isEmpty() ? (p->settings().name.isEmpty() ? tr("Untitled") : p->settings().name)
                                                 : QFileInfo(p->filePath()).fileName();
    setWindowTitle(tr("%1[*] \u2014 Underglass").arg(name));
    setWindowModified(p->isModified() || m_recoveredUnsaved);
}

void MainWindow::updateStatus()
{
    const core::Project* p = m_session->project();
    if (p) {
        const auto& g = p->settings().geometry;
        m_sizeLabel->setText(tr("%1 \u00d7 %2 px \u00b7 %3 \u00d7 %4 mm")
                                 .arg(g.width)
                                 .arg(g.height)
                                 .arg(QLocale().toString(g.widthMm, 'f', 0))
                                 .arg(QLocale().toString(g.heightMm, 'f', 0)));
        m_frameLabel->setText(TimelineDock::frameText(m_session->shot(), m_session->frameIndex()));
    }
    m_zoomLabel->setText(tr("Zoom %1%").arg(qRound(m_canvas->zoom() * 100.0)));
    if (m_canvas->rotationDeg() != 0.0)
        m_zoomLabel->setText(m_zoomLabel->text() + tr(" \u00b7 %1\u00b0").arg(qRound(m_canvas->rotationDeg())));
    const double rate = m_sim->stepsPerSecond();
    // A frame gone to holds still until painted on: said, so that paint that does not dry there
    // is not taken for a stalled simulation.
    m_rateLabel->setText(!m_sim->isRunning()       ? tr("Sim paused")
                         : m_sim->isHoldingStill() ? tr("Frame holds still until you paint on it")
                         : rate < 0.5              ? tr("Sim at rest")
                                      : tr("Sim %1 steps/s").arg(QLocale().toString(rate, 'f', 0)));

    m_dryingLabel->setText(m_drying->statusText());
}

void MainWindow::updateMaskOverlay()
{
    const core::Layer* l = m_session->activeLayer();
    if (!l || l->mask.isNull()) {
        m_canvas->setMaskOverlay(QImage());
        return;
    }
    const int w = l->mask.width(), h = l->mask.height();
    std::vector<float> dense(std::size_t(w) * std::size_t(h));
    l->mask.readChannel(0, dense.data());
    QImage img(w, h, QImage::Format_Grayscale8);
    for (int y = 0; y < h; ++y) {
        uchar* line = img.scanLine(y);
        for (int x = 0; x < w; ++x) {
            float v = std::clamp(dense[std::size_t(y) * std::size_t(w) + std::size_t(x)], 0.0f, 1.0f);
            if (l->maskInverted)
                v = 1.0f - v;
            line[x] = uchar(v * 255.0f + 0.5f);
        }
    }
    m_canvas->setMaskOverlay(img);
}

void MainWindow::updateReference()
{
    const core::Shot* s = m_session->shot();
    if (!s || s->reference.data.isEmpty()) {
        m_canvas->setReference(QImage(), 0.5, false);
        return;
    }
    m_canvas->setReference(QImage::fromData(s->reference.data), s->reference.opacity, s->reference.above);
    action(QStringLiteral("actionReferenceAbove"))->setChecked(s->reference.above);
}

// --- files ------------------------------------------------------------------------------------

QStringList MainWindow::recentFiles()
{
    return QSettings().value(QStringLiteral("recentFiles")).toStringList();
}

void MainWindow::addRecentFile(const QString& path)
{
    QStringList files = recentFiles();
    const QString abs = QFileInfo(path).absoluteFilePath();
    files.removeAll(abs);
    files.prepend(abs);
    while (files.size() > kMaxRecent)
        files.removeLast();
    QSettings().setValue(QStringLiteral("recentFiles"), files);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files.at(i);
        QAction* a = m_recentMenu->addAction(tr("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setToolTip(path);
        connect(a, &QAction::triggered, this, [this, path] { openRecent(path); });
    }
    m_recentMenu->setEnabled(!files.isEmpty());
}

bool MainWindow::maybeSave(std::function<void()> retry)
{
    const core::Project* p = m_session->project();
    if (!p || (!p->isModified() && !m_recoveredUnsaved))
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), tr("The project has changes that are not saved. Save them first?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Discard)
        return true;
    // The save runs on a worker: the caller's action goes on only after it (not now), and not
    // at all when it fails or is cancelled.
    if (answer == QMessageBox::Save && fileSave() && retry)
        m_afterSave = std::move(retry);
    return false;
}

void MainWindow::continueAfterSave()
{
    if (m_closeAfterSave) {
        m_closeAfterSave = false;
        m_afterSave = nullptr;
        QTimer::singleShot(0, this, &QWidget::close);
    } else if (m_afterSave) {
        QTimer::singleShot(0, this, std::exchange(m_afterSave, nullptr));
    }
}

void MainWindow::startQueuedSave()
{
    const QString path = std::exchange(m_queuedSave, QString());
    const bool sameProject = m_queuedSaveProject && m_queuedSaveProject == m_session->project();
    m_queuedSaveProject = nullptr;
    if (path.isEmpty() || !sameProject || !saveTo(path))
        continueAfterSave();
}

void MainWindow::fileNew()
{
    if (!maybeSave([this] { fileNew(); }))
        return;
    NewProjectDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    try {
        setProject(core::Project::create(dialog.settings(), 1, 1, 1, dialog.layers()));
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("New project"), QString::fromUtf8(e.what()));
    }
}

void MainWindow::fileOpen()
{
    if (!maybeSave([this] { fileOpen(); }))
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"), QString(), kFileFilter());
    if (!path.isEmpty())
        openFile(path);
}

void MainWindow::openRecent(const QString& path)
{
    if (maybeSave([this, path] { openRecent(path); }))
        openFile(path);
}

bool MainWindow::openFile(const QString& path)
{
    if (m_io->load(path))
        return true;
    statusBar()->showMessage(
        m_io->isSaving()
            ? tr("A save is under way: open %1 again once it is done.").arg(QFileInfo(path).fileName())
            : tr("Another project is being opened."),
        5000);
    return false;
}

bool MainWindow::fileSave()
{
    const core::Project* p = m_session->project();
    if (!p)
        return false;
    if (p->filePath().isEmpty())
        return fileSaveAs();
    return saveTo(p->filePath());
}

bool MainWindow::fileSaveAs()
{
    const core::Project* p = m_session->project();
    const QString suggested =
        !m_recoveredOrigin.isEmpty() ? m_recoveredOrigin : (p ? p->filePath() : QString());
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project"), suggested, kFileFilter());
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".ugproj"))) {
        path += QStringLiteral(".ugproj");
        // The dialog asked about the name as typed, not this one.
        if (QFileInfo::exists(path) &&
            QMessageBox::question(this, tr("Save Project"),
                                  tr("%1 already exists. Replace it?").arg(QFileInfo(path).fileName()),
                                  QMessageBox::Yes | QMessageBox::No, QMessageBox::No) != QMessageBox::Yes)
            return false;
    }
    return saveTo(path);
}

bool MainWindow::saveTo(const QString& path)
{
    core::Project* p = m_session->project();
    if (!p)
        return false;
    if (path.isEmpty())
        return fileSave();
    if (m_io->isBusy()) {
        if (!m_io->isSaving()) {
            statusBar()->showMessage(tr("A project is being opened: save again once it is open."), 5000);
            return false;
        }
        // The save under way writes the state from when it began: this one follows it with
        // the latest (one queued save, the last asked for).
        m_queuedSave = path;
        m_queuedSaveProject = p;
        statusBar()->showMessage(tr("A save is already under way; the latest changes are saved after it."),
                                 5000);
        return true;
    }
    // An autosave writes a recovery copy, which this save makes unneeded: stopping it takes
    // the moment one plane takes (and its copy keeps what it held, should this save fail).
    m_autosaver->cancelAndWait();
    commitForSave();
    // Onto another file (Save As over an older project, or a file the dialog confirmed
    // replacing): a new file replaces it once written, whatever it held.
    const bool own = QFileInfo(path).absoluteFilePath() == QFileInfo(p->filePath()).absoluteFilePath();
    return m_io->save(p, path,
                      own ? core::ProjectStore::SaveMode::Update : core::ProjectStore::SaveMode::Replace);
}

void MainWindow::offerRecovery()
{
    const QStringList files = core::Autosaver::recoverableFiles();
    if (!files.isEmpty())
        offerCopy(files.first(), int(files.size()) - 1, false);
}

void MainWindow::offerCopy(const QString& copy, int older, bool justOpened)
{
    if (!QFileInfo::exists(copy) || !core::Autosaver::recoverableFiles().contains(copy))
        return; // recovered or discarded meanwhile
    const QString origin = core::Autosaver::originOf(copy);
    // The file was saved after these changes were autosaved: recovering them over it would
    // lose that save, so they come back as separate, untitled work.
    const bool superseded = !origin.isEmpty() && core::Autosaver::originSavedSince(copy);
    const QString when = QLocale().toString(QFileInfo(copy).lastModified(), QLocale::ShortFormat);
    const QString file = QDir::toNativeSeparators(origin);
    QString question;
    if (origin.isEmpty())
        question =
            tr("Underglass did not close normally last time. Recover the work autosaved at %1?").arg(when);
    else if (superseded)
        question =
            tr("Underglass did not close normally while %1 was open: changes to it were autosaved at %2, "
               "but the file has been saved since. Recover those changes as a separate, untitled project?")
                .arg(file, when);
    else if (!QFileInfo::exists(origin))
        question = tr("Underglass did not close normally last time. Recover the unsaved changes to %1, "
                      "autosaved at %2? That file is no longer there.")
                       .arg(file, when);
    else if (justOpened)
        question =
            tr("Underglass did not close normally while %1 was open: changes to it autosaved at %2 were "
               "never saved. Recover them? The file opened as it was last saved.")
                .arg(file, when);
    else
        question = tr("Underglass did not close normally last time. Recover the unsaved changes to %1, "
                      "autosaved at %2? The file itself is as it was last saved.")
                       .arg(file, when);
    if (older > 0)
        question +=
            QLatin1Char(' ') + tr("%n older autosaved copies are offered at the next start.", nullptr, older);
    const auto answer =
        QMessageBox::question(this, tr("Recover work"), question,
                              QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, QMessageBox::Yes);
    if (answer == QMessageBox::Discard) {
        core::Autosaver::removeCopy(copy); // this copy only: the others were not shown
        return;
    }
    if (answer != QMessageBox::Yes)
        return; // kept: offered again next time
    if (justOpened && !maybeSave([this, copy] { offerCopy(copy, 0, false); }))
        return;
    auto c = std::make_shared<QMetaObject::Connection>();
    *c = connect(this, &MainWindow::projectOpened, this,
                 [this, c, copy, origin, superseded](const QString& path) {
                     disconnect(*c);
                     if (path != copy)
                         return;
                     // Recovered work has no file yet: Save asks where (offering the file it came from,
                     // unless that was saved since), and closing asks first.
                     if (m_session->project())
                         m_session->project()->setFilePath(QString());
                     m_recoveredUnsaved = true;
                     m_recoveredOrigin = superseded ? QString() : origin;
                     // The recovered copy goes once this session has written its own.
                     m_autosaver->protectRecovered(copy, !superseded);
                     updateTitle();
                 });
    openFile(copy);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    // As Undo and Redo: the stroke in progress began from the canvas a step would replace.
    if (m_history && (watched == m_history || watched == m_history->viewport()) && m_sim &&
        m_sim->isStrokeActive()) {
        switch (event->type()) {
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::KeyPress:
            statusBar()->showMessage(tr("Finish the stroke before undoing or redoing"), 4000);
            return true;
        default:
            break;
        }
    }
    // A step undone from the History view may take away the frame being recorded (its
    // insert): what it recorded so far is stored with it first.
    if (m_history && (watched == m_history || watched == m_history->viewport()) && m_sim &&
        (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::KeyPress))
        m_sim->storeRecording();
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::closeEvent(QCloseEvent* e)
{
    // Busy: the close comes back when the save or the (cancelled) load is done, and then asks
    // about unsaved changes as any close does (edits made during a save are not in the file).
    if (m_io->isBusy()) {
        if (m_io->isSaving()) {
            m_closeAfterSave = true;
        } else {
            m_closeAfterLoad = true;
            m_io->cancel();
        }
        e->ignore();
        return;
    }
    if (!maybeSave()) {
        const core::Project* p = m_session->project();
        // maybeSave() started a save: close when it is done.
        if (p && m_io->isBusy())
            m_closeAfterSave = true;
        e->ignore();
        return;
    }
    stopSessionRecording();
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState(kStateVersion));
    m_tools->saveSettings();
    m_autosaver->cancelAndWait();
    m_autosaver->discardRecovery();
    e->accept();
}

// --- reference, settings ------------------------------------------------------------------

void MainWindow::exportSequence()
{
    core::Project* p = m_session->project();
    if (!p)
        return;
    // The paint that kept flowing since the last stroke belongs in what is exported.
    m_sim->commitLive();
    ExportDialog dialog(p, m_session->shotId(), std::max(0, m_session->frameIndex()), m_color, this);
    dialog.exec();
}

void MainWindow::importReference()
{
    core::Project* p = m_session->project();
    if (!p || !m_session->shot())
        return;
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Reference Image"), QString(),
                                                      tr("Images (*.png *.jpg *.jpeg)"));
    if (path.isEmpty())
        return;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly) || QImage::fromData(f.peek(64 << 20)).isNull()) {
        QMessageBox::warning(this, tr("Reference image"), tr("%1 is not an image Underglass can read.").arg(path));
        return;
    }
    core::ReferenceImage r = m_session->shot()->reference;
    r.data = f.readAll();
    r.sourceName = QFileInfo(path).fileName();
    p->undoStack()->push(new core::SetReferenceCommand(p, m_session->shotId(), r));
}

void MainWindow::setReferenceOpacity()
{
    core::Project* p = m_session->project();
    if (!p || !m_session->shot())
        return;
    core::ReferenceImage r = m_session->shot()->reference;
    bool ok = false;
    const int v = QInputDialog::getInt(this, tr("Reference opacity"), tr("Opacity (%)"), qRound(r.opacity * 100), 0,
                                       100, 5, &ok);
    if (!ok)
        return;
    r.opacity = float(v) / 100.0f;
    p->undoStack()->push(new core::SetReferenceCommand(p, m_session->shotId(), r));
}

void MainWindow::toggleReferenceAbove(bool above)
{
    core::Project* p = m_session->project();
    if (!p || !m_session->shot())
        return;
    core::ReferenceImage r = m_session->shot()->reference;
    if (r.above == above)
        return;
    r.above = above;
    p->undoStack()->push(new core::SetReferenceCommand(p, m_session->shotId(), r));
}

void MainWindow::setUndoBudgetDialog()
{
    bool ok = false;
    const int mb = QInputDialog::getInt(
        this, tr("Undo memory budget"),
        tr("Paint kept for undo, in MiB (0: no limit). Now %1 MiB.").arg(m_budget->usedBytes() >> 20),
        int(m_budget->budgetBytes() >> 20), 0, 1 << 20, 64, &ok);
    if (!ok)
        return;
    m_budget->setBudgetBytes(std::size_t(mb) << 20);
    QSettings().setValue(QStringLiteral("undo/budgetMB"), mb);
}

void MainWindow::setAutosaveDialog()
{
    bool ok = false;
    const int s = QInputDialog::getInt(this, tr("Autosave"), tr("Autosave every (seconds, 0: never)"),
                                       m_autosaver->intervalSeconds(), 0, 3600, 30, &ok);
    if (!ok)
        return;
    m_autosaver->setIntervalSeconds(s);
    QSettings().setValue(QStringLiteral("autosave/seconds"), s);
}

void MainWindow::setDisplayView(const QString& display, const QString& view)
{
    m_display = display;
    m_view = view;
    m_sim->setColorConfig(m_color, display, view);
    m_timeline->setColorConfig(m_color, display, view);
    m_flipCache->setColorConfig(m_color, display, view);
    m_ripple->setColorConfig(m_color, display, view);
}

void MainWindow::commitForSave()
{
    // Paint that went on drying after the last stroke, and the frame's recording so far.
    m_sim->commitLive();
    m_sim->storeRecording();
}

// --- frames -----------------------------------------------------------------------------------

void MainWindow::stepFrame(int delta)
{
    const int n = m_session->frameCount();
    if (n > 0)
        m_session->setFrameIndex(std::clamp(m_session->frameIndex() + delta, 0, n - 1));
}

void MainWindow::newFrame(bool copy)
{
    if (copy)
        m_frames->newFrameFromThis();
    else
        m_frames->newBlankFrame();
}

void MainWindow::deleteFrame()
{
    m_frames->deleteFrame();
}

void MainWindow::toggleFlip()
{
    QAction* a = action(QStringLiteral("actionFlip"));
    if (m_player->isPlaying()) {
        m_player->stop();
        a->setChecked(false);
        return;
    }
    if (m_session->frameCount() < 2) {
        a->setChecked(false);
        statusBar()->showMessage(tr("Only one frame: nothing to flip"), 2000);
        return;
    }
    m_sim->commitLive();
    const auto [first, last] = m_timeline->flipRange();
    m_flipCache->setProject(m_session->project(), m_session->shotId());
    m_flipCache->fill(first, last);
    std::vector<int> holds;
    for (const core::Frame& f : m_session->shot()->frames)
        holds.push_back(f.hold);
    const double fps = m_session->project() ? m_session->project()->settings().fps : 24.0;
    a->setChecked(m_player->play(fps, holds, first, last, m_timeline->flipMode()));
}

void MainWindow::showFlipFrame(int frameIndex)
{
    m_timeline->setPlayhead(frameIndex);
    const QImage img = m_flipCache->image(frameIndex);
    if (!img.isNull())
        m_canvas->setImage(std::make_shared<const QImage>(img));
    else if (frameIndex == m_session->frameIndex())
        m_canvas->setImage(m_sim->latestImage());
    // Not cached yet: the previous picture stays up until the cache has it.
}

// --- help ---------------------------------------------------------------------------------------

void MainWindow::showShortcuts()
{
    QString text = QStringLiteral("<table>");
    for (QAction* a : actions())
        if (!a->shortcut().isEmpty())
            text += QStringLiteral("<tr><td><b>%1</b></td><td>&nbsp;&nbsp;%2</td></tr>")
                        .arg(a->shortcut().toString(QKeySequence::NativeText).toHtmlEscaped(),
                             a->text().remove(QLatin1Char('&')).toHtmlEscaped());
    text += QStringLiteral("</table><p>") +
            tr("Middle-drag pans, Shift+middle-drag or right-drag rotates, the wheel zooms (Shift+wheel rotates).") +
            QStringLiteral("</p>");
    QMessageBox::information(this, tr("Keyboard Shortcuts"), text);
}

void MainWindow::about()
{
    QMessageBox::about(this, tr("About Underglass"),
                       tr("<b>Underglass</b> %1<p>Paint-on-glass animation with physically simulated media.</p>")
                           .arg(QCoreApplication::applicationVersion()));
}

} // namespace ug::ui

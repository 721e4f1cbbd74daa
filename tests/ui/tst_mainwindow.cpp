// The application through its real widgets: strokes from synthesized mouse, tablet and
// touch events reach the document through the worker simulation and undo exactly; layer,
// mask and drying controls make undoable edits; files round-trip through the GUI; the
// window renders paint.
#include <ui/CanvasView.h>
#include <ui/DryingDock.h>
#include <ui/LanguageSetting.h>
#include <ui/LayersDock.h>
#include <ui/MainWindow.h>
#include <ui/NewProjectDialog.h>
#include <ui/PaintLibraryDock.h>
#include <ui/PaletteDock.h>
#include <ui/PigmentDialog.h>
#include <ui/ProjectIo.h>
#include <ui/ProjectSession.h>
#include <ui/SimulationController.h>
#include <ui/ToolsDock.h>

#include <core/Autosaver.h>
#include <core/LayerModel.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectStore.h>
#include <core/commands/LayerCommands.h>
#include <core/commands/StructureCommands.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileDialog>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPointer>
#include <QPointingDevice>
#include <QProgressDialog>
#include <QPushButton>
#include <QScopeGuard>
#include <QSemaphore>
#include <QSet>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabletEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QThreadPool>
#include <QToolBar>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>
#include <QWindow>

#include <sqlite3.h>

#include <functional>
#include <memory>

using namespace ug;

namespace {
QTemporaryDir* g_home = nullptr;
}

class TestMainWindow : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<ui::MainWindow> m_window;
    QElapsedTimer m_eventClock; // the synthesized mouse's clock (sendMouse)

    core::Project* project() const { return m_window->session()->project(); }
    QUndoStack* stack() const { return project()->undoStack(); }
    ui::CanvasView* canvas() const { return m_window->canvas(); }
    const sim::CanvasState& activeCanvas() const
    {
        const ui::ProjectSession* s = m_window->session();
        return *project()->canvas(s->shotId(), s->frameId(), s->activeLayerId());
    }
    QPoint at(double xMm, double yMm) const
    {
        return canvas()->canvasToWidget().map(QPointF(xMm, yMm)).toPoint();
    }
    // A small canvas keeps the tests quick: 256 x 192 cells, 80 x 60 mm, two layers.
    void smallProject(int layers = 2)
    {
        core::ProjectSettings s;
        s.name = QStringLiteral("test");
        s.geometry = sim::CanvasGeometry{256, 192, 80.0, 60.0};
        s.palette = core::Palette::defaultPalette();
        m_window->setProject(core::Project::create(s, 1, 1, 1, layers));
        QVERIFY(m_window->simulation()->waitForIdle());
    }
    // A mouse event stamped with the real time, as a device stamps its events. (QTest's own
    // events advance their timestamps by the delay asked for, not by the time that passed: on a
    // loaded machine they fell behind the router's clock by more than InputRouter::kBehindUs
    // within a stroke, the router took the mouse's clock for stalled and re-anchored it, and the
    // stroke reached the brush as a flick that laid no paint.)
    void sendMouse(QEvent::Type type, QPoint pos, Qt::MouseButton button, Qt::MouseButtons buttons)
    {
        QWindow* w = canvas()->inputWindow();
        QMouseEvent e(type, QPointF(pos), QPointF(pos), QPointF(w->mapToGlobal(pos)), button, buttons,
                      Qt::NoModifier);
        e.setTimestamp(quint64(m_eventClock.elapsed()) + 1); // 0 would mean "no timestamp"
        QCoreApplication::sendEvent(w, &e);
    }
    void mouseStroke(QPointF fromMm, QPointF toMm, int steps = 12)
    {
        QTest::qWait(8);
        sendMouse(QEvent::MouseButtonPress, at(fromMm.x(), fromMm.y()), Qt::LeftButton, Qt::LeftButton);
        for (int i = 1; i <= steps; ++i) {
            const QPointF p = fromMm + (toMm - fromMm) * (double(i) / steps);
            QTest::qWait(8);
            sendMouse(QEvent::MouseMove, at(p.x(), p.y()), Qt::NoButton, Qt::LeftButton);
        }
        QTest::qWait(8);
        sendMouse(QEvent::MouseButtonRelease, at(toMm.x(), toMm.y()), Qt::LeftButton, Qt::NoButton);
    }
    bool waitForSteps(int count)
    {
        if (!m_window->simulation()->waitForIdle())
            return false;
        QElapsedTimer t;
        t.start();
        while (stack()->count() != count && t.elapsed() < 5000)
            QTest::qWait(10);
        if (stack()->count() != count)
            qWarning("undo steps: %d, expected %d", int(stack()->count()), count);
        return stack()->count() == count;
    }
    static double pigmentTotal(const sim::CanvasState& c)
    {
        double sum = 0.0;
        for (int k = 0; k < c.pigmentSlots(); ++k)
            sum += c.totalSuspended(k) + c.totalDeposited(k);
        return sum;
    }
    QAbstractButton* button(QWidget* in, const QString& name) const
    {
        auto* b = in->findChild<QAbstractButton*>(name);
        if (!b)
            qWarning("no button %s", qPrintable(name));
        return b;
    }

    // Answers the next modal message box with `which` (it runs its own event loop).
    static void answerNextMessageBox(QMessageBox::StandardButton which)
    {
        QTimer::singleShot(200, [which] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
                if (QAbstractButton* b = box->button(which))
                    b->click();
        });
    }

    // Answers the first modal `T` shown within 20 s with `answer` (it may come after a save).
    template <class T> void answerDialogWhenShown(std::function<void(T*)> answer)
    {
        auto* poll = new QTimer(m_window.get());
        auto clock = std::make_shared<QElapsedTimer>();
        clock->start();
        QObject::connect(poll, &QTimer::timeout, poll, [poll, clock, answer] {
            if (auto* d = qobject_cast<T*>(QApplication::activeModalWidget())) {
                poll->stop();
                answer(d);
            } else if (clock->elapsed() > 20000) {
                poll->stop();
            }
        });
        poll->start(50);
    }
    // Holds every thread of the global pool (the one ProjectIo's worker runs on) until the
    // returned guard goes: a save started meanwhile stays under way.
    static auto holdWorkerPool()
    {
        auto gate = std::make_shared<QSemaphore>(0);
        QThreadPool* pool = QThreadPool::globalInstance();
        const int n = pool->maxThreadCount();
        auto started = std::make_shared<QSemaphore>(0);
        for (int i = 0; i < n; ++i)
            pool->start([gate, started] {
                started->release();
                gate->acquire();
            });
        started->acquire(n);
        return qScopeGuard([gate, n] { gate->release(n); });
    }
    // An edit that leaves the project modified without a stroke: the active layer's opacity.
    void setOpacity(float opacity)
    {
        const core::Id shot = m_window->session()->shotId(), layer = m_window->session()->activeLayerId();
        core::Layer l = *project()->layer(shot, layer);
        l.opacity = opacity;
        stack()->push(new core::SetLayerCommand(project(), shot, l, QStringLiteral("opacity")));
    }
    float savedOpacity(const QString& path) const
    {
        std::unique_ptr<core::Project> back;
        if (!core::ProjectStore::load(path, back).ok)
            return -1.0f;
        const ui::ProjectSession* s = m_window->session();
        return back->layer(s->shotId(), s->activeLayerId())->opacity;
    }
    QAction* recentAction(const QString& path) const
    {
        for (QAction* a : m_window->findChildren<QAction*>())
            if (a->toolTip() == path)
                return a;
        qWarning("no recent file %s", qPrintable(path));
        return nullptr;
    }
    // Two saved projects, `b` (two layers) then the open one at `a` (one layer), edited since.
    void twoProjectsEdited(const QString& a, const QString& b)
    {
        QSignalSpy saved(m_window.get(), &ui::MainWindow::projectSaved);
        QVERIFY(m_window->saveTo(b));
        QVERIFY(saved.wait(10000));
        smallProject(1);
        QVERIFY(m_window->saveTo(a));
        QVERIFY(saved.wait(10000));
        setOpacity(0.5f);
        QVERIFY(m_window->isWindowModified());
    }

private Q_SLOTS:
    // Takes out the translators installTranslators() put in and gives back the language
    // chosen before a test changed it.
    static void restoreLanguage(const QString& before)
    {
        for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
            QCoreApplication::removeTranslator(t);
            delete t;
        }
        QLocale::setDefault(QLocale::c());
        ui::LanguageSetting::setChosenLanguage(before);
        qunsetenv("UG_TRANSLATIONS_DIR");
    }
    void englishPluralsWhereNoTranslationIs_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("no translation (German)") << QStringLiteral("de");
    }
    void englishPluralsWhereNoTranslationIs()
    {
        // The sources say "%n frame(s)"; English reads "1 frame", "3 frames", also as the
        // fallback for a language without a translation.
        QFETCH(QString, language);
        qputenv("UG_TRANSLATIONS_DIR", QByteArrayLiteral(UG_BINARY_DIR "/share/underglass/translations"));
        const QString before = ui::LanguageSetting::chosenLanguage();
        ui::LanguageSetting::setChosenLanguage(language);
        QCOMPARE(ui::LanguageSetting::installTranslators(*qApp), QStringLiteral("en"));
        auto text = [](int n) {
            return QCoreApplication::translate("ug::ui::ExportDialog", "%n frame(s) written: %1 \u2026 %2",
                                               nullptr, n)
                .arg(QStringLiteral("a"), QStringLiteral("b"));
        };
        const QString one = text(1), three = text(3);
        restoreLanguage(before);
        QCOMPARE(one, QStringLiteral("1 frame written: a \u2026 b"));
        QCOMPARE(three, QStringLiteral("3 frames written: a \u2026 b"));
    }

    void init()
    {
        if (!m_eventClock.isValid())
            m_eventClock.start();
        m_window = std::make_unique<ui::MainWindow>();
        m_window->resize(1400, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_window->activateWindow();
        smallProject();
        m_window->toolsDock()->setActiveTool(core::ToolId::Brush);
        core::ToolSettings brush = core::ToolSettings::defaultsFor(core::ToolId::Brush);
        brush.sizeMm = 6.0;
        brush.load = 1.0;
        m_window->toolsDock()->setSettings(core::ToolId::Brush, brush);
    }

    void cleanup()
    {
        if (project())
            stack()->setClean(); // no unsaved-changes prompt
        m_window->close();
        m_window.reset();
    }

    void mouseStrokeUndoRedo()
    {
        const sim::CanvasState before = activeCanvas();
        QCOMPARE(pigmentTotal(before), 0.0);
        mouseStroke({10, 20}, {60, 35});
        QVERIFY(waitForSteps(1));
        const sim::CanvasState after = activeCanvas();
        QVERIFY(!(after == before));
        QVERIFY(pigmentTotal(after) > 0.0);
        QVERIFY(stack()->text(0).contains(core::toolName(core::ToolId::Brush)));

        m_window->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(activeCanvas() == before); // exactly: tiles swapped back, nothing re-simulated
        m_window->action(QStringLiteral("actionRedo"))->trigger();
        QVERIFY(activeCanvas() == after);

        // Undo also resets the live simulation: a stroke after an undo starts from the undone state.
        m_window->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(m_window->simulation()->waitForIdle());
        mouseStroke({10, 50}, {20, 50}, 4);
        QVERIFY(waitForSteps(1));
        m_window->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(activeCanvas() == before);
    }

    void tabletStroke()
    {
        QPointingDevice pen(QStringLiteral("test pen"), 4242, QInputDevice::DeviceType::Stylus,
                            QPointingDevice::PointerType::Pen,
                            QInputDevice::Capability::Position | QInputDevice::Capability::Pressure, 1, 2);
        const sim::CanvasState before = activeCanvas();
        auto send = [&](QEvent::Type type, QPointF mm, double pressure) {
            const QPointF pos = canvas()->canvasToWidget().map(mm);
            QTabletEvent e(type, &pen, pos, canvas()->inputWindow()->mapToGlobal(pos), pressure, 0, 0, 0, 0, 0, Qt::NoModifier,
                           Qt::LeftButton, type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton);
            QApplication::sendEvent(canvas()->inputWindow(), &e);
        };
        send(QEvent::TabletPress, {20, 10}, 0.3);
        for (int i = 1; i <= 10; ++i) {
            QTest::qWait(8);
            send(QEvent::TabletMove, {20.0 + 4.0 * i, 10.0 + 3.0 * i}, 0.3 + 0.07 * i);
        }
        send(QEvent::TabletRelease, {60, 40}, 0.0);
        QVERIFY(waitForSteps(1));
        QVERIFY(pigmentTotal(activeCanvas()) > 0.0);
        stack()->undo();
        QVERIFY(activeCanvas() == before);
    }

    void touchStroke()
    {
        QPointingDevice* device = QTest::createTouchDevice();
        const sim::CanvasState before = activeCanvas();
        QTest::touchEvent(canvas()->inputWindow(), device).press(0, at(30, 30));
        for (int i = 1; i <= 8; ++i) {
            QTest::qWait(8);
            QTest::touchEvent(canvas()->inputWindow(), device).move(0, at(30 + 3 * i, 30));
        }
        QTest::touchEvent(canvas()->inputWindow(), device).release(0, at(54, 30));
        QVERIFY(waitForSteps(1));
        QVERIFY(pigmentTotal(activeCanvas()) > 0.0);
        stack()->undo();
        QVERIFY(activeCanvas() == before);
    }

    void lockedLayerRefusesPaint()
    {
        ui::LayersDock* dock = m_window->layersDock();
        QTest::mouseClick(button(dock, QStringLiteral("lockLayer")), Qt::LeftButton);
        QVERIFY(m_window->session()->activeLayer()->locked);
        QCOMPARE(stack()->count(), 1); // the lock is itself an undo step
        const sim::CanvasState before = activeCanvas();
        mouseStroke({10, 10}, {40, 40}, 5);
        QVERIFY(m_window->simulation()->waitForIdle());
        QTest::qWait(50);
        QCOMPARE(stack()->count(), 1);
        QVERIFY(activeCanvas() == before);
    }

    void layerOperations()
    {
        ui::LayersDock* dock = m_window->layersDock();
        core::LayerModel* model = dock->model();
        ui::ProjectSession* s = m_window->session();
        QCOMPARE(model->rowCount(), 2);
        const core::Id first = s->activeLayerId();

        QTest::mouseClick(button(dock, QStringLiteral("addLayer")), Qt::LeftButton);
        QCOMPARE(model->rowCount(), 3);
        QVERIFY(s->activeLayerId() != first);
        QCOMPARE(model->rowOf(s->activeLayerId()), 0); // above the one that was active (the top)

        QTest::mouseClick(button(dock, QStringLiteral("duplicateLayer")), Qt::LeftButton);
        QCOMPARE(model->rowCount(), 4);

        // Rename through the list's editor.
        QListView* view = dock->view();
        const QModelIndex top = model->index(0);
        view->edit(top);
        auto* editor = view->findChild<QLineEdit*>();
        QVERIFY(editor);
        editor->setText(QStringLiteral("Sky"));
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_COMPARE(model->index(0).data().toString(), QStringLiteral("Sky"));

        // Hide through the check box role, opacity through the slider, medium through the combo.
        QVERIFY(model->setData(model->index(0), Qt::Unchecked, Qt::CheckStateRole));
        QVERIFY(!s->activeLayer()->visible);
        dock->findChild<QSlider*>(QStringLiteral("layerOpacity"))->setValue(40);
        QCOMPARE(s->activeLayer()->opacity, 0.4f);
        auto* medium = dock->findChild<QComboBox*>(QStringLiteral("layerMedium"));
        medium->setCurrentIndex(int(sim::Medium::Gouache));
        Q_EMIT medium->activated(int(sim::Medium::Gouache));
        QCOMPARE(s->activeLayer()->medium, sim::Medium::Gouache);

        // Reorder: the active layer down one.
        const core::Id moved = s->activeLayerId();
        QTest::mouseClick(button(dock, QStringLiteral("lowerLayer")), Qt::LeftButton);
        QCOMPARE(model->rowOf(moved), 1);
        QTest::mouseClick(button(dock, QStringLiteral("raiseLayer")), Qt::LeftButton);
        QCOMPARE(model->rowOf(moved), 0);

        QTest::mouseClick(button(dock, QStringLiteral("removeLayer")), Qt::LeftButton);
        QCOMPARE(model->rowCount(), 3);

        // Every step undoes: back to the two layers we started with.
        while (stack()->canUndo())
            stack()->undo();
        QCOMPARE(model->rowCount(), 2);
        QVERIFY(project()->layer(s->shotId(), first));

        // A stroke still paints after all that (the worker followed the layer changes).
        stack()->clear();
        mouseStroke({10, 10}, {30, 30}, 5);
        QVERIFY(waitForSteps(1));
    }

    void maskPaintInvertEnable()
    {
        ui::LayersDock* dock = m_window->layersDock();
        ui::ProjectSession* s = m_window->session();
        QTest::mouseClick(button(dock, QStringLiteral("paintMask")), Qt::LeftButton);
        QCOMPARE(m_window->toolsDock()->activeTool(), core::ToolId::MaskBrush);
        core::ToolSettings ms = m_window->toolsDock()->settings(core::ToolId::MaskBrush);
        ms.sizeMm = 20.0;
        ms.hardness = 1.0;
        m_window->toolsDock()->setSettings(core::ToolId::MaskBrush, ms);
        QVERIFY(s->activeLayer()->mask.isNull());
        // Mask the left part of the canvas.
        for (double y = 5; y <= 55; y += 10) {
            mouseStroke({2, y}, {30, y}, 4);
            QVERIFY(m_window->simulation()->waitForIdle());
        }
        QTRY_VERIFY_WITH_TIMEOUT(!s->activeLayer()->mask.isNull(), 5000);
        QVERIFY(s->activeLayer()->mask.at(0, 40, 90) > 0.5f);   // 12.5 mm, 28 mm: masked
        QVERIFY(s->activeLayer()->mask.at(0, 220, 90) == 0.0f); // 69 mm: free

        auto* enabled = dock->findChild<QCheckBox*>(QStringLiteral("maskEnabled"));
        auto* inverted = dock->findChild<QCheckBox*>(QStringLiteral("maskInverted"));
        QTest::mouseClick(enabled, Qt::LeftButton);
        QVERIFY(s->activeLayer()->maskEnabled);

        // With the mask on, a brush stroke across the canvas leaves the masked part bare.
        m_window->toolsDock()->setActiveTool(core::ToolId::Brush);
        QVERIFY(m_window->simulation()->waitForIdle());
        const int before = stack()->count();
        mouseStroke({5, 28}, {75, 28}, 60); // ~150 mm/s: a brisk brush stroke, not a flick
        QVERIFY(waitForSteps(before + 1));
        const sim::CanvasState& c = activeCanvas();
        auto pigmentAt = [&](int x, int y) {
            double v = 0.0;
            for (int k = 0; k < c.pigmentSlots(); ++k)
                v += c.grid().at(sim::CanvasState::suspendedChannel(k), x, y) +
                     c.grid().at(sim::CanvasState::depositedChannel(k), x, y);
            return v;
        };
        // Summed over a band of the stroke: the virtual brush lays its footprint where the
        // tuft touches (it trails the handle), not on every cell of the pointer's path.
        auto band = [&](int x0, int x1) {
            double v = 0.0;
            for (int y = 80; y <= 100; ++y)
                for (int x = x0; x <= x1; ++x)
                    v += pigmentAt(x, y);
            return v;
        };
        QCOMPARE(band(10, 100), 0.0); // under the mask: nothing
        // From the mask's edge on, the brush lays paint. (This once failed: the router
        // stamped the burst of synthesized moves with their arrival times, microseconds
        // apart, so the stroke reached the brush as a 50 m/s flick that barely touched the
        // glass; contacts now keep their own timestamps' spacing.)
        QVERIFY(band(100, c.width() - 1) > 0.0);

        QTest::mouseClick(inverted, Qt::LeftButton);
        QVERIFY(s->activeLayer()->maskInverted);
        m_window->action(QStringLiteral("actionUndo"))->trigger();
        QVERIFY(!s->activeLayer()->maskInverted);
        QVERIFY(m_window->canvas()->isMaskOverlayVisible());
    }

    void drying()
    {
        ui::DryingDock* dock = m_window->dryingDock();
        ui::ProjectSession* s = m_window->session();
        auto* pause = dock->findChild<QCheckBox*>(QStringLiteral("dryingPaused"));
        QTest::mouseClick(pause, Qt::LeftButton);
        QVERIFY(project()->settings().dryingPaused);
        QCOMPARE(dock->statusText(), ui::DryingDock::tr("Drying paused"));
        QVERIFY(m_window->action(QStringLiteral("actionPauseDrying"))->isChecked());
        auto* wet = dock->findChild<QCheckBox*>(QStringLiteral("permanentlyWet"));
        QTest::mouseClick(wet, Qt::LeftButton);
        QVERIFY(s->activeLayer()->permanentlyWet);
        QCOMPARE(dock->statusText(), ui::DryingDock::tr("Layer stays wet"));
        stack()->undo();
        stack()->undo();
        QVERIFY(!project()->settings().dryingPaused && !s->activeLayer()->permanentlyWet);

        // Dry now: one undo step; the water is gone, undo brings it back exactly.
        stack()->clear();
        mouseStroke({10, 30}, {50, 30}, 8);
        QVERIFY(waitForSteps(1));
        QVERIFY(m_window->simulation()->waitForIdle());
        // Paused, so that the paint Dry now starts from is the paint seen here.
        m_window->action(QStringLiteral("actionPauseSimulation"))->trigger();
        QVERIFY(m_window->simulation()->waitForIdle());
        const int layer = project()->layerIndex(s->shotId(), s->activeLayerId());
        const sim::CanvasState beforeDry = m_window->simulation()->liveStates()[std::size_t(layer)];
        QVERIFY(beforeDry.total(sim::Channel::Water) > 0.0);
        QTest::mouseClick(button(dock, QStringLiteral("dryNow")), Qt::LeftButton);
        QVERIFY(waitForSteps(2));
        QCOMPARE(stack()->text(1), ui::SimulationController::tr("Dry now"));
        const sim::CanvasState dried = activeCanvas();
        QCOMPARE(dried.total(sim::Channel::Water), 0.0);
        stack()->undo();
        QVERIFY(activeCanvas() == beforeDry);
        stack()->redo();
        QVERIFY(activeCanvas() == dried);
        m_window->action(QStringLiteral("actionPauseSimulation"))->trigger();
    }

    // The layer's drying speed follows the box's arrows at once, as one undo step (it once
    // waited for the box to lose focus: the status line went on saying x1.0).
    void layerDryingSpeedArrowsApplyAtOnce()
    {
        ui::DryingDock* dock = m_window->dryingDock();
        ui::ProjectSession* s = m_window->session();
        auto* box = dock->findChild<QDoubleSpinBox*>(QStringLiteral("layerDryingSpeed"));
        const int steps = stack()->count();
        for (int i = 0; i < 3; ++i)
            QTest::keyClick(box, Qt::Key_Up);
        QVERIFY(qAbs(s->activeLayer()->dryingSpeed - 1.3f) < 1e-5f);
        QCOMPARE(dock->statusText(), ui::DryingDock::tr("Drying \u00d7%1").arg(QStringLiteral("1.3")));
        QCOMPARE(stack()->count(), steps + 1); // merged
        stack()->undo();
        QCOMPARE(s->activeLayer()->dryingSpeed, 1.0f);
        QCOMPARE(box->value(), 1.0);
    }

    // Slow drying is still drying: x0.03, not x0.0.
    void dryingStatusShowsSlowSpeeds()
    {
        ui::ProjectSession* s = m_window->session();
        core::ProjectSettings st = project()->settings();
        st.dryingSpeed = 0.1f;
        stack()->push(new core::SetSettingsCommand(project(), st, QStringLiteral("slow")));
        core::Layer l = *s->activeLayer();
        l.dryingSpeed = 0.3f;
        stack()->push(new core::SetLayerCommand(project(), s->shotId(), l, QStringLiteral("slower")));
        QCOMPARE(m_window->dryingDock()->statusText(),
                 ui::DryingDock::tr("Drying \u00d7%1").arg(QStringLiteral("0.03")));
    }

    // Dry now on a locked layer changes nothing, and says why (it used to do nothing silently).
    void dryNowOnLockedLayerSaysSo()
    {
        ui::LayersDock* layers = m_window->layersDock();
        QTest::mouseClick(button(layers, QStringLiteral("lockLayer")), Qt::LeftButton);
        QVERIFY(m_window->session()->activeLayer()->locked);
        QVERIFY(m_window->simulation()->waitForIdle());
        QSignalSpy warned(m_window->simulation(), &ui::SimulationController::warning);
        const int steps = stack()->count();
        QTest::mouseClick(button(m_window->dryingDock(), QStringLiteral("dryNow")), Qt::LeftButton);
        QVERIFY(warned.count() == 1 || warned.wait(5000));
        QVERIFY(warned.first().first().toString().contains(m_window->session()->activeLayer()->name));
        QCOMPARE(stack()->count(), steps);
    }

    // The dock's "Show" box and View > Show Mask Overlay are one setting.
    void maskOverlayShowFollowsViewMenu()
    {
        ui::LayersDock* dock = m_window->layersDock();
        auto* show = dock->findChild<QCheckBox*>(QStringLiteral("maskOverlay"));
        QAction* menu = m_window->action(QStringLiteral("actionShowMask"));
        QVERIFY(show->isChecked() && menu->isChecked());
        QTest::mouseClick(show, Qt::LeftButton);
        QVERIFY(!show->isChecked());
        QVERIFY(!menu->isChecked());
        QVERIFY(!canvas()->isMaskOverlayVisible());
        menu->trigger();
        QVERIFY(show->isChecked());
        QVERIFY(canvas()->isMaskOverlayVisible());
        menu->trigger();
        QVERIFY(!show->isChecked());
        // Picking the mask brush shows the overlay, and both say so.
        QTest::mouseClick(button(dock, QStringLiteral("paintMask")), Qt::LeftButton);
        QVERIFY(canvas()->isMaskOverlayVisible());
        QVERIFY(show->isChecked());
        QVERIFY(menu->isChecked());
    }

    void saveOpenRoundTrip()
    {
        mouseStroke({10, 10}, {70, 50}, 10);
        QVERIFY(waitForSteps(1));
        QVERIFY(project()->isModified());
        const QString path = g_home->filePath(QStringLiteral("round.ugproj"));
        QSignalSpy saved(m_window.get(), &ui::MainWindow::projectSaved);
        QVERIFY(m_window->saveTo(path));
        // Saving first writes the live paint (still drying after the stroke) into the document.
        const sim::CanvasState painted = activeCanvas();
        QVERIFY(saved.wait(10000));
        QVERIFY(!project()->isModified());
        QCOMPARE(project()->filePath(), path);
        QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("round.ugproj")));
        QCOMPARE(ui::MainWindow::recentFiles().value(0), path);

        m_window->newDefaultProject();
        QVERIFY(!(activeCanvas() == painted));
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        QVERIFY(m_window->openFile(path));
        QVERIFY(opened.wait(10000));
        QVERIFY(activeCanvas() == painted);
        QVERIFY(!project()->isModified());
        QCOMPARE(project()->settings().geometry.width, 256);

        // A bad file: a clear message, the open project stays.
        const QString bad = g_home->filePath(QStringLiteral("bad.ugproj"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a project");
        f.close();
        QSignalSpy failed(m_window.get(), &ui::MainWindow::ioFailed);
        QTimer::singleShot(300, [] {
            if (QWidget* w = QApplication::activeModalWidget())
                w->close();
        });
        QVERIFY(m_window->openFile(bad));
        QVERIFY(failed.wait(10000));
        QVERIFY(failed.first().first().toString().contains(QStringLiteral("bad.ugproj")));
        QVERIFY(activeCanvas() == painted);
    }

    void paintLibraryStamp()
    {
        mouseStroke({10, 10}, {40, 40}, 8);
        QVERIFY(waitForSteps(1));
        ui::PaintLibraryDock* lib = m_window->paintLibraryDock();
        QString error;
        QVERIFY2(lib->saveActiveLayer(QStringLiteral("wash"), &error), qPrintable(error));
        const sim::CanvasState painted = activeCanvas(); // as saved: the paint as it was then
        m_window->action(QStringLiteral("actionBlankFrame"))->trigger();
        QCOMPARE(m_window->session()->frameIndex(), 1);
        QCOMPARE(pigmentTotal(activeCanvas()), 0.0);
        const int steps = stack()->count();
        QVERIFY2(lib->stampIntoActiveLayer(QStringLiteral("wash"), &error), qPrintable(error));
        QCOMPARE(stack()->count(), steps + 1);
        QVERIFY(activeCanvas() == painted);
        stack()->undo();
        QCOMPARE(pigmentTotal(activeCanvas()), 0.0);
    }

    // The library takes the paint as it is now: wet paint that went on moving after its last
    // stroke is what is saved, and what a stamp goes onto (and undo gives back). It once took
    // the stroke's end, and a stamp put the live frame back there.
    void paintLibraryTakesThePaintAsItIsNow()
    {
        ui::SimulationController* sim = m_window->simulation();
        ui::PaintLibraryDock* lib = m_window->paintLibraryDock();
        auto liveDiffers = [&](const sim::CanvasState& from) {
            const std::vector<sim::CanvasState> live = sim->liveStates();
            for (const sim::CanvasState& c : live)
                if (c.width() == from.width() && !(c == from) && pigmentTotal(c) > 0.0)
                    return true;
            return false;
        };
        mouseStroke({10, 30}, {60, 30}, 10);
        QVERIFY(waitForSteps(1));
        const sim::CanvasState strokeEnd = activeCanvas();
        QTRY_VERIFY_WITH_TIMEOUT(liveDiffers(strokeEnd), 10000);
        QString error;
        QVERIFY2(lib->saveActiveLayer(QStringLiteral("as it is now"), &error), qPrintable(error));
        QVERIFY(!(activeCanvas() == strokeEnd)); // the document took the live paint first
        const sim::CanvasState saved = activeCanvas();

        // A stamp onto a frame whose paint has moved on: undo gives back the moved paint.
        m_window->action(QStringLiteral("actionBlankFrame"))->trigger();
        QVERIFY(sim->waitForIdle());
        const int before = stack()->count();
        mouseStroke({20, 10}, {20, 50}, 10);
        QVERIFY(waitForSteps(before + 1));
        const sim::CanvasState strokeEnd2 = activeCanvas();
        QTRY_VERIFY_WITH_TIMEOUT(liveDiffers(strokeEnd2), 10000);
        // Paused, so that the moved paint the stamp goes onto is the paint seen here.
        m_window->action(QStringLiteral("actionPauseSimulation"))->trigger();
        QVERIFY(sim->waitForIdle());
        const ui::ProjectSession* session = m_window->session();
        const int layer = project()->layerIndex(session->shotId(), session->activeLayerId());
        const sim::CanvasState moved = sim->liveStates()[std::size_t(layer)];
        QVERIFY(!(moved == strokeEnd2));
        QVERIFY2(lib->stampIntoActiveLayer(QStringLiteral("as it is now"), &error), qPrintable(error));
        stack()->undo();
        QVERIFY(activeCanvas() == moved);
        QVERIFY(!(activeCanvas() == saved));
        m_window->action(QStringLiteral("actionPauseSimulation"))->trigger();
    }

    // A new substrate keeps the paint as it is now: wet paint that moved on after its last
    // stroke stays where it went (the frame was reloaded from the stroke's end).
    void substrateChangeKeepsTheLivePaint()
    {
        ui::SimulationController* sim = m_window->simulation();
        const int layer =
            project()->layerIndex(m_window->session()->shotId(), m_window->session()->activeLayerId());
        mouseStroke({10, 30}, {60, 30}, 10);
        QVERIFY(waitForSteps(1));
        const sim::CanvasState strokeEnd = activeCanvas();
        QTRY_VERIFY_WITH_TIMEOUT(!(sim->liveStates().at(std::size_t(layer)) == strokeEnd), 10000);
        m_window->action(QStringLiteral("actionPauseSimulation"))->setChecked(true);
        QVERIFY(sim->waitForIdle());
        const sim::CanvasState moved = sim->liveStates().at(std::size_t(layer));
        auto* substrate = m_window->paletteDock()->findChild<QComboBox*>(QStringLiteral("substrate"));
        const int rough = substrate->findData(int(sim::Substrate::Rough));
        substrate->setCurrentIndex(rough);
        Q_EMIT substrate->activated(rough);
        QCOMPARE(project()->settings().substrate, sim::Substrate::Rough);
        QVERIFY(sim->waitForIdle());
        QVERIFY(sim->liveStates().at(std::size_t(layer)) == moved);
        m_window->action(QStringLiteral("actionPauseSimulation"))->setChecked(false);
    }

    // Saving an asset under a name the library has asks before replacing it, and Delete asks
    // too (both once went ahead silently: a second "Wash" replaced the first).
    void paintLibraryAsksBeforeReplacing()
    {
        mouseStroke({10, 10}, {40, 40}, 8);
        QVERIFY(waitForSteps(1));
        ui::PaintLibraryDock* lib = m_window->paintLibraryDock();
        const QString name = QStringLiteral("replace me");
        QString error;
        QVERIFY2(lib->saveActiveLayer(name, &error), qPrintable(error));
        const sim::CanvasState painted = activeCanvas(); // as saved
        m_window->action(QStringLiteral("actionBlankFrame"))->trigger();
        QCOMPARE(pigmentTotal(activeCanvas()), 0.0);

        // By their labels, as the painter finds them.
        auto labelled = [lib](const QString& text) -> QAbstractButton* {
            for (QPushButton* b : lib->findChildren<QPushButton*>())
                if (b->text() == text)
                    return b;
            return nullptr;
        };
        QAbstractButton* save = labelled(ui::PaintLibraryDock::tr("Save layer\u2026"));
        QAbstractButton* del = labelled(ui::PaintLibraryDock::tr("Delete"));
        QVERIFY(save && del);
        bool asked = false;
        auto saveAs = [&](QMessageBox::StandardButton answer) {
            asked = false;
            answerDialogWhenShown<QInputDialog>([name](QInputDialog* d) {
                d->setTextValue(name);
                d->accept();
            });
            answerDialogWhenShown<QMessageBox>([&asked, answer](QMessageBox* box) {
                asked = true;
                box->button(answer)->click();
            });
            QTest::mouseClick(save, Qt::LeftButton);
        };
        // No: the asset keeps the painted layer.
        saveAs(QMessageBox::No);
        QVERIFY(asked);
        QVERIFY2(lib->stampIntoActiveLayer(name, &error), qPrintable(error));
        QVERIFY(activeCanvas() == painted);
        stack()->undo();
        QCOMPARE(pigmentTotal(activeCanvas()), 0.0);
        // Yes: replaced by this frame's bare layer.
        saveAs(QMessageBox::Yes);
        QVERIFY(asked);
        QVERIFY2(lib->stampIntoActiveLayer(name, &error), qPrintable(error));
        QCOMPARE(pigmentTotal(activeCanvas()), 0.0);

        auto* list = lib->findChild<QListWidget*>(QStringLiteral("assetList"));
        const QList<QListWidgetItem*> items = list->findItems(name, Qt::MatchExactly);
        QCOMPARE(items.size(), 1);
        list->setCurrentItem(items.first());
        answerDialogWhenShown<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::No)->click(); });
        QTest::mouseClick(del, Qt::LeftButton);
        QCOMPARE(list->findItems(name, Qt::MatchExactly).size(), 1);
        list->setCurrentItem(list->findItems(name, Qt::MatchExactly).first());
        answerDialogWhenShown<QMessageBox>([](QMessageBox* box) { box->button(QMessageBox::Yes)->click(); });
        QTest::mouseClick(del, Qt::LeftButton);
        QCOMPARE(list->findItems(name, Qt::MatchExactly).size(), 0);
    }

    void frameShortcuts()
    {
        ui::ProjectSession* s = m_window->session();
        QVERIFY(QTest::qWaitForWindowActive(m_window.get()));
        canvas()->setFocus();
        QTest::keyClick(m_window.get(), Qt::Key_N);
        QCOMPARE(s->frameCount(), 2);
        QCOMPARE(s->frameIndex(), 1);
        QTest::keyClick(m_window.get(), Qt::Key_Comma);
        QCOMPARE(s->frameIndex(), 0);
        QTest::keyClick(m_window.get(), Qt::Key_Period);
        QCOMPARE(s->frameIndex(), 1);
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(m_window->isFlipping());
        QTest::qWait(150);
        QTest::keyClick(m_window.get(), Qt::Key_Space);
        QVERIFY(!m_window->isFlipping());
    }

    void unsavedChangesPrompt()
    {
        mouseStroke({10, 10}, {30, 30}, 4);
        QVERIFY(waitForSteps(1));
        QVERIFY(m_window->isWindowModified());
        answerNextMessageBox(QMessageBox::Cancel);
        QVERIFY(!m_window->close());
        QVERIFY(m_window->isVisible());
        answerNextMessageBox(QMessageBox::Discard);
        QVERIFY(m_window->close());
    }

    void cancelledSaveKeepsTheFile()
    {
        mouseStroke({10, 10}, {30, 30}, 4);
        QVERIFY(waitForSteps(1));
        const QString path = g_home->filePath(QStringLiteral("cancel.ugproj"));
        QSignalSpy saved(m_window->io(), &ui::ProjectIo::saved);
        QVERIFY(m_window->saveTo(path));
        QVERIFY(saved.wait(10000));
        const sim::CanvasState first = activeCanvas();
        mouseStroke({40, 40}, {70, 50}, 6);
        QVERIFY(waitForSteps(2));
        QVERIFY(m_window->io()->save(project(), path));
        m_window->io()->cancel();
        QVERIFY(saved.wait(10000));
        const auto result = saved.last().at(1).value<core::ProjectStore::Result>();
        QVERIFY(result.cancelled);
        QVERIFY(project()->isModified());
        std::unique_ptr<core::Project> back;
        QVERIFY(core::ProjectStore::load(path, back).ok);
        const ui::ProjectSession* s = m_window->session();
        QVERIFY(*back->canvas(s->shotId(), s->frameId(), s->activeLayerId()) == first);
    }

    // ProjectIo stays busy from the start of a save or open until its result is taken on the
    // GUI thread: in the gap between the worker's end and the delivery of its result, neither
    // a save nor an open may start (the first one's result would be lost, a loaded project
    // leaked). The worker is waited for here without processing events, so the gap is held open.
    void projectIoIsBusyUntilItsResultIsHandled()
    {
        const QString path = g_home->filePath(QStringLiteral("busy.ugproj"));
        ui::ProjectIo io(m_window.get());
        QSignalSpy saved(&io, &ui::ProjectIo::saved);
        QSignalSpy loaded(&io, &ui::ProjectIo::loaded);
        std::unique_ptr<core::Project> back; // the receiver takes the loaded project
        connect(&io, &ui::ProjectIo::loaded, this,
                [&](const QString&, core::Project* p, const core::ProjectStore::Result&) { back.reset(p); });
        QVERIFY(io.save(project(), path, core::ProjectStore::SaveMode::Replace));
        QVERIFY(QThreadPool::globalInstance()->waitForDone(60000));
        QCOMPARE(saved.count(), 0);
        QVERIFY(io.isBusy());
        QVERIFY(io.isSaving());
        QVERIFY(!io.save(project(), path));
        QVERIFY(!io.load(path));
        QVERIFY(saved.wait(10000));
        QCOMPARE(saved.count(), 1);
        QVERIFY2(saved.last().at(1).value<core::ProjectStore::Result>().ok,
                 qPrintable(saved.last().at(1).value<core::ProjectStore::Result>().error));
        QVERIFY(!io.isBusy());

        QVERIFY(io.load(path));
        QVERIFY(QThreadPool::globalInstance()->waitForDone(60000));
        QCOMPARE(loaded.count(), 0);
        QVERIFY(io.isBusy());
        QVERIFY(!io.isSaving());
        QVERIFY(!io.save(project(), path));
        QVERIFY(!io.load(path));
        QVERIFY(loaded.wait(10000));
        QCOMPARE(loaded.count(), 1);
        const auto result = loaded.last().at(2).value<core::ProjectStore::Result>();
        QVERIFY2(result.ok, qPrintable(result.error));
        QVERIFY(back);
        QVERIFY(!io.isBusy());
        QCOMPARE(saved.count(), 1);
    }

    // A close while a project opens cancels the open and comes back: it still asks about
    // unsaved changes afterwards (the flag it set used to switch the prompt off for good).
    void closeDuringOpenStillAsksLater()
    {
        mouseStroke({10, 10}, {30, 30}, 4);
        QVERIFY(waitForSteps(1));
        const QString path = g_home->filePath(QStringLiteral("opening.ugproj"));
        QSignalSpy saved(m_window->io(), &ui::ProjectIo::saved);
        QVERIFY(m_window->saveTo(path));
        QVERIFY(saved.wait(10000));
        QSignalSpy loaded(m_window->io(), &ui::ProjectIo::loaded);
        {
            // The open stays under way until the close has asked (a small file could be read
            // before it, and the close would then not wait).
            const auto hold = holdWorkerPool();
            QVERIFY(m_window->openFile(path));
            QVERIFY(!m_window->close()); // busy: waits
        }
        QVERIFY(loaded.count() == 1 || loaded.wait(10000));
        QTRY_VERIFY(!m_window->io()->isBusy());
        QTest::qWait(50); // the close it queued has run by now
        // Whatever the open ended with (cancelled, or done first and then closed, the project
        // being clean), a later edit is asked about again.
        if (!m_window->isVisible()) {
            m_window->show();
            QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        }
        mouseStroke({40, 40}, {60, 50}, 4);
        QTRY_VERIFY(m_window->isWindowModified());
        answerNextMessageBox(QMessageBox::Cancel);
        QVERIFY(!m_window->close());
        QVERIFY(m_window->isVisible());
    }

    // An edit that merges into the top undo step while a save runs (an opacity drag) keeps
    // the project modified: the file holds the value from before it.
    void mergedEditDuringSaveStaysUnsaved()
    {
        const QString path = g_home->filePath(QStringLiteral("merged.ugproj"));
        const core::Id shot = m_window->session()->shotId(), layer = m_window->session()->activeLayerId();
        core::Layer l = *project()->layer(shot, layer);
        l.opacity = 0.5f;
        stack()->push(new core::SetLayerCommand(project(), shot, l, QStringLiteral("opacity"), 7));
        QSignalSpy saved(m_window->io(), &ui::ProjectIo::saved);
        QVERIFY(m_window->saveTo(path));
        l.opacity = 0.2f;
        const int index = stack()->index();
        stack()->push(new core::SetLayerCommand(project(), shot, l, QStringLiteral("opacity"), 7));
        QCOMPARE(stack()->index(), index); // merged into the step being saved
        QVERIFY(saved.wait(10000));
        QVERIFY(saved.last().at(1).value<core::ProjectStore::Result>().ok);
        QVERIFY(project()->isModified());
        std::unique_ptr<core::Project> back;
        QVERIFY(core::ProjectStore::load(path, back).ok);
        QCOMPARE(back->layer(shot, layer)->opacity, 0.5f);
    }

    // Save As onto another file replaces it, whatever it held (the user confirmed that in the
    // file dialog); an unwritable folder is named as such, with the path asked for.
    void saveAsReplacesAnotherFile()
    {
        const QString path = g_home->filePath(QStringLiteral("not-a-project.ugproj"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("some other program's file");
        }
        QSignalSpy saved(m_window->io(), &ui::ProjectIo::saved);
        QVERIFY(m_window->saveTo(path));
        QVERIFY(saved.wait(10000));
        const auto r = saved.last().at(1).value<core::ProjectStore::Result>();
        QVERIFY2(r.ok, qPrintable(r.error));
        std::unique_ptr<core::Project> back;
        QVERIFY(core::ProjectStore::load(path, back).ok);
        const QString locked = g_home->filePath(QStringLiteral("locked"));
        QVERIFY(QDir().mkpath(locked));
        QFile::setPermissions(locked, QFile::ReadOwner | QFile::ExeOwner);
        const QString inside = locked + QStringLiteral("/x.ugproj");
        if (!QFileInfo(locked).isWritable()) { // root may write anywhere
            const auto denied = core::ProjectStore::save(*project(), inside);
            QVERIFY(!denied.ok);
            QVERIFY2(denied.error.startsWith(inside + QStringLiteral(": the folder ")) &&
                         denied.error.endsWith(QStringLiteral("is not writable")),
                     qPrintable(denied.error));
        }
        QFile::setPermissions(locked, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        const auto missing =
            core::ProjectStore::save(*project(), g_home->filePath(QStringLiteral("no/such/x.ugproj")));
        QVERIFY(!missing.ok);
        QVERIFY2(missing.error.contains(QStringLiteral("does not exist")), qPrintable(missing.error));
    }

    // Undo waits for the stroke in progress: it began from the canvas an undo would replace and
    // brought the undone paint back when it ended.
    void undoDuringAStrokeWaits()
    {
        // Paused: the paint does not flow between the strokes, so undo gives back exactly the first.
        m_window->action(QStringLiteral("actionPauseSimulation"))->trigger();
        mouseStroke({10, 10}, {40, 20}, 6);
        QVERIFY(waitForSteps(1));
        const sim::CanvasState first = activeCanvas();
        QTest::qWait(8);
        sendMouse(QEvent::MouseButtonPress, at(50, 40), Qt::LeftButton, Qt::LeftButton);
        QTRY_VERIFY(m_window->simulation()->isStrokeActive());
        m_window->findChild<QAction*>(QStringLiteral("actionUndo"))->trigger();
        QCOMPARE(stack()->count(), 1);
        QCOMPARE(stack()->index(), 1); // not undone
        // Nor from the History view: a click on its first row (the state before any step).
        auto* history = m_window->findChild<QListView*>(QStringLiteral("historyView"));
        QVERIFY(history);
        const QRect row0 = history->visualRect(history->model()->index(0, 0));
        QTest::mouseClick(history->viewport(), Qt::LeftButton, {}, row0.center());
        QCOMPARE(stack()->index(), 1);
        for (int i = 1; i <= 4; ++i) {
            QTest::qWait(8);
            sendMouse(QEvent::MouseMove, at(50 + 3 * i, 40), Qt::NoButton, Qt::LeftButton);
        }
        QTest::qWait(8);
        sendMouse(QEvent::MouseButtonRelease, at(62, 40), Qt::LeftButton, Qt::NoButton);
        QVERIFY(waitForSteps(2));
        QVERIFY(pigmentTotal(activeCanvas()) > pigmentTotal(first) * 1.01);
        stack()->undo(); // the second stroke only
        QVERIFY(m_window->simulation()->waitForIdle());
        QVERIFY(activeCanvas() == first);
        m_window->action(QStringLiteral("actionPauseSimulation"))->trigger();
    }

    // A recovery copy with no live lock, what a crashed session leaves: of an untitled project,
    // or of a project's changes its file did not get (the copy names the file).
    void crashRecoveryOnStart_data()
    {
        QTest::addColumn<QString>("origin");
        QTest::newRow("untitled") << QString();
        QTest::newRow("a project's changes") << g_home->filePath(QStringLiteral("crashed/bird.ugproj"));
    }
    void crashRecoveryOnStart()
    {
        QFETCH(QString, origin);
        mouseStroke({10, 10}, {60, 40}, 8);
        QVERIFY(waitForSteps(1));
        const sim::CanvasState painted = activeCanvas();
        QDir().mkpath(core::Autosaver::recoveryDirectory());
        const QString orphan =
            core::Autosaver::recoveryDirectory() +
            (origin.isEmpty() ? QStringLiteral("/untitled-1-1.ugproj") : QStringLiteral("/bird-1-1.ugproj"));
        QVERIFY(core::ProjectStore::save(*project(), orphan).ok);
        if (!origin.isEmpty()) {
            QFile f(orphan + QStringLiteral(".origin"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(origin.toUtf8());
        }
        QCOMPARE(core::Autosaver::recoverableFiles(), QStringList{orphan});

        m_window->newDefaultProject();
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        QString question;
        answerDialogWhenShown<QMessageBox>([&question](QMessageBox* box) {
            question = box->text();
            box->button(QMessageBox::Yes)->click();
        });
        m_window->offerRecovery();
        QVERIFY(opened.wait(10000));
        QVERIFY2(origin.isEmpty() ? !question.contains(QLatin1String(".ugproj"))
                                  : question.contains(QDir::toNativeSeparators(origin)),
                 qPrintable(question));
        QTRY_VERIFY(project()->filePath().isEmpty());
        QVERIFY(activeCanvas() == painted);
        QVERIFY(m_window->isWindowModified()); // recovered work is unsaved work
        // The old copy goes once this session has written its own, without waiting for an
        // edit (a second crash before any edit used to lose the recovered work).
        QTRY_VERIFY(!QFile::exists(orphan));
        const QStringList copies =
            QDir(core::Autosaver::recoveryDirectory()).entryList({QStringLiteral("*.ugproj")});
        QCOMPARE(copies.size(), 1);
        std::unique_ptr<core::Project> again;
        QVERIFY(core::ProjectStore::load(
                    core::Autosaver::recoveryDirectory() + QLatin1Char('/') + copies.first(), again)
                    .ok);
        const ui::ProjectSession* session = m_window->session();
        const sim::CanvasState* copied =
            again->canvas(session->shotId(), session->frameId(), session->activeLayerId());
        QVERIFY(copied && *copied == painted);
        // The new copy still names the file the work was autosaved for, until it is saved.
        const QString newCopy = core::Autosaver::recoveryDirectory() + QLatin1Char('/') + copies.first();
        QCOMPARE(core::Autosaver::originOf(newCopy), origin);
        QVERIFY2(
            copies.first().startsWith(origin.isEmpty() ? QLatin1String("untitled-") : QLatin1String("bird-")),
            qPrintable(copies.first()));
        answerNextMessageBox(QMessageBox::Discard);
    }

    // Copies a crashed session left: opening the file they belong to offers them; a file saved
    // after its copy was made gets them back as separate work; Discard deletes only the copy
    // it asked about.
    void recoveryCopiesOfferedWithTheirFile_data()
    {
        QTest::addColumn<QString>("how");
        QTest::newRow("opening its file") << QStringLiteral("open");
        QTest::newRow("opening its file, saved since") << QStringLiteral("saved since");
        QTest::newRow("on start, discard keeps the older") << QStringLiteral("discard");
    }
    void recoveryCopiesOfferedWithTheirFile()
    {
        QFETCH(QString, how);
        const QString dir = core::Autosaver::recoveryDirectory();
        auto clearRecovery = [] { // the orphans; a live session's copy is its own to remove
            for (const QString& f : core::Autosaver::recoverableFiles())
                core::Autosaver::removeCopy(f);
        };
        clearRecovery();
        auto cleanUp = qScopeGuard(clearRecovery);
        QDir().mkpath(dir);
        const QString file =
            QFileInfo(g_home->filePath(QStringLiteral("crashed-with.ugproj"))).absoluteFilePath();
        QFile::remove(file);
        setOpacity(0.8f);
        {
            QSignalSpy saved(m_window.get(), &ui::MainWindow::projectSaved);
            QVERIFY(m_window->saveTo(file));
            QVERIFY(saved.wait(10000));
        }
        // What the crashed session's autosave left: the changes (opacity 0.3) and the origin.
        setOpacity(0.3f);
        const QString copy = dir + QStringLiteral("/crashed-with-1-2.ugproj");
        QVERIFY(core::ProjectStore::save(*project(), copy).ok);
        {
            QFile f(copy + QStringLiteral(".origin"));
            QVERIFY(f.open(QIODevice::WriteOnly));
            const qint64 stamp =
                how == QLatin1String("saved since") ? 1 : QFileInfo(file).lastModified().toMSecsSinceEpoch();
            f.write(file.toUtf8() + '\n' + QByteArray::number(stamp) + '\n');
        }
        QString older;
        if (how == QLatin1String("discard")) {
            older = dir + QStringLiteral("/untitled-1-1.ugproj");
            QVERIFY(core::ProjectStore::save(*project(), older).ok);
            QFile f(older);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.setFileTime(QDateTime::currentDateTime().addSecs(-3600),
                                  QFileDevice::FileModificationTime));
        }
        stack()->setClean();
        m_window->newDefaultProject();
        QString question;
        const bool discard = how == QLatin1String("discard");
        answerDialogWhenShown<QMessageBox>([&question, discard](QMessageBox* box) {
            question = box->text();
            box->button(discard ? QMessageBox::Discard : QMessageBox::Yes)->click();
        });
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        if (discard) {
            m_window->offerRecovery();
            QVERIFY2(question.contains(QLatin1String("1 older autosaved cop")), qPrintable(question));
            QVERIFY(!QFileInfo::exists(copy));
            QVERIFY(QFileInfo::exists(older)); // not shown, not deleted
            return;
        }
        QVERIFY(m_window->openFile(file));
        QVERIFY(opened.wait(10000)); // the file
        QTRY_VERIFY_WITH_TIMEOUT(!question.isEmpty(), 10000);
        QVERIFY2(question.contains(QDir::toNativeSeparators(file)), qPrintable(question));
        QCOMPARE(question.contains(QLatin1String("saved since")), how == QLatin1String("saved since"));
        QTRY_VERIFY_WITH_TIMEOUT(opened.count() == 2, 10000); // then the copy
        QCOMPARE(opened.last().at(0).toString(), copy);
        QVERIFY(project()->filePath().isEmpty());
        QVERIFY(m_window->isWindowModified());
        const core::Layer* l =
            project()->layer(m_window->session()->shotId(), m_window->session()->activeLayerId());
        QVERIFY(l);
        QCOMPARE(l->opacity, 0.3f);
        QCOMPARE(savedOpacity(file), 0.8f);
        // The session's own copy replaces the old one, naming the file only if it was not saved since.
        QTRY_VERIFY_WITH_TIMEOUT(!QFileInfo::exists(copy), 10000);
        const QStringList copies = QDir(dir).entryList({QStringLiteral("*.ugproj")});
        QCOMPARE(copies.size(), 1);
        QCOMPARE(core::Autosaver::originOf(dir + QLatin1Char('/') + copies.first()),
                 how == QLatin1String("saved since") ? QString() : file);
        answerNextMessageBox(QMessageBox::Discard);
    }

    // "Save" in the unsaved-changes prompt saves, then carries out what the user asked for.
    void promptSaveThenCarriesOn_data()
    {
        QTest::addColumn<QString>("action");
        QTest::newRow("open recent") << QStringLiteral("recent");
        QTest::newRow("open") << QStringLiteral("open");
        QTest::newRow("new") << QStringLiteral("new");
    }
    void promptSaveThenCarriesOn()
    {
        QFETCH(QString, action);
        // Files of this row's own: each row's window saves its own first project.
        const QString a = g_home->filePath(QStringLiteral("carry-a-%1.ugproj").arg(action));
        const QString b = g_home->filePath(QStringLiteral("carry-b-%1.ugproj").arg(action));
        twoProjectsEdited(a, b);
        QSignalSpy saved(m_window.get(), &ui::MainWindow::projectSaved);
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        answerNextMessageBox(QMessageBox::Save);
        if (action == QLatin1String("recent")) {
            QAction* recent = recentAction(b);
            QVERIFY(recent);
            recent->trigger();
        } else if (action == QLatin1String("open")) {
            answerDialogWhenShown<QFileDialog>([b](QFileDialog* d) {
                // selectFile() leaves the file name box alone while it has the focus (which it
                // gets when the dialog's window is activated, sooner or later): type the path.
                auto* name = d->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
                QVERIFY(name);
                name->setText(b);
                static_cast<QDialog*>(d)->accept(); // protected in QFileDialog
            });
            m_window->action(QStringLiteral("actionOpen"))->trigger();
        } else {
            answerDialogWhenShown<ui::NewProjectDialog>([](ui::NewProjectDialog* d) { d->accept(); });
            m_window->action(QStringLiteral("actionNew"))->trigger();
        }
        QVERIFY(saved.count() == 1 || saved.wait(10000));
        QCOMPARE(saved.first().first().toString(), a);
        QCOMPARE(savedOpacity(a), 0.5f);
        if (action == QLatin1String("new")) {
            QTRY_VERIFY_WITH_TIMEOUT(project()->filePath().isEmpty(), 10000);
        } else {
            QVERIFY(opened.count() == 1 || opened.wait(10000));
            QCOMPARE(opened.first().first().toString(), b);
            QCOMPARE(project()->filePath(), b);
        }
        QVERIFY(!m_window->isWindowModified());
    }

    // A prompted save that is cancelled opens nothing: the project stays, and the status bar
    // says so.
    void promptSaveCancelledStays()
    {
        const QString a = g_home->filePath(QStringLiteral("stay-a.ugproj"));
        const QString b = g_home->filePath(QStringLiteral("stay-b.ugproj"));
        twoProjectsEdited(a, b);
        QSignalSpy saved(m_window->io(), &ui::ProjectIo::saved);
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        {
            auto hold = holdWorkerPool();
            answerNextMessageBox(QMessageBox::Save);
            QAction* recent = recentAction(b);
            QVERIFY(recent);
            recent->trigger();
            QVERIFY(m_window->io()->isSaving());
            m_window->io()->cancel();
        }
        QVERIFY(saved.wait(10000));
        QVERIFY(saved.first().at(1).value<core::ProjectStore::Result>().cancelled);
        QTest::qWait(200);
        QCOMPARE(opened.count(), 0);
        QCOMPARE(project()->filePath(), a);
        QVERIFY(m_window->isWindowModified());
        QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("stays open")),
                 qPrintable(m_window->statusBar()->currentMessage()));
    }

    // Save while a save runs is not dropped: it says so and saves the latest state after it.
    // An autosave writes a recovery copy, never the project's file: the window stays modified,
    // closing or opening another project asks, Discard leaves the file as it was last saved,
    // and whatever the answer the copy is no longer offered (the work is in the file, or was
    // given up); a save keeps it, dormant, for the next autosave to add to.
    void autosaveLeavesTheFileUntilSaved_data()
    {
        QTest::addColumn<QString>("action");
        QTest::addColumn<int>("answer"); // to the unsaved-changes question
        QTest::newRow("close, discard") << QStringLiteral("close") << int(QMessageBox::Discard);
        QTest::newRow("close, save") << QStringLiteral("close") << int(QMessageBox::Save);
        QTest::newRow("open, discard") << QStringLiteral("open") << int(QMessageBox::Discard);
        QTest::newRow("new, discard") << QStringLiteral("new") << int(QMessageBox::Discard);
        QTest::newRow("save") << QStringLiteral("save") << int(QMessageBox::NoButton);
    }
    void autosaveLeavesTheFileUntilSaved()
    {
        QFETCH(QString, action);
        QFETCH(int, answer);
        const QString path = g_home->filePath(QStringLiteral("autosaved.ugproj"));
        const QString other = g_home->filePath(QStringLiteral("other-autosaved.ugproj"));
        QFile::remove(path);
        QFile::remove(other);
        setOpacity(0.8f);
        for (const QString& file : {other, path}) { // both in the recent files
            QSignalSpy first(m_window.get(), &ui::MainWindow::projectSaved);
            QVERIFY(m_window->saveTo(file));
            QVERIFY(first.wait(10000));
        }
        QTRY_VERIFY(!m_window->isWindowModified());
        setOpacity(0.3f);
        core::Autosaver* autosaver = m_window->autosaver();
        QSignalSpy autosaved(autosaver, &core::Autosaver::saved);
        autosaver->saveNow();
        QVERIFY(autosaved.wait(10000));
        const QString copy = autosaver->recoveryPath();
        QCOMPARE(autosaved.first().at(0).toString(), copy);
        QCOMPARE(core::Autosaver::originOf(copy), QFileInfo(path).absoluteFilePath());
        QCOMPARE(savedOpacity(path), 0.8f); // the file is as it was saved
        QCOMPARE(savedOpacity(copy), 0.3f);
        QVERIFY(m_window->isWindowModified());
        bool asked = false;
        answerDialogWhenShown<QMessageBox>([&asked, answer](QMessageBox* box) {
            asked = true;
            box->button(QMessageBox::StandardButton(answer))->click();
        });
        if (action == QLatin1String("new"))
            answerDialogWhenShown<ui::NewProjectDialog>([](ui::NewProjectDialog* d) { d->accept(); });
        QSignalSpy saved(m_window.get(), &ui::MainWindow::projectSaved);
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        if (action == QLatin1String("save")) {
            QVERIFY(m_window->saveTo(path));
            QVERIFY(saved.wait(10000));
        } else if (action == QLatin1String("open")) {
            QAction* recent = nullptr; // File > Open Recent > other-autosaved.ugproj
            for (QAction* a : m_window->findChildren<QAction*>())
                if (a->toolTip() == other)
                    recent = a;
            QVERIFY(recent);
            recent->trigger();
            QVERIFY(opened.count() == 1 || opened.wait(10000));
        } else if (action == QLatin1String("new")) {
            m_window->action(QStringLiteral("actionNew"))->trigger();
        } else {
            m_window->close();
            if (answer == int(QMessageBox::Save)) // the close comes back once saved
                QVERIFY(saved.count() == 1 || saved.wait(10000));
            QTRY_VERIFY(!m_window->isVisible());
        }
        QCOMPARE(asked, action != QLatin1String("save"));
        const bool kept = action == QLatin1String("save") || answer == int(QMessageBox::Save);
        QCOMPARE(savedOpacity(path), kept ? 0.3f : 0.8f);
        if (action == QLatin1String("save")) // kept, marked as holding nothing to recover, for
            QVERIFY(QFileInfo::exists(copy + QStringLiteral(".dormant"))); // the next autosave to add to
        else
            QTRY_VERIFY(!QFileInfo::exists(copy));
        QVERIFY(!QFileInfo::exists(copy + QStringLiteral(".origin")));
        QVERIFY(!core::Autosaver::recoverableFiles().contains(copy));
    }

    void saveDuringSaveIsQueued()
    {
        const QString path = g_home->filePath(QStringLiteral("queued.ugproj"));
        setOpacity(0.5f);
        QSignalSpy saved(m_window->io(), &ui::ProjectIo::saved);
        {
            auto hold = holdWorkerPool();
            QVERIFY(m_window->saveTo(path));
            QVERIFY(m_window->io()->isSaving());
            setOpacity(0.25f); // after the first save's snapshot
            QVERIFY(m_window->saveTo(path));
            QVERIFY2(m_window->statusBar()->currentMessage().contains(QStringLiteral("already under way")),
                     qPrintable(m_window->statusBar()->currentMessage()));
        }
        QTRY_COMPARE_WITH_TIMEOUT(saved.count(), 2, 10000);
        QVERIFY(saved.at(0).at(1).value<core::ProjectStore::Result>().ok);
        QVERIFY(saved.at(1).at(1).value<core::ProjectStore::Result>().ok);
        QCOMPARE(savedOpacity(path), 0.25f);
        QTRY_VERIFY(!m_window->isWindowModified());
        QVERIFY(!m_window->io()->isBusy());
    }

    // Recovered work is unsaved work, but only until another project takes its place.
    void otherProjectAfterRecoveryIsClean()
    {
        const QString recoveryDir = core::Autosaver::recoveryDirectory();
        auto clearRecovery = [recoveryDir] {
            for (const QString& f : QDir(recoveryDir).entryList({QStringLiteral("*.ugproj")}))
                QFile::remove(recoveryDir + QLatin1Char('/') + f);
        };
        clearRecovery();
        auto cleanUp = qScopeGuard(clearRecovery);
        const QString other = g_home->filePath(QStringLiteral("after-recovery.ugproj"));
        QVERIFY(core::ProjectStore::save(*project(), other).ok);
        setOpacity(0.5f);
        QDir().mkpath(recoveryDir);
        const QString orphan = recoveryDir + QStringLiteral("/untitled-2-1.ugproj");
        QVERIFY(core::ProjectStore::save(*project(), orphan).ok);
        QCOMPARE(core::Autosaver::recoverableFiles(), QStringList{orphan});

        m_window->newDefaultProject();
        QSignalSpy opened(m_window.get(), &ui::MainWindow::projectOpened);
        answerNextMessageBox(QMessageBox::Yes);
        m_window->offerRecovery();
        QVERIFY(opened.wait(10000));
        QTRY_VERIFY(m_window->isWindowModified());

        QVERIFY(m_window->openFile(other));
        QVERIFY(opened.wait(10000));
        QCOMPARE(project()->filePath(), other);
        QVERIFY(!m_window->isWindowModified());
        m_window->newDefaultProject();
        QVERIFY(!m_window->isWindowModified());
        answerNextMessageBox(QMessageBox::Cancel); // should the prompt come, it keeps the window
        QVERIFY(m_window->close());
    }

    void dockLayoutRestored()
    {
        QDockWidget* drying = m_window->findChild<QDockWidget*>(QStringLiteral("DryingDock"));
        QVERIFY(drying && drying->isVisible());
        drying->hide();
        stack()->setClean();
        QVERIFY(m_window->close());
        m_window = std::make_unique<ui::MainWindow>();
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        drying = m_window->findChild<QDockWidget*>(QStringLiteral("DryingDock"));
        QVERIFY(drying && !drying->isVisible());
        drying->show();
    }

    void newProjectDialog()
    {
        ui::NewProjectDialog dialog;
        dialog.setCanvas(2048, 1024, 300.0, 150.0);
        const core::ProjectSettings s = dialog.settings();
        QCOMPARE(s.geometry.width, 2048);
        QCOMPARE(s.geometry.height, 1024);
        QCOMPARE(s.geometry.widthMm, 300.0);
        QCOMPARE(s.geometry.heightMm, 150.0); // square cells: height follows
        QCOMPARE(s.fps, 24.0);
        QVERIFY(!s.palette.empty());
        // A height the 0.1 mm box cannot show exactly (117.1875 mm) still makes a project: the
        // box's rounded 117.2 mm used to be refused as "cells must be square".
        dialog.setCanvas(1024, 600, 200.0, 0.0);
        QCOMPARE(dialog.settings().geometry.heightMm, 117.1875);
        QVERIFY(core::Project::create(dialog.settings(), 1, 1, 1, 1) != nullptr);
        auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        QVERIFY(ok->isEnabled());
        // Without "Square cells", a height that does not match waits with OK off and says why.
        dialog.findChild<QCheckBox*>(QStringLiteral("newSquare"))->setChecked(false);
        dialog.findChild<QDoubleSpinBox*>(QStringLiteral("newHeightMm"))->setValue(150.0);
        QVERIFY(!ok->isEnabled());
        bool said = false;
        for (const QLabel* l : dialog.findChildren<QLabel*>())
            said = said || l->text().contains(QStringLiteral("117.19 mm high"));
        QVERIFY(said);
        dialog.findChild<QDoubleSpinBox*>(QStringLiteral("newHeightMm"))->setValue(117.2);
        QVERIFY(ok->isEnabled());
    }

    void pigmentDialogSwatch()
    {
        ui::PigmentDialog dialog;
        dialog.setName(QStringLiteral("Rust"));
        dialog.setSwatch(QColor(200, 120, 90), QColor(60, 30, 25));
        QVERIFY(dialog.isValid());
        const sim::Pigment p = dialog.pigment();
        QCOMPARE(QString::fromStdString(p.name), QStringLiteral("Rust"));
        QVERIFY(p.K[2] > p.K[0]); // reddish: blue is absorbed most
        QVERIFY(p.S[0] > 0.0f);
        // Darker over white than over black cannot be a paint layer: refused with a reason.
        dialog.setSwatch(QColor(40, 40, 40), QColor(90, 90, 90));
        QVERIFY(!dialog.isValid());
        QVERIFY(!dialog.findChild<QLabel*>(QStringLiteral("pigmentError"))->text().isEmpty());
        dialog.setKS({0.2f, 0.5f, 0.9f}, {0.1f, 0.1f, 0.1f});
        QVERIFY(dialog.isValid());

        // Adding it to the palette is one undo step and shows in the list.
        core::ProjectSettings s = project()->settings();
        const int before = int(s.palette.size());
        s.palette.push_back(dialog.pigment());
        stack()->push(new core::SetSettingsCommand(project(), s, QStringLiteral("Add pigment")));
        QCOMPARE(m_window->paletteDock()->pigmentList()->count(), before + 1);
        stack()->undo();
        QCOMPARE(m_window->paletteDock()->pigmentList()->count(), before);
    }

    // A swatch that cannot be paint is refused with a reason the painter can act on, in the
    // dialog's words (it was the simulator's English: "swatch red channel needs 0 < Rb < Rw < 1").
    void pigmentSwatchErrorIsTheDialogs()
    {
        ui::PigmentDialog dialog;
        dialog.setSwatch(QColor(100, 100, 100), QColor(200, 200, 200));
        QVERIFY(!dialog.isValid());
        const QString expected =
            ui::PigmentDialog::tr("This swatch cannot be a paint layer: %1")
                .arg(ui::PigmentDialog::tr(
                         "In %1, the swatch over black must be darker than over white, and neither "
                         "may be pure black or pure white.")
                         .arg(ui::PigmentDialog::tr("red")));
        QCOMPARE(dialog.findChild<QLabel*>(QStringLiteral("pigmentError"))->text(), expected);
        dialog.setSwatch(QColor(200, 120, 255), QColor(60, 30, 25)); // pure white in blue
        QCOMPARE(
            dialog.findChild<QLabel*>(QStringLiteral("pigmentError"))->text(),
            ui::PigmentDialog::tr("This swatch cannot be a paint layer: %1")
                .arg(ui::PigmentDialog::tr("In %1, the swatch over black must be darker than over white, and "
                                           "neither may be pure black or pure white.")
                         .arg(ui::PigmentDialog::tr("blue"))));
    }

    // In French the new-project dialog's rows say different things (the canvas's cells and the
    // substrate were both "Support"), and the pigment dialog's reason is French.
    void frenchLabelsAreDistinct()
    {
        qputenv("UG_TRANSLATIONS_DIR", QByteArrayLiteral(UG_BINARY_DIR "/share/underglass/translations"));
        const QString before = ui::LanguageSetting::chosenLanguage();
        ui::LanguageSetting::setChosenLanguage(QStringLiteral("fr"));
        auto restore = qScopeGuard([before] { restoreLanguage(before); });
        QVERIFY(ui::LanguageSetting::installTranslators(*qApp).startsWith(QLatin1String("fr")));
        ui::NewProjectDialog d;
        QStringList labels;
        for (QLabel* l : d.findChildren<QLabel*>())
            if (auto* form = qobject_cast<QFormLayout*>(d.layout()->itemAt(0)->layout());
                form && form->indexOf(l) >= 0 && !l->text().isEmpty())
                labels << l->text();
        QVERIFY(labels.size() >= 6);
        QCOMPARE(QSet<QString>(labels.begin(), labels.end()).size(), labels.size());

        ui::PigmentDialog pigment;
        pigment.setSwatch(QColor(100, 100, 100), QColor(200, 200, 200));
        const QString reason = pigment.findChild<QLabel*>(QStringLiteral("pigmentError"))->text();
        QVERIFY2(!reason.contains(QLatin1String("swatch")) && !reason.contains(QLatin1String("channel")),
                 qPrintable(reason));
        QVERIFY2(reason.contains(QLatin1String("rouge")), qPrintable(reason));
    }

    // Every button of the main toolbar is on it at 1600 pixels, in each language: none behind
    // the overflow arrow (French ran past it with the menus' full texts), the full text in
    // the tooltip.
    void toolbarFitsIn1600Pixels_data()
    {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("French") << QStringLiteral("fr");
        QTest::newRow("Dutch") << QStringLiteral("nl");
    }
    void toolbarFitsIn1600Pixels()
    {
        QFETCH(QString, language);
        stack()->setClean();
        m_window->close();
        m_window.reset();
        qputenv("UG_TRANSLATIONS_DIR", QByteArrayLiteral(UG_BINARY_DIR "/share/underglass/translations"));
        const QString before = ui::LanguageSetting::chosenLanguage();
        ui::LanguageSetting::setChosenLanguage(language);
        auto restore = qScopeGuard([before] { restoreLanguage(before); });
        QVERIFY(ui::LanguageSetting::installTranslators(*qApp).startsWith(language));
        m_window = std::make_unique<ui::MainWindow>();
        m_window->resize(1600, 900);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        QCOMPARE(m_window->width(), 1600);
        auto* bar = m_window->findChild<QToolBar*>(QStringLiteral("MainToolBar"));
        QVERIFY(bar && bar->isVisible());
        QTRY_VERIFY(bar->width() > 1000);
        int buttons = 0;
        for (QAction* a : bar->actions()) {
            if (a->isSeparator())
                continue;
            QWidget* w = bar->widgetForAction(a);
            QVERIFY2(w && w->isVisible(), qPrintable(a->objectName()));
            QVERIFY2(bar->rect().contains(w->geometry()), qPrintable(a->objectName()));
            QVERIFY2(a->toolTip().size() >= a->iconText().size(), qPrintable(a->objectName()));
            ++buttons;
        }
        QCOMPARE(buttons, 12);
        auto* more = bar->findChild<QToolButton*>(QStringLiteral("qt_toolbar_ext_button"));
        QVERIFY(!more || !more->isVisible());
    }

    void referenceAboveAndBelow()
    {
        QImage red(64, 48, QImage::Format_RGB32);
        red.fill(QColor(220, 30, 30));
        QByteArray png;
        QBuffer buf(&png);
        buf.open(QIODevice::WriteOnly);
        red.save(&buf, "PNG");
        core::ReferenceImage ref;
        ref.data = png;
        ref.opacity = 1.0f;
        ref.above = true;
        const core::Id shot = m_window->session()->shotId();
        stack()->push(new core::SetReferenceCommand(project(), shot, ref));
        QVERIFY(m_window->action(QStringLiteral("actionReferenceAbove"))->isChecked());
        auto centre = [this] {
            QTest::qWait(100);
            const QImage gl = canvas()->grabFramebuffer();
            const QPointF c = canvas()->canvasToWidget().map(QPointF(40, 30)) * (gl.width() / double(canvas()->width()));
            return QColor(gl.pixel(c.toPoint()));
        };
        QColor c = centre();
        QVERIFY2(c.red() > 180 && c.green() < 80, qPrintable(c.name()));
        // Under the glass at half opacity: a light red seen through clear glass.
        ref.above = false;
        ref.opacity = 0.5f;
        stack()->push(new core::SetReferenceCommand(project(), shot, ref));
        c = centre();
        QVERIFY2(c.red() > 200 && c.green() > 90 && c.green() < 200, qPrintable(c.name()));
        m_window->action(QStringLiteral("actionShowReference"))->trigger(); // hide it
        c = centre();
        QVERIFY2(c.green() > 200, qPrintable(c.name()));
    }

    void rendersNotBlank()
    {
        // Real paint of several pigments, then a screenshot of the whole window.
        for (int i = 0; i < 3; ++i) {
            m_window->paletteDock()->setCurrentPigment(i * 4);
            m_window->toolsDock()->setPigment(i * 4);
            mouseStroke({10.0 + 20 * i, 10}, {20.0 + 20 * i, 50}, 8);
        }
        QVERIFY(waitForSteps(3));
        const quint64 serial = m_window->simulation()->imageSerial();
        QTRY_VERIFY_WITH_TIMEOUT(m_window->simulation()->imageSerial() > serial || serial > 0, 5000);
        QTest::qWait(200);
        const QImage shot = m_window->grab().toImage();
        QVERIFY(!shot.isNull());
        const QImage gl = canvas()->grabFramebuffer();
        QVERIFY(!gl.isNull());
        // The canvas shows paint: pixels inside the canvas differ from the bare glass.
        QSet<QRgb> colours;
        const QRect r = canvas()->canvasToWidget().mapRect(QRectF(0, 0, 80, 60)).toRect().intersected(gl.rect());
        const double scale = gl.width() / double(canvas()->width());
        for (int y = r.top(); y < r.bottom(); y += 3)
            for (int x = r.left(); x < r.right(); x += 3)
                colours.insert(gl.pixel(int(x * scale), int(y * scale)) & 0xF0F0F0);
        QVERIFY2(colours.size() > 20, qPrintable(QString::number(colours.size())));
        QSet<QRgb> window;
        for (int y = 0; y < shot.height(); y += 7)
            for (int x = 0; x < shot.width(); x += 7)
                window.insert(shot.pixel(x, y));
        QVERIFY(window.size() > 50);
        if (qEnvironmentVariableIsSet("UG_SCREENSHOT"))
            shot.save(qEnvironmentVariable("UG_SCREENSHOT"));
    }
};

int main(int argc, char** argv)
{
    // Settings, recent files, recovery copies and the paint library go to a private home.
    QTemporaryDir home;
    g_home = &home;
    qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("UnderglassTest"));
    QApplication::setApplicationName(QStringLiteral("tst_mainwindow"));
    TestMainWindow t;
    return QTest::qExec(&t, argc, argv);
}

#include "tst_mainwindow.moc"

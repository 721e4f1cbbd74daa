#pragma once
// The main window under a private X server, with what the timeline and recording tests drive
// it through: a small project, mouse strokes on the canvas in millimetres, the undo steps they
// make, the frames' paint, the actions by name. A test class derives from it and opens the
// window in init() and closes it in cleanup().
#include <ui/CanvasView.h>
#include <ui/FlipbookCache.h>
#include <ui/FlipbookPlayer.h>
#include <ui/FrameOperations.h>
#include <ui/FrameRenderer.h>
#include <ui/GuidesDock.h>
#include <ui/MainWindow.h>
#include <ui/OnionSkinCache.h>
#include <ui/PaintLibraryDock.h>
#include <ui/ProjectSession.h>
#include <ui/RippleDiffDialog.h>
#include <ui/RippleRunner.h>
#include <ui/SimulationController.h>
#include <ui/TimelineDock.h>
#include <ui/ToolsDock.h>

#include <core/ColorConfig.h>
#include <core/OnionSkin.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/Resimulator.h>
#include <core/TimelineModel.h>
#include <core/commands/FrameCommands.h>
#include <core/commands/LayerCommands.h>
#include <input/SessionReader.h>
#include <input/SessionWriter.h>

#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QHeaderView>
#include <QScreen>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <functional>

namespace ug::test {

class TimelineHarness : public QObject
{
protected:
    std::unique_ptr<ui::MainWindow> m_window;

    core::Project* project() const { return m_window->session()->project(); }
    ui::ProjectSession* session() const { return m_window->session(); }
    QUndoStack* stack() const { return project()->undoStack(); }
    ui::CanvasView* canvas() const { return m_window->canvas(); }
    ui::SimulationController* sim() const { return m_window->simulation(); }
    const core::Shot& shot() const { return *session()->shot(); }
    const sim::CanvasState& canvasOf(int frame, int layer) const
    {
        return shot().frames[std::size_t(frame)].canvases[std::size_t(layer)];
    }
    int activeLayerIndex() const
    {
        return project()->layerIndex(session()->shotId(), session()->activeLayerId());
    }
    QPoint at(double xMm, double yMm) const
    {
        return canvas()->canvasToWidget().map(QPointF(xMm, yMm)).toPoint();
    }
    void smallProject(int layers = 1)
    {
        core::ProjectSettings s;
        s.name = QStringLiteral("timeline");
        s.geometry = sim::CanvasGeometry{128, 96, 80.0, 60.0};
        s.palette = core::Palette::defaultPalette();
        m_window->setProject(core::Project::create(s, 1, 1, 1, layers));
        QVERIFY(sim()->waitForIdle());
    }
    void mouseStroke(QPointF fromMm, QPointF toMm, int steps = 10)
    {
        QTest::mousePress(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(fromMm.x(), fromMm.y()),
                          8);
        for (int i = 1; i <= steps; ++i) {
            const QPointF p = fromMm + (toMm - fromMm) * (double(i) / steps);
            QTest::mouseMove(canvas()->inputWindow(), at(p.x(), p.y()), 8);
        }
        QTest::mouseRelease(canvas()->inputWindow(), Qt::LeftButton, Qt::NoModifier, at(toMm.x(), toMm.y()),
                            8);
    }
    bool waitForSteps(int count)
    {
        if (!sim()->waitForIdle())
            return false;
        QElapsedTimer t;
        t.start();
        while (stack()->count() != count && t.elapsed() < 5000)
            QTest::qWait(10);
        if (stack()->count() != count)
            qWarning("undo steps: %d, expected %d", int(stack()->count()), count);
        return stack()->count() == count;
    }
    static double pigment(const sim::CanvasState& c)
    {
        double sum = 0.0;
        for (int k = 0; k < c.pigmentSlots(); ++k)
            sum += c.totalSuspended(k) + c.totalDeposited(k);
        return sum;
    }
    // What the X server shows (the native GL canvas included, which QWidget::grab misses).
    QImage screen() const
    {
        const QRect r = m_window->frameGeometry();
        return QGuiApplication::primaryScreen()->grabWindow(0, r.x(), r.y(), r.width(), r.height()).toImage();
    }
    QAction* act(const char* name) const { return m_window->action(QLatin1String(name)); }
    QTableView* timeline() const { return m_window->timelineDock()->view(); }
    QPoint cellCentre(int row, int column) const
    {
        return timeline()->visualRect(timeline()->model()->index(row, column)).center();
    }
    // The framebuffer pixel over a canvas point.
    QColor framebufferAt(const QImage& fb, double xMm, double yMm) const
    {
        const double scale = fb.width() / double(canvas()->width());
        const QPointF p = canvas()->canvasToWidget().map(QPointF(xMm, yMm)) * scale;
        return fb.pixelColor(int(p.x()), int(p.y()));
    }
    bool waitForImage()
    {
        const quint64 serial = sim()->imageSerial();
        QElapsedTimer t;
        t.start();
        while (sim()->imageSerial() <= serial && t.elapsed() < 5000)
            QTest::qWait(10);
        QTest::qWait(100);
        return sim()->imageSerial() > serial;
    }
    void setBrush(core::ToolId tool = core::ToolId::Brush, double size = 6.0)
    {
        m_window->toolsDock()->setActiveTool(tool);
        core::ToolSettings s = core::ToolSettings::defaultsFor(tool);
        s.sizeMm = size;
        if (tool == core::ToolId::Brush)
            s.load = 1.0;
        m_window->toolsDock()->setSettings(tool, s);
    }

    // Sets layer 0's properties through the undo stack, as the layers dock does.
    void editLayer(const std::function<void(core::Layer&)>& edit)
    {
        core::Layer l = shot().layers[0];
        edit(l);
        stack()->push(new core::SetLayerCommand(project(), session()->shotId(), l, QStringLiteral("edit")));
    }
    static double maxDifference(const sim::Image& a, const sim::Image& b)
    {
        if (a.pixels.size() != b.pixels.size())
            return 1e9;
        double d = 0.0;
        for (std::size_t i = 0; i < a.pixels.size(); ++i)
            d = std::max(d, double(std::abs(a.pixels[i] - b.pixels[i])));
        return d;
    }
    // Paint on frame 0, a blank frame 1 current, the onion skin showing frame 0 under it.
    void onionOverPaintedFrame()
    {
        mouseStroke({20, 30}, {60, 30});
        QVERIFY(waitForSteps(1));
        act("actionBlankFrame")->trigger();
        QCOMPARE(session()->frameIndex(), 1);
        QVERIFY(sim()->waitForIdle());
        core::OnionSkinSettings s = m_window->onionSkin()->settings();
        s.before = 1;
        s.after = 0;
        m_window->onionSkin()->setSettings(s);
    }

    void openWindow()
    {
        m_window = std::make_unique<ui::MainWindow>();
        m_window->resize(1400, 950);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_window->activateWindow();
        smallProject();
        setBrush();
    }
    void closeWindow()
    {
        if (project())
            stack()->setClean();
        m_window->close();
        m_window.reset();
    }
};

} // namespace ug::test

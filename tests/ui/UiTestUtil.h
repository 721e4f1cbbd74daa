#pragma once
// What the window tests share: a mouse stroke in canvas millimetres through the canvas's
// input window, waiting until the worker has delivered a given undo index, and a main()
// that gives the test a private home (settings, recovery copies, paint library).
#include <ui/CanvasView.h>
#include <ui/SimulationController.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

namespace ug::test {

inline QPoint canvasPoint(ui::CanvasView* canvas, QPointF mm)
{
    return canvas->canvasToWidget().map(mm).toPoint();
}

// `steps` moves 8 ms apart on QTest's event clock (the router keeps that spacing).
inline void mouseStroke(ui::CanvasView* canvas, QPointF fromMm, QPointF toMm, int steps = 8)
{
    QWindow* w = canvas->inputWindow();
    QTest::mousePress(w, Qt::LeftButton, Qt::NoModifier, canvasPoint(canvas, fromMm), 8);
    for (int i = 1; i <= steps; ++i)
        QTest::mouseMove(w, canvasPoint(canvas, fromMm + (toMm - fromMm) * (double(i) / steps)), 8);
    QTest::mouseRelease(w, Qt::LeftButton, Qt::NoModifier, canvasPoint(canvas, toMm), 8);
}

// The worker is idle and the undo stack stands at `index` (strokes are delivered queued).
inline bool settleTo(ui::SimulationController* sim, QUndoStack* stack, int index, int timeoutMs = 8000)
{
    if (!sim->waitForIdle(timeoutMs))
        return false;
    QElapsedTimer t;
    t.start();
    while (stack->index() != index && t.elapsed() < timeoutMs)
        QTest::qWait(10);
    if (stack->index() != index)
        qWarning("undo index %d, expected %d", int(stack->index()), index);
    return stack->index() == index && sim->waitForIdle(timeoutMs);
}

} // namespace ug::test

// main() of a window test: a private home, shared GL contexts, QApplication.
#define UG_UI_TEST_MAIN(TestClass, appName)                                                                            \
    int main(int argc, char** argv)                                                                                    \
    {                                                                                                                  \
        QTemporaryDir home;                                                                                            \
        qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());                             \
        qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());                                 \
        QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);                                                        \
        QApplication app(argc, argv);                                                                                  \
        QApplication::setOrganizationName(QStringLiteral("UnderglassTest"));                                           \
        QApplication::setApplicationName(QStringLiteral(appName));                                                     \
        TestClass t;                                                                                                   \
        return QTest::qExec(&t, argc, argv);                                                                           \
    }

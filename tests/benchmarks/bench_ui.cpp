// How responsive the canvas stays while the simulation runs: the main window with the
// default 1024 x 768 canvas, a brush stroke drawn continuously by synthesized mouse events,
// and the canvas asked to redraw as often as it can. Prints redraws per second, the longest
// gap between two redraws, how many new simulation images reached the view and the
// simulation's own step rate, measured over the same seconds.
// Run it under a real GL platform: xvfb-run -a build/tests/benchmarks/bench_ui [seconds] [--no-stroke]
//
// "--frames FILE [rounds]": opens FILE and steps through its frames as an animator does with
// the arrow keys (a change every 100 ms), and prints how long the GUI thread spent in each
// change (the longest and the median) and the longest gap of its event loop meanwhile.
//
// "--keep [seconds]": rehearses the stroke for that long, lifts it and keeps the rehearsal while
// the wet paint still flows, and prints how long Keep Rehearsal held the window's thread.
//
// "--leave [seconds]": paints the stroke for that long on the first of two frames, lifts it,
// and goes to the other frame while the wet paint still flows; prints how long the change
// held the window's thread (the live paint is committed into the frame it leaves).
#include <ui/CanvasView.h>
#include <ui/MainWindow.h>
#include <ui/ProjectSession.h>
#include <ui/SimulationController.h>

#include <core/Project.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QWindow>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <vector>

namespace {

// Steps through the frames of `path`, `rounds` times forward and back.
int frameChanges(ug::ui::MainWindow& window, const QString& path, int rounds)
{
    QSignalSpy opened(&window, &ug::ui::MainWindow::projectOpened);
    QSignalSpy failed(&window, &ug::ui::MainWindow::ioFailed);
    if (!window.openFile(path) || (opened.isEmpty() && !opened.wait(120000)) || !failed.isEmpty()) {
        std::fprintf(stderr, "bench_ui: could not open '%s'\n", qPrintable(path));
        return 1;
    }
    ug::ui::ProjectSession* session = window.session();
    ug::ui::SimulationController* sim = window.simulation();
    sim->waitForIdle(30000);
    const ug::core::Shot* shot = session->shot();
    const int frames = shot ? int(shot->frames.size()) : 0;
    if (frames < 2) {
        std::fprintf(stderr, "bench_ui: '%s' has fewer than two frames in its first shot\n",
                     qPrintable(path));
        return 1;
    }
    QElapsedTimer clock;
    clock.start();
    qint64 lastTick = 0, maxGap = 0;
    bool measuring = false;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (measuring && lastTick > 0)
            maxGap = std::max(maxGap, now - lastTick);
        lastTick = now;
    });
    tick.start(1);
    QTest::qWait(200);
    std::vector<double> calls;
    measuring = true;
    lastTick = 0;
    for (int r = 0; r < rounds; ++r)
        for (int i = 1; i < 2 * frames - 1; ++i) {
            const int index = i < frames ? i : 2 * frames - 2 - i;
            QElapsedTimer call;
            call.start();
            session->setFrameIndex(index);
            calls.push_back(call.nsecsElapsed() / 1e6);
            QTest::qWait(100);
        }
    measuring = false;
    sim->waitForIdle(30000);
    std::sort(calls.begin(), calls.end());
    std::printf("BENCH ui.frames.changes %zu 1\n", calls.size());
    std::printf("BENCH ui.frames.change_median_ms %.1f ms\n", calls[calls.size() / 2]);
    std::printf("BENCH ui.frames.change_max_ms %.1f ms\n", calls.back());
    std::printf("BENCH ui.frames.max_event_gap_ms %.1f ms\n", maxGap / 1e6);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("UnderglassBench"));
    const bool frames = argc > 2 && qstrcmp(argv[1], "--frames") == 0;
    const bool leave = argc > 1 && qstrcmp(argv[1], "--leave") == 0;
    const bool keep = leave || (argc > 1 && qstrcmp(argv[1], "--keep") == 0);
    const double seconds = argc > 1 && !frames && !keep
                               ? std::max(1.0, std::atof(argv[1]))
                               : (keep && argc > 2 ? std::max(0.5, std::atof(argv[2])) : (keep ? 2.0 : 5.0));
    // "--no-stroke": the same redraw loop with the simulation at rest, for comparison.
    const bool stroke = !(argc > 2 && qstrcmp(argv[2], "--no-stroke") == 0);

    ug::ui::MainWindow window;
    // UG_BENCH_SIZE=WxH: another window size (the default is a laptop-sized 1400 x 900).
    const QStringList size = qEnvironmentVariable("UG_BENCH_SIZE", QStringLiteral("1400x900")).split(QLatin1Char('x'));
    window.resize(size.value(0).toInt() > 0 ? size.value(0).toInt() : 1400, size.value(1).toInt() > 0 ? size.value(1).toInt() : 900);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        std::fprintf(stderr, "bench_ui: the window was not exposed (no display?)\n");
        return 1;
    }
    if (frames)
        return frameChanges(window, QString::fromLocal8Bit(argv[2]),
                            argc > 3 ? std::max(1, std::atoi(argv[3])) : 2);
    ug::ui::CanvasView* canvas = window.canvas();
    ug::ui::SimulationController* sim = window.simulation();
    sim->waitForIdle();

    // The stroke: a slow figure of eight over the canvas, one mouse event every 8 ms.
    QElapsedTimer clock;
    clock.start();
    auto posAt = [&](double t) {
        const QSizeF mm = canvas->canvasSizeMm();
        const QPointF p(mm.width() * (0.5 + 0.35 * std::sin(0.7 * t)), mm.height() * (0.5 + 0.3 * std::sin(1.4 * t)));
        return canvas->canvasToWidget().map(p);
    };
    auto send = [&](QEvent::Type type, QPointF pos) {
        QMouseEvent e(type, pos, canvas->inputWindow()->mapToGlobal(pos), Qt::LeftButton,
                      type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(canvas->inputWindow(), &e);
    };
    QTimer strokeTimer;
    if (leave) {
        window.action(QStringLiteral("actionBlankFrame"))->trigger();
        sim->waitForIdle();
        window.session()->setFrameIndex(0);
        sim->waitForIdle();
    } else if (keep) {
        sim->startRehearsal();
    }
    if (stroke) {
        send(QEvent::MouseButtonPress, posAt(0.0));
        QObject::connect(&strokeTimer, &QTimer::timeout,
                         [&] { send(QEvent::MouseMove, posAt(clock.elapsed() / 1000.0)); });
        strokeTimer.start(8);
    }

    // Redraw as fast as the GUI thread allows; count what got painted.
    quint64 redraws = 0;
    qint64 lastRedraw = 0, maxGap = 0;
    bool measuring = false;
    QObject::connect(canvas, &ug::ui::CanvasView::redrawn, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (measuring) {
            ++redraws;
            if (lastRedraw > 0)
                maxGap = std::max(maxGap, now - lastRedraw);
        }
        lastRedraw = now;
    });
    QTimer redrawTimer;
    QObject::connect(&redrawTimer, &QTimer::timeout, canvas, &ug::ui::CanvasView::requestRedraw);
    redrawTimer.start(0);

    if (keep) {
        QTest::qWait(int(seconds * 1000));
        strokeTimer.stop();
        send(QEvent::MouseButtonRelease, posAt(clock.elapsed() / 1000.0));
        QTest::qWait(300); // the paint flows on
        QElapsedTimer call;
        call.start();
        if (leave) {
            window.session()->setFrameIndex(1);
            const double ms = call.nsecsElapsed() / 1e6;
            sim->waitForIdle(10000);
            if (window.session()->frameIndex() != 1) {
                std::fprintf(stderr, "bench_ui: the frame did not change\n");
                return 1;
            }
            std::printf("BENCH ui.frames.leave_wet_ms %.1f ms\n", ms);
            return 0;
        }
        const bool kept = sim->keepRehearsal();
        const double ms = call.nsecsElapsed() / 1e6;
        sim->waitForIdle(10000);
        if (!kept) {
            std::fprintf(stderr, "bench_ui: the rehearsal kept nothing\n");
            return 1;
        }
        std::printf("BENCH ui.rehearsal.keep_ms %.1f ms\n", ms);
        return 0;
    }
    QTest::qWait(1000); // warm up: the stroke is wet, the simulation busy
    const quint64 images0 = sim->imageSerial();
    measuring = true;
    lastRedraw = 0;
    QElapsedTimer span;
    span.start();
    const std::clock_t cpu0 = std::clock();
    double rateSum = 0.0;
    int rateSamples = 0;
    while (span.elapsed() < qint64(seconds * 1000)) {
        QTest::qWait(250);
        rateSum += sim->stepsPerSecond();
        ++rateSamples;
    }
    measuring = false;
    const double cpuSeconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const double elapsed = span.nsecsElapsed() / 1e9;
    const quint64 images = sim->imageSerial() - images0;
    strokeTimer.stop();
    redrawTimer.stop();
    if (stroke)
        send(QEvent::MouseButtonRelease, posAt(clock.elapsed() / 1000.0));
    sim->waitForIdle(10000);

    std::printf("BENCH ui.canvas.redraws_per_s %.1f 1/s\n", redraws / elapsed);
    std::printf("BENCH ui.canvas.max_redraw_gap_ms %.1f ms\n", maxGap / 1e6);
    std::printf("BENCH ui.canvas.sim_images_per_s %.1f 1/s\n", images / elapsed);
    // Process CPU (GUI, GL rasterizer and simulation threads) per second of wall time: on a
    // machine shared with other work, this says how much of it the benchmark actually got.
    std::printf("BENCH ui.process.cpu_cores %.2f cores\n", cpuSeconds / elapsed);
    std::printf("BENCH ui.sim.steps_per_s %.1f 1/s\n", rateSamples ? rateSum / rateSamples : 0.0);
    return 0;
}

// The flipbook at 1920 x 1080 and 24 fps: how fast the background cache fills (composite +
// display transform per frame), then a few seconds of real playback from the cache in the
// main window, timed by core::Flipbook on a steady clock. A frame counts as late when its
// slot passed without being shown. Prints:
//   BENCH ui.flipbook.cache_fill_fps <v> 1/s
//   BENCH ui.flipbook.late_frames <n> 1
//   BENCH ui.flipbook.fps <v> 1/s        (frames shown per second of playback)
//   BENCH ui.flipbook.redraws_per_frame <v> 1  (canvas redraws per shown frame)
//   BENCH ui.flipbook.cold_pass_fps <v> 1/s    (a first play's first pass from an empty cache)
//   BENCH ui.flipbook.cold_waits <n> 1         (how often it stood still for a frame)
//   BENCH ui.flipbook.cold_late_frames <n> 1   (slots passed unseen in that pass)
// Run it under a real GL platform: xvfb-run -a build/tests/benchmarks/bench_flipbook [seconds] [frames]
#include <ui/CanvasView.h>
#include <ui/FlipbookCache.h>
#include <ui/FlipbookPlayer.h>
#include <ui/MainWindow.h>
#include <ui/ProjectSession.h>
#include <ui/SimulationController.h>

#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectFill.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <cstdio>

int main(int argc, char** argv)
{
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());
    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("UnderglassBench"));
    const double seconds = argc > 1 ? std::max(1.0, std::atof(argv[1])) : 4.0;
    const int frames = argc > 2 ? std::max(2, std::atoi(argv[2])) : 24;

    ug::ui::MainWindow window;
    window.resize(1400, 900);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        std::fprintf(stderr, "bench_flipbook: the window was not exposed (no display?)\n");
        return 1;
    }
    ug::core::ProjectSettings s;
    s.name = QStringLiteral("flipbook");
    s.fps = 24.0;
    s.geometry = ug::sim::CanvasGeometry{1920, 1080, 320.0, 180.0};
    s.palette = ug::core::Palette::defaultPalette();
    auto project = ug::core::Project::create(s, 1, 1, frames, 2);
    ug::core::fillProject(*project, 7);
    window.setProject(std::move(project));
    window.simulation()->setRunning(false); // the flipbook alone
    window.simulation()->waitForIdle();

    // Cache fill.
    ug::ui::FlipbookCache* cache = window.flipbookCache();
    cache->setProject(window.session()->project(), window.session()->shotId());
    QElapsedTimer fill;
    fill.start();
    cache->fill(0, frames - 1);
    while (!cache->isComplete(0, frames - 1)) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (fill.elapsed() > 600000) {
            std::fprintf(stderr, "bench_flipbook: the cache did not fill in 10 minutes\n");
            return 1;
        }
    }
    const double fillSeconds = fill.nsecsElapsed() * 1e-9;
    std::printf("BENCH ui.flipbook.cache_fill_fps %.2f 1/s\n", frames / fillSeconds);

    // Playback, looped, from the cache, through the window's own path (frameDue -> canvas).
    ug::ui::FlipbookPlayer* player = window.flipbookPlayer();
    quint64 redraws = 0;
    QObject::connect(window.canvas(), &ug::ui::CanvasView::redrawn, [&] { ++redraws; });
    std::vector<int> holds(std::size_t(frames), 1);
    player->play(s.fps, holds, 0, frames - 1, ug::core::Flipbook::Mode::Loop);
    QElapsedTimer play;
    play.start();
    while (play.elapsed() < qint64(seconds * 1000))
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    const ug::core::Flipbook* book = player->flipbook();
    const double playSeconds = play.nsecsElapsed() * 1e-9;
    const long long late = book ? book->lateFrames() : -1;
    const long long shown = book ? book->shownFrames() : 0;
    player->stop();
    std::printf("BENCH ui.flipbook.late_frames %lld 1\n", late);
    std::printf("BENCH ui.flipbook.fps %.2f 1/s\n", shown / playSeconds);
    std::printf("BENCH ui.flipbook.redraws_per_frame %.2f 1\n", shown > 0 ? double(redraws) / double(shown) : 0.0);

    // A first play from an empty cache: playback waits for each frame the cache lacks, so the
    // first pass runs at the cache's pace and no frame is skipped or shown short.
    cache->clear();
    cache->fill(0, frames - 1);
    player->play(s.fps, holds, 0, frames - 1, ug::core::Flipbook::Mode::Loop);
    QElapsedTimer cold;
    cold.start();
    while (player->flipbook() && player->flipbook()->shownFrames() < frames) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (cold.elapsed() > 600000) {
            std::fprintf(stderr, "bench_flipbook: the first pass did not end in 10 minutes\n");
            return 1;
        }
    }
    const double coldSeconds = cold.nsecsElapsed() * 1e-9;
    const long long coldLate = player->flipbook() ? player->flipbook()->lateFrames() : -1;
    const int waits = player->waits();
    player->stop();
    std::printf("BENCH ui.flipbook.cold_pass_fps %.2f 1/s\n", frames / coldSeconds);
    std::printf("BENCH ui.flipbook.cold_waits %d 1\n", waits);
    std::printf("BENCH ui.flipbook.cold_late_frames %lld 1\n", coldLate);
    return 0;
}

// Save and load of a 100-frame, 3-layer, 1024x1024 project where each frame changes 5% of
// its predecessor's tiles, against writing (and reading) the same bytes raw with stdio.
//
// Figures are for the plane bytes a save has to write (each distinct plane once, raw
// float32), so the ratio compares our format with the simplest possible dump of the same
// data: hashing, compression and SQLite included, fsync on both sides.
#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectFill.h>
#include <core/ProjectStore.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cstdio>
#include <set>
#include <unistd.h>

using namespace ug;

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    QTemporaryDir dir;
    core::ProjectSettings s;
    s.geometry = {1024, 1024, 200.0, 200.0};
    s.palette = core::Palette::defaultPalette();
    auto p = core::Project::create(s, 1, 1, 100, 3);
    core::fillProject(*p, 42, 0.05);

    std::set<const sim::Plane*> planes;
    for (const auto& f : p->scenes()[0].shots[0].frames)
        for (const auto& c : f.canvases)
            for (int t = 0; t < c.grid().tileCount(); ++t)
                for (int ch = 0; ch < c.channelCount(); ++ch)
                    if (auto pp = c.grid().planePtr(t, ch))
                        planes.insert(pp.get());
    const double rawBytes = double(planes.size()) * sim::kPlaneBytes;
    const double mb = rawBytes / 1e6;
    std::printf("# %zu distinct planes, %.1f MB raw\n", planes.size(), mb);

    // Raw: fwrite the same bytes, fsync.
    const QByteArray rawPath = dir.filePath(QStringLiteral("raw.bin")).toLocal8Bit();
    QElapsedTimer t;
    t.start();
    {
        FILE* f = std::fopen(rawPath.constData(), "wb");
        for (const sim::Plane* pl : planes)
            std::fwrite(pl->data(), 1, sim::kPlaneBytes, f);
        std::fflush(f);
        fsync(fileno(f));
        std::fclose(f);
    }
    const double rawWrite = t.nsecsElapsed() * 1e-9;
    std::vector<char> buf(sim::kPlaneBytes);
    t.restart();
    {
        FILE* f = std::fopen(rawPath.constData(), "rb");
        while (std::fread(buf.data(), 1, buf.size(), f) == buf.size()) {
        }
        std::fclose(f);
    }
    const double rawRead = t.nsecsElapsed() * 1e-9;

    // Ours. A fresh document copy, so no plane carries a memoised hash from an earlier save.
    const QString file = dir.filePath(QStringLiteral("bench.ugproj"));
    auto fresh = std::make_unique<core::Project>();
    {
        core::DocumentSnapshot snap = core::ProjectStore::snapshot(*p);
        for (auto& sc : snap.scenes)
            for (auto& sh : sc.shots)
                for (auto& f : sh.frames)
                    for (auto& c : f.canvases)
                        for (int tile = 0; tile < c.grid().tileCount(); ++tile)
                            for (int ch = 0; ch < c.channelCount(); ++ch)
                                if (auto pp = c.grid().planePtr(tile, ch))
                                    const_cast<sim::Plane*>(pp.get())->invalidateKey();
        fresh->resetDocument(snap.settings, snap.scenes, snap.nextId);
    }
    t.restart();
    const auto w = core::ProjectStore::save(*fresh, file);
    const double save = t.nsecsElapsed() * 1e-9;
    if (!w.ok) {
        std::fprintf(stderr, "save failed: %s\n", qPrintable(w.error));
        return 1;
    }
    t.restart();
    std::unique_ptr<core::Project> loaded;
    const auto r = core::ProjectStore::load(file, loaded);
    const double load = t.nsecsElapsed() * 1e-9;
    if (!r.ok) {
        std::fprintf(stderr, "load failed: %s\n", qPrintable(r.error));
        return 1;
    }
    // An incremental save after one more frame's worth of change.
    t.restart();
    const auto again = core::ProjectStore::save(*loaded, file);
    const double resave = t.nsecsElapsed() * 1e-9;

    std::printf("BENCH store.save.mb_per_s %.1f MB/s\n", mb / save);
    std::printf("BENCH store.fwrite.mb_per_s %.1f MB/s\n", mb / rawWrite);
    std::printf("BENCH store.save.ratio_to_fwrite %.2f 1\n", rawWrite / save);
    std::printf("BENCH store.load.mb_per_s %.1f MB/s\n", mb / load);
    std::printf("BENCH store.fread.mb_per_s %.1f MB/s\n", mb / rawRead);
    std::printf("BENCH store.load.ratio_to_fread %.2f 1\n", rawRead / load);
    std::printf("BENCH store.load.ratio_to_fwrite %.2f 1\n", rawWrite / load);
    std::printf("BENCH store.resave_unchanged.s %.3f s\n", resave);
    std::printf("BENCH store.file.compression %.2f 1\n", rawBytes / double(QFileInfo(file).size()));
    std::printf("# planes written %lld (resave wrote %lld)\n", (long long)w.planesWritten, (long long)again.planesWritten);
    return 0;
}

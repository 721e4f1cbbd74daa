// Export speed at 1920x1080 (each frame moves the paint in 5 % of its tiles): frames per second of core::Exporter (composite, OCIO, OIIO
// write) for EXR and PNG, next to writing the same pixels with OIIO alone in the same run,
// as `oiiotool` would (the ratio is the figure; goal >= 0.8). The OIIO column is handed float
// pixels, as our compositor makes them; `oiio_native_fps` is OIIO handed pixels already in the
// file's type (half, 8-bit), for reference. Both columns must write the same bytes: the first
// OIIO file is checked against our first frame.
#include <core/ColorConfig.h>
#include <core/Exporter.h>
#include <core/Palette.h>
#include <core/Project.h>
#include <core/ProjectFill.h>

#include <OpenImageIO/imageio.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QFile>
#include <QTemporaryDir>

#include <cstdio>

using namespace ug;

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    const int frames = argc > 1 ? std::atoi(argv[1]) : 8;
    QTemporaryDir dir;
    core::ProjectSettings s;
    s.geometry = {1920, 1080, 192.0, 108.0};
    s.palette = core::Palette::defaultPalette();
    auto p = core::Project::create(s, 1, 1, frames, 2);
    core::fillProject(*p, 3, 0.05);
    // fillProject changes only water and velocity in each frame's 5 % of tiles, which the
    // composite does not read. A push moves the paint too: scale the pigment planes of the
    // tiles whose water changed, so every frame has 5 % of its tiles to composite anew (the
    // rest are reused, as in a real shot made frame from frame).
    {
        const core::Shot& sh = p->scenes()[0].shots[0];
        for (std::size_t f = 1; f < sh.frames.size(); ++f)
            for (std::size_t l = 0; l < sh.layers.size(); ++l) {
                const sim::CanvasState& prev = p->shot(sh.id)->frames[f - 1].canvases[l];
                sim::CanvasState next = p->shot(sh.id)->frames[f].canvases[l];
                const int water = sim::CanvasState::channelOf(sim::Channel::Water);
                for (int t = 0; t < next.grid().tileCount(); ++t) {
                    if (next.grid().sharesPlane(prev.grid(), t, water))
                        continue;
                    for (int k = 0; k < next.pigmentSlots(); ++k)
                        for (int ch : {sim::CanvasState::suspendedChannel(k), sim::CanvasState::depositedChannel(k)}) {
                            if (next.grid().isEmpty(t, ch))
                                continue;
                            float* v = next.grid().mutablePlane(t, ch);
                            for (int i = 0; i < sim::kTileCells; ++i)
                                v[i] *= 0.97f + 0.0001f * float((i * 31 + int(f) * 7) % 300);
                        }
                }
                p->setCanvas(sh.id, sh.frames[f].id, sh.layers[l].id, std::move(next));
            }
    }
    const auto config = core::ColorConfig::builtin();
    const core::Id shot = p->scenes()[0].shots[0].id;

    for (auto [name, format, ext] : {std::tuple{"exr", core::ExportOptions::Format::Exr, "exr"},
                                     std::tuple{"png", core::ExportOptions::Format::Png, "png"}}) {
        core::ExportOptions o;
        o.format = format;
        o.pattern = dir.filePath(QStringLiteral("ours_%1_####.").arg(QLatin1String(name)) + QLatin1String(ext));
        QElapsedTimer t;
        t.start();
        const auto r = core::Exporter::exportShot(*p, shot, o, config);
        const double ours = t.nsecsElapsed() * 1e-9;
        if (!r.ok) {
            std::fprintf(stderr, "export failed: %s\n", qPrintable(r.error));
            return 1;
        }
        // The same pixels written with OIIO alone: read our first frame back, write it N times.
        auto in = OIIO::ImageInput::open(r.written.first().toStdString());
        OIIO::ImageSpec spec = in->spec();
        std::vector<float> pixels(std::size_t(spec.width) * spec.height * spec.nchannels);
        in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
        in->close();
        t.restart();
        for (int f = 0; f < frames; ++f) {
            auto out = OIIO::ImageOutput::create(ext);
            const std::string file = dir.filePath(QStringLiteral("oiio_%1_%2.").arg(QLatin1String(name)).arg(f) + QLatin1String(ext)).toStdString();
            out->open(file, spec);
            out->write_image(OIIO::TypeDesc::FLOAT, pixels.data());
            out->close();
        }
        const double plain = t.nsecsElapsed() * 1e-9;
        std::vector<unsigned char> native(pixels.size() * spec.format.size());
        OIIO::convert_pixel_values(OIIO::TypeDesc::FLOAT, pixels.data(), spec.format, native.data(), int(pixels.size()));
        t.restart();
        for (int f = 0; f < frames; ++f) {
            auto out = OIIO::ImageOutput::create(ext);
            const std::string file = dir.filePath(QStringLiteral("native_%1_%2.").arg(QLatin1String(name)).arg(f) + QLatin1String(ext)).toStdString();
            out->open(file, spec);
            out->write_image(spec.format, native.data());
            out->close();
        }
        const double nativeTime = t.nsecsElapsed() * 1e-9;
        auto bytes = [](const QString& path) {
            QFile f(path);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        if (bytes(r.written.first()) != bytes(dir.filePath(QStringLiteral("oiio_%1_0.").arg(QLatin1String(name)) + QLatin1String(ext)))) {
            std::fprintf(stderr, "%s: the OIIO column does not write the same file as the export\n", name);
            return 1;
        }
        std::printf("BENCH export.%s.1080p.fps %.2f 1/s\n", name, frames / ours);
        std::printf("BENCH export.%s.1080p.oiio_fps %.2f 1/s\n", name, frames / plain);
        std::printf("BENCH export.%s.1080p.oiio_native_fps %.2f 1/s\n", name, frames / nativeTime);
        std::printf("BENCH export.%s.1080p.ratio %.2f 1\n", name, plain / ours);
        // And the `oiiotool` program itself copying our first frame N times (start-up and
        // read included: what a pipeline script running it per frame pays).
        const QString tool = QStandardPaths::findExecutable(QStringLiteral("oiiotool"));
        if (!tool.isEmpty()) {
            t.restart();
            bool ok = true;
            for (int f = 0; f < frames && ok; ++f) {
                const QString out = dir.filePath(QStringLiteral("tool_%1_%2.").arg(QLatin1String(name)).arg(f) + QLatin1String(ext));
                ok = QProcess::execute(tool, {r.written.first(), QStringLiteral("-o"), out}) == 0;
            }
            const double toolTime = t.nsecsElapsed() * 1e-9;
            if (ok) {
                std::printf("BENCH export.%s.1080p.oiiotool_fps %.2f 1/s\n", name, frames / toolTime);
                std::printf("BENCH export.%s.1080p.ratio_oiiotool %.2f 1\n", name, toolTime / ours);
            }
        }
        std::printf("BENCH export.%s.1080p.ratio_native %.2f 1\n", name, nativeTime / ours);
    }
    return 0;
}

// Export speed at 1920x1080: frames per second of core::Exporter (composite, OCIO, OIIO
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
    }
    return 0;
}

// underglass-cli export FILE.ugproj [--scene S] [--shot SH | --all-shots] [--frames A-B]
//     --format exr|tiff|png|dpx [--colorspace NAME] [--scale K] --out PATTERN [--force]
//     [--resimulate [--backend cpu|gl]] ...
#include "CliCommand.h"
#include "CliUtil.h"

#include <core/ColorConfig.h>
#include <core/Exporter.h>
#include <core/Project.h>
#include <core/ProjectStore.h>
#include <core/Resimulator.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTextStream>

#include <map>

namespace ug::cli {

namespace {
QString tr(const char* s)
{
    return QCoreApplication::translate("cli", s);
}

// Finds a scene or shot by 1-based number or by name.
template <typename T> int pick(const std::vector<T>& items, const QString& key)
{
    bool isNumber = false;
    const int n = key.toInt(&isNumber);
    if (isNumber)
        return n >= 1 && n <= int(items.size()) ? n - 1 : -1;
    for (int i = 0; i < int(items.size()); ++i)
        if (items[std::size_t(i)].name == key)
            return i;
    return -1;
}
} // namespace

int runExport(const QStringList& arguments)
{
    const QString cmd = QStringLiteral("export");
    QCommandLineParser p;
    p.setApplicationDescription(tr("Export shots as colour-managed image sequences."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("FILE"), tr("The .ugproj file."));
    p.addOption({QStringLiteral("scene"), tr("Scene by number (1-based) or name; default 1."), QStringLiteral("S"), QStringLiteral("1")});
    p.addOption({QStringLiteral("shot"), tr("Shot by number (1-based) or name; default 1."), QStringLiteral("SH")});
    p.addOption({QStringLiteral("all-shots"), tr("Every shot of the scene (the pattern may use {shot}).")});
    p.addOption({QStringLiteral("frames"), tr("Timeline frame range A-B (inclusive), or one frame A."), QStringLiteral("A-B")});
    p.addOption({QStringLiteral("format"), tr("exr, tiff, png or dpx."), QStringLiteral("FORMAT")});
    p.addOption({QStringLiteral("colorspace"), tr("Output colour space (default: the working space for EXR, sRGB Encoded Rec.709 otherwise)."), QStringLiteral("NAME")});
    p.addOption({QStringLiteral("display"), tr("Apply a display/view transform instead of --colorspace (with --view)."), QStringLiteral("NAME")});
    p.addOption({QStringLiteral("view"), tr("The view of --display."), QStringLiteral("NAME")});
    p.addOption({QStringLiteral("scale"), tr("Resolution scale K (with --resimulate: simulate at K times the resolution)."), QStringLiteral("K"), QStringLiteral("1")});
    p.addOption({QStringLiteral("out"), tr("Output pattern, e.g. frames/shot_####.exr (# = frame number digits)."), QStringLiteral("PATTERN")});
    p.addOption({QStringLiteral("force"), tr("Overwrite frames that exist already.")});
    p.addOption(
        {QStringLiteral("alpha"),
         tr("Paint over a transparent substrate (RGBA: premultiplied in EXR and TIFF, straight in PNG).")});
    p.addOption({QStringLiteral("aovs"), tr("EXR: add water, height, wetness and pigment density channels.")});
    p.addOption({QStringLiteral("float"), tr("EXR: 32-bit float instead of half.")});
    p.addOption({QStringLiteral("compression"), tr("EXR compression (none, rle, zips, zip, piz, pxr24, b44, b44a, dwaa, dwab)."), QStringLiteral("NAME"), QStringLiteral("zip")});
    p.addOption({QStringLiteral("bits"), tr("Bits per channel: PNG 8|16, TIFF 8|16|32, DPX 10|16."), QStringLiteral("N"), QStringLiteral("0")});
    p.addOption({QStringLiteral("resimulate"), tr("Re-run the shot from its recorded input instead of exporting the stored paint.")});
    p.addOption({QStringLiteral("backend"), tr("With --resimulate: cpu (the reference, default) or gl (OpenGL 4.3 compute; needs a display)."),
                 QStringLiteral("NAME"), QStringLiteral("cpu")});
    if (!p.parse(arguments))
        return usageError(cmd, p.errorText());
    if (p.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << helpText(p, arguments.value(0));
        return ExitOk;
    }
    if (p.positionalArguments().size() != 1)
        return usageError(cmd, tr("expected one FILE"));
    if (!p.isSet(QStringLiteral("format")))
        return usageError(cmd, tr("--format exr|tiff|png|dpx is required"));
    if (!p.isSet(QStringLiteral("out")))
        return usageError(cmd, tr("--out PATTERN is required"));
    if (p.isSet(QStringLiteral("shot")) && p.isSet(QStringLiteral("all-shots")))
        return usageError(cmd, tr("--shot and --all-shots exclude each other"));
    if (p.isSet(QStringLiteral("display")) != p.isSet(QStringLiteral("view")))
        return usageError(cmd, tr("--display and --view go together"));
    if (p.isSet(QStringLiteral("display")) && p.isSet(QStringLiteral("colorspace")))
        return usageError(cmd, tr("--display/--view and --colorspace exclude each other"));
    sim::Backend backend = sim::Backend::Cpu;
    if (!sim::parseBackend(p.value(QStringLiteral("backend")).toStdString(), backend))
        return usageError(cmd, QCoreApplication::translate("cli", "unknown backend '%1' (cpu, gl)").arg(p.value(QStringLiteral("backend"))));
    if (backend == sim::Backend::Gl && !p.isSet(QStringLiteral("resimulate")))
        return usageError(cmd, tr("--backend chooses the simulation of --resimulate; stored paint is exported as it is"));
    if (backend == sim::Backend::Gl) {
        QString why;
        if (!enableGlBackend(&why))
            return fail(QCoreApplication::translate("cli", "the GL backend is not available: %1").arg(why));
    }

    core::ExportOptions o;
    if (!core::ExportOptions::formatFromName(p.value(QStringLiteral("format")), o.format))
        return usageError(cmd, tr("unknown format '%1' (exr, tiff, png, dpx)").arg(p.value(QStringLiteral("format"))));
    QString err;
    if (!parseDouble(QStringLiteral("--scale"), p.value(QStringLiteral("scale")), 0.01, 8.0, o.scale, err) ||
        !parseInt(QStringLiteral("--bits"), p.value(QStringLiteral("bits")), 0, 32, o.bits, err))
        return usageError(cmd, err);
    if (p.isSet(QStringLiteral("colorspace")) && p.value(QStringLiteral("colorspace")).trimmed().isEmpty())
        return usageError(cmd, tr("--colorspace needs the name of a colour space"));
    o.colorSpace = p.value(QStringLiteral("colorspace"));
    o.display = p.value(QStringLiteral("display"));
    o.view = p.value(QStringLiteral("view"));
    o.alpha = p.isSet(QStringLiteral("alpha"));
    o.aovs = p.isSet(QStringLiteral("aovs"));
    o.exrCompression = p.value(QStringLiteral("compression"));
    if (p.isSet(QStringLiteral("float"))) {
        if (o.format != core::ExportOptions::Format::Exr)
            return usageError(cmd, tr("--float is for EXR; use --bits for other formats"));
        if (p.isSet(QStringLiteral("bits")))
            return usageError(cmd, tr("--float and --bits exclude each other (--float is --bits 32)"));
        o.bits = 32;
    }
    if (p.isSet(QStringLiteral("compression")) && o.format != core::ExportOptions::Format::Exr)
        return usageError(cmd, tr("--compression is for EXR (the other formats have one each)"));
    {
        // The file name's extension says what the file is: PNG data in a .exr file would be
        // misread by every tool downstream.
        // The frame number field and {shot} are not part of the extension ("shot.####" has
        // none), and only an image format's extension says something else is in the file.
        static const QRegularExpression fields(QStringLiteral("#+|%0?\\d*d|\\{shot\\}"));
        const QString name = QFileInfo(p.value(QStringLiteral("out"))).fileName().remove(fields);
        const QString ext = QFileInfo(name).suffix().toLower();
        static const QStringList imageExtensions{
            QStringLiteral("exr"), QStringLiteral("tif"), QStringLiteral("tiff"), QStringLiteral("png"),
            QStringLiteral("dpx"), QStringLiteral("jpg"), QStringLiteral("jpeg")};
        const QString want = core::ExportOptions::extension(o.format);
        const bool matches =
            ext == want || (o.format == core::ExportOptions::Format::Tiff && ext == QLatin1String("tiff"));
        if (imageExtensions.contains(ext) && !matches)
            return usageError(
                cmd, tr("--out '%1' ends in .%2, but --format %3 writes .%4 files")
                         .arg(p.value(QStringLiteral("out")), ext, p.value(QStringLiteral("format")), want));
    }
    if (p.isSet(QStringLiteral("frames"))) {
        static const QRegularExpression re(QStringLiteral("^(\\d{1,7})(?:-(\\d{1,7}))?$"));
        const auto m = re.match(p.value(QStringLiteral("frames")));
        if (!m.hasMatch())
            return usageError(cmd, tr("--frames '%1' is not A-B or A (frame numbers from 1)").arg(p.value(QStringLiteral("frames"))));
        o.first = m.captured(1).toInt();
        o.last = m.captured(2).isEmpty() ? o.first : m.captured(2).toInt();
        if (o.first < 1 || o.last < o.first)
            return usageError(cmd, tr("--frames %1 is empty or starts before frame 1").arg(p.value(QStringLiteral("frames"))));
    }

    QString cfgError;
    auto config = core::ColorConfig::load(&cfgError);
    if (!config)
        return fail(cfgError);
    const QString file = p.positionalArguments().first();
    std::unique_ptr<core::Project> project;
    {
        ProgressPrinter loading(tr("loading"));
        const auto r = core::ProjectStore::load(file, project, loading.callback());
        loading.finish();
        if (r.cancelled)
            return fail(tr("interrupted while loading %1; nothing was written").arg(file));
        if (!r.ok)
            return fail(r.error);
    }
    const int scene = pick(project->scenes(), p.value(QStringLiteral("scene")));
    if (scene < 0)
        return fail(tr("%1: no scene '%2' (it has %3)").arg(file, p.value(QStringLiteral("scene"))).arg(project->sceneCount()));
    const auto& shots = project->scenes()[std::size_t(scene)].shots;
    std::vector<int> which;
    if (p.isSet(QStringLiteral("all-shots"))) {
        for (int i = 0; i < int(shots.size()); ++i)
            which.push_back(i);
    } else {
        const int s = p.isSet(QStringLiteral("shot")) ? pick(shots, p.value(QStringLiteral("shot"))) : 0;
        if (s < 0)
            return fail(tr("%1: scene '%2' has no shot '%3' (it has %4)")
                            .arg(file, project->scenes()[std::size_t(scene)].name, p.value(QStringLiteral("shot")))
                            .arg(shots.size()));
        which.push_back(s);
    }
    const QString pattern = p.value(QStringLiteral("out"));
    if (which.size() > 1 && !pattern.contains(QLatin1String("{shot}")))
        return usageError(cmd, tr("--all-shots needs {shot} in --out so that shots do not overwrite each other"));

    // Shots whose names give the same file names (two shots of one name, or names that only
    // differ in what is replaced) would overwrite each other's frames.
    {
        std::map<QString, QString> seen;
        for (int s : which) {
            const QString name = shots[std::size_t(s)].name;
            const QString target = QString(pattern).replace(
                QLatin1String("{shot}"), QString(name).replace(QLatin1Char('/'), QLatin1Char('_')));
            if (const auto it = seen.find(target); it != seen.end() && which.size() > 1)
                return fail(tr("shots '%1' and '%2' would write the same files (%3): rename one of them")
                                .arg(it->second, name, target));
            seen.emplace(target, name);
        }
    }
    // Every shot's options, checked, and no frame replaced unless asked: before anything is
    // written, so a refused export leaves the folder as it was.
    std::vector<core::ExportOptions> options;
    for (int s : which) {
        const core::Shot& shot = shots[std::size_t(s)];
        core::ExportOptions so = o;
        so.pattern = pattern;
        so.shot = shot.name;
        so.overwrite = p.isSet(QStringLiteral("force"));
        if (const QString e = so.validate(*config); !e.isEmpty())
            return usageError(cmd, e);
        if (!p.isSet(QStringLiteral("force"))) {
            const auto [shotFirst, shotLast] = core::Exporter::frameRange(shot);
            const QString existing =
                so.firstExistingFile(std::max(shotFirst, so.first > 0 ? so.first : shotFirst),
                                     std::min(shotLast, so.last > 0 ? so.last : shotLast));
            if (!existing.isEmpty())
                return fail(tr("%1: the frame exists (use --force to overwrite)").arg(existing));
        }
        options.push_back(so);
    }
    if (p.isSet(QStringLiteral("resimulate"))) {
        sim::CanvasGeometry scaled;
        if (!core::Project::scaledGeometry(project->settings().geometry, o.scale, scaled, &err))
            return usageError(cmd,
                              QStringLiteral("--scale %1: %2").arg(p.value(QStringLiteral("scale")), err));
    }
    int frames = 0;
    for (std::size_t i = 0; i < which.size(); ++i) {
        const core::Shot& shot = shots[std::size_t(which[i])];
        core::ExportOptions so = options[i];
        if (const QString e = so.checkOutputFolder(); !e.isEmpty())
            return fail(e);
        const core::Project* source = project.get();
        core::Id shotId = shot.id;
        std::unique_ptr<core::Project> resim;
        if (p.isSet(QStringLiteral("resimulate"))) {
            ProgressPrinter progress(tr("re-simulating %1").arg(shot.name));
            auto cb = progress.callback();
            core::Resimulator::Result rr;
            resim = core::Resimulator::resimulatedShot(*project, shot.id, so.scale, &rr,
                                                       [&](int done, int total) { return cb(done, total); }, backend);
            progress.finish();
            if (!resim)
                return fail(QStringLiteral("%1: %2").arg(file, rr.error));
            source = resim.get();
            shotId = resim->scenes().front().shots.front().id;
            so.scale = 1.0; // the simulation ran at the new resolution
        }
        ProgressPrinter progress(tr("exporting %1").arg(shot.name));
        auto cb = progress.callback();
        const auto r = core::Exporter::exportShot(*source, shotId, so, config, [&](int done, int total) { return cb(done, total); });
        progress.finish();
        if (!r.ok)
            return fail(r.cancelled ? tr("interrupted: %1; the frames written are complete").arg(r.error) : r.error);
        frames += int(r.written.size());
        if (!r.written.isEmpty())
            QTextStream(stderr) << tr("%1: %2 frames, %3 .. %4").arg(shot.name).arg(r.written.size()).arg(r.written.first(), r.written.last()) << "\n";
    }
    QTextStream(stderr) << tr("exported %1 frame(s)").arg(frames) << "\n";
    return ExitOk;
}

} // namespace ug::cli

// underglass-cli new FILE --size WxH --mm WxH --scenes N --shots N --frames N --layers N [--fill]
#include "CliCommand.h"
#include "CliUtil.h"

#include <core/Project.h>
#include <core/ProjectStore.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QTextStream>

#include <stdexcept>

namespace ug::cli {

int runNew(const QStringList& arguments)
{
    const QString cmd = QStringLiteral("new");
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate("cli", "Create an Underglass project file."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("FILE"), QCoreApplication::translate("cli", "The .ugproj file to create."));
    p.addOption({QStringLiteral("size"), QCoreApplication::translate("cli", "Canvas size in cells."), QStringLiteral("WxH"), QStringLiteral("1024x1024")});
    p.addOption({QStringLiteral("mm"), QCoreApplication::translate("cli", "Canvas size in millimetres."), QStringLiteral("WxH"), QStringLiteral("200x200")});
    p.addOption({QStringLiteral("fps"), QCoreApplication::translate("cli", "Frame rate."), QStringLiteral("N"), QStringLiteral("24")});
    p.addOption({QStringLiteral("scenes"), QCoreApplication::translate("cli", "Number of scenes."), QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("shots"), QCoreApplication::translate("cli", "Shots per scene."), QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("frames"), QCoreApplication::translate("cli", "Frames per shot."), QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("layers"), QCoreApplication::translate("cli", "Layers per shot."), QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("substrate"), QCoreApplication::translate("cli", "glass, hot-press, cold-press or rough."), QStringLiteral("NAME"), QStringLiteral("glass")});
    p.addOption({QStringLiteral("fill"), QCoreApplication::translate("cli", "Fill every layer with non-trivial paint; each frame changes about 5% of the tiles of its predecessor.")});
    p.addOption({QStringLiteral("seed"), QCoreApplication::translate("cli", "Seed for --fill and the paper texture."), QStringLiteral("N"), QStringLiteral("1")});
    p.addOption({QStringLiteral("force"), QCoreApplication::translate("cli", "Overwrite an existing file.")});
    if (!p.parse(arguments))
        return usageError(cmd, p.errorText());
    if (p.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << helpText(p, arguments.value(0));
        return ExitOk;
    }
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 1)
        return usageError(cmd, QCoreApplication::translate("cli", "expected one FILE, got %1").arg(pos.size()));

    core::ProjectSettings settings;
    settings.name = QFileInfo(pos[0]).completeBaseName();
    int scenes = 0, shots = 0, frames = 0, layers = 0;
    qint64 seed = 0;
    QString err;
    if (!parseSize(p.value(QStringLiteral("size")), settings.geometry.width, settings.geometry.height, err) ||
        !parseSizeMm(p.value(QStringLiteral("mm")), settings.geometry.widthMm, settings.geometry.heightMm, err) ||
        !parseDouble(QStringLiteral("--fps"), p.value(QStringLiteral("fps")), 0.001, 1000.0, settings.fps, err) ||
        !parseInt(QStringLiteral("--scenes"), p.value(QStringLiteral("scenes")), 1, 10000, scenes, err) ||
        !parseInt(QStringLiteral("--shots"), p.value(QStringLiteral("shots")), 1, 10000, shots, err) ||
        !parseInt(QStringLiteral("--frames"), p.value(QStringLiteral("frames")), 1, 100000, frames, err) ||
        !parseInt(QStringLiteral("--layers"), p.value(QStringLiteral("layers")), 1, 256, layers, err) ||
        !parseInt64(QStringLiteral("--seed"), p.value(QStringLiteral("seed")), 0, 0xffffffffLL, seed, err))
        return usageError(cmd, err);
    const auto substrate = sim::substrateFromId(p.value(QStringLiteral("substrate")).toStdString());
    if (!substrate)
        return usageError(cmd, QCoreApplication::translate("cli", "unknown substrate '%1' (glass, hot-press, cold-press, rough)")
                                   .arg(p.value(QStringLiteral("substrate"))));
    settings.substrate = *substrate;
    settings.paperSeed = std::uint32_t(seed);
    settings.palette = defaultPalette();
    if (const QString why = projectFileNameError(QStringLiteral("FILE"), pos[0]); !why.isEmpty())
        return usageError(cmd, why);
    if (const QString why = checkProjectOutput(pos[0]); !why.isEmpty())
        return fail(why);
    if (QFileInfo::exists(pos[0]) && !p.isSet(QStringLiteral("force")))
        return fail(QCoreApplication::translate("cli", "%1: the file exists (use --force to overwrite)").arg(pos[0]));

    std::unique_ptr<core::Project> project;
    try {
        project = core::Project::create(settings, scenes, shots, frames, layers);
    } catch (const std::exception& e) {
        return usageError(cmd, QString::fromUtf8(e.what()));
    }
    if (p.isSet(QStringLiteral("fill")))
        fillProject(*project, std::uint32_t(seed));
    ProgressPrinter progress(QCoreApplication::translate("cli", "saving"));
    const auto r = core::ProjectStore::save(*project, pos[0], progress.callback(),
                                            core::ProjectStore::SaveMode::Replace);
    progress.finish();
    if (r.cancelled)
        return fail(QCoreApplication::translate("cli", "interrupted; %1 was not written").arg(pos[0]));
    if (!r.ok)
        return fail(r.error);
    QTextStream(stderr) << QCoreApplication::translate("cli", "created %1: %2x%3 cells, %4 scene(s), %5 shot(s), %6 frame(s), %7 layer(s)")
                               .arg(pos[0])
                               .arg(settings.geometry.width)
                               .arg(settings.geometry.height)
                               .arg(project->sceneCount())
                               .arg(project->shotCount())
                               .arg(project->frameCount())
                               .arg(layers)
                        << "\n";
    return ExitOk;
}

} // namespace ug::cli

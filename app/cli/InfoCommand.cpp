// underglass-cli info FILE [--json] and underglass-cli validate FILE
#include "CliCommand.h"
#include "CliUtil.h"

#include <core/Exporter.h>
#include <core/Project.h>
#include <core/ProjectStore.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace ug::cli {

namespace {

QJsonObject describe(const core::Project& p)
{
    const auto& s = p.settings();
    QJsonObject o;
    o[QStringLiteral("name")] = s.name;
    o[QStringLiteral("fps")] = s.fps;
    o[QStringLiteral("width")] = s.geometry.width;
    o[QStringLiteral("height")] = s.geometry.height;
    o[QStringLiteral("width_mm")] = s.geometry.widthMm;
    o[QStringLiteral("height_mm")] = s.geometry.heightMm;
    o[QStringLiteral("substrate")] = QString::fromLatin1(sim::substrateId(s.substrate).data());
    o[QStringLiteral("pigment_slots")] = s.pigmentSlotsPerLayer;
    QJsonArray palette;
    for (const auto& pig : s.palette)
        palette.append(QString::fromStdString(pig.name));
    o[QStringLiteral("palette")] = palette;
    QJsonArray scenes;
    std::size_t bytes = 0;
    for (const auto& sc : p.scenes()) {
        QJsonObject so;
        so[QStringLiteral("id")] = qint64(sc.id);
        so[QStringLiteral("name")] = sc.name;
        QJsonArray shots;
        for (const auto& sh : sc.shots) {
            QJsonObject ho;
            ho[QStringLiteral("id")] = qint64(sh.id);
            ho[QStringLiteral("name")] = sh.name;
            ho[QStringLiteral("frames")] = int(sh.frames.size());
            // Timeline length, holds counted: what `export` without --frames writes (1..N).
            ho[QStringLiteral("timeline_frames")] = core::Exporter::frameRange(sh).second;
            int keys = 0;
            for (const auto& f : sh.frames)
                keys += f.isKey ? 1 : 0;
            ho[QStringLiteral("keys")] = keys;
            QJsonArray layers;
            for (const auto& l : sh.layers) {
                QJsonObject lo;
                lo[QStringLiteral("id")] = qint64(l.id);
                lo[QStringLiteral("name")] = l.name;
                lo[QStringLiteral("medium")] = QString::fromLatin1(sim::mediumId(l.medium).data());
                lo[QStringLiteral("visible")] = l.visible;
                lo[QStringLiteral("opacity")] = l.opacity;
                layers.append(lo);
            }
            ho[QStringLiteral("layers")] = layers;
            const sim::TiledGrid* prev = nullptr;
            for (const auto& f : sh.frames)
                for (const auto& c : f.canvases) {
                    bytes += c.grid().uniqueBytes(prev);
                    prev = nullptr;
                }
            shots.append(ho);
        }
        so[QStringLiteral("shots")] = shots;
        scenes.append(so);
    }
    o[QStringLiteral("scenes")] = scenes;
    o[QStringLiteral("frames_total")] = p.frameCount();
    return o;
}

// Writes `text` to stdout and flushes it; empty when that worked, else why not (naming stdout).
QString writeStdout(const QByteArray& text)
{
    errno = 0;
    const bool written = std::fwrite(text.constData(), 1, size_t(text.size()), stdout) == size_t(text.size());
    int error = written ? 0 : (errno != 0 ? errno : EIO);
    errno = 0;
    if (std::fflush(stdout) != 0 && error == 0)
        error = errno != 0 ? errno : EIO;
    if (std::ferror(stdout) && error == 0)
        error = EIO;
    if (error == 0)
        return {};
    return QCoreApplication::translate("cli", "stdout: cannot write: %1")
        .arg(QString::fromLocal8Bit(std::strerror(error)));
}

int parseFileArg(QCommandLineParser& p, const QStringList& arguments, const QString& cmd, QString& file)
{
    if (!p.parse(arguments))
        return usageError(cmd, p.errorText());
    if (p.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << helpText(p, arguments.value(0));
        return -1;
    }
    if (p.positionalArguments().size() != 1)
        return usageError(cmd, QCoreApplication::translate("cli", "expected one FILE"));
    file = p.positionalArguments().first();
    return ExitOk;
}

} // namespace

int runInfo(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate("cli", "Describe an Underglass project."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("FILE"), QCoreApplication::translate("cli", "The .ugproj file."));
    p.addOption({QStringLiteral("json"), QCoreApplication::translate("cli", "Print JSON on stdout, for programs.")});
    QString file;
    if (int rc = parseFileArg(p, arguments, QStringLiteral("info"), file); rc != ExitOk)
        return rc < 0 ? ExitOk : rc;
    std::unique_ptr<core::Project> project;
    ProgressPrinter progress(QCoreApplication::translate("cli", "loading"));
    const auto r = core::ProjectStore::load(file, project, p.isSet(QStringLiteral("json")) ? core::ProjectStore::Progress{} : progress.callback());
    progress.finish();
    if (!r.ok)
        return fail(r.error);
    const QJsonObject o = describe(*project);
    if (p.isSet(QStringLiteral("json"))) {
        if (const QString why = writeStdout(QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n');
            !why.isEmpty())
            return fail(why);
        return ExitOk;
    }
    QString text;
    QTextStream out(&text);
    const auto& s = project->settings();
    out << QCoreApplication::translate("cli", "Project:   %1").arg(s.name) << "\n"
        << QCoreApplication::translate("cli", "Canvas:    %1x%2 cells, %3x%4 mm, %5")
               .arg(s.geometry.width)
               .arg(s.geometry.height)
               .arg(s.geometry.widthMm)
               .arg(s.geometry.heightMm)
               .arg(QString::fromLatin1(sim::substrateId(s.substrate).data()))
        << "\n"
        << QCoreApplication::translate("cli", "Frame rate: %1 fps").arg(s.fps) << "\n"
        << QCoreApplication::translate("cli", "Palette:   %1 pigments").arg(s.palette.size()) << "\n";
    for (const auto& sc : project->scenes()) {
        out << QCoreApplication::translate("cli", "Scene '%1'").arg(sc.name) << "\n";
        for (const auto& sh : sc.shots)
            out << "  " << QCoreApplication::translate("cli", "Shot '%1': %2 frames, %3 layers")
                               .arg(sh.name)
                               .arg(sh.frames.size())
                               .arg(sh.layers.size())
                << "\n";
    }
    out.flush();
    if (const QString why = writeStdout(text.toUtf8()); !why.isEmpty())
        return fail(why);
    return ExitOk;
}

int runValidate(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate("cli", "Check an Underglass project; exit 0 when it is sound, 1 naming the first problem."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("FILE"), QCoreApplication::translate("cli", "The .ugproj file."));
    QString file;
    if (int rc = parseFileArg(p, arguments, QStringLiteral("validate"), file); rc != ExitOk)
        return rc < 0 ? ExitOk : rc;
    const auto r = core::ProjectStore::validate(file);
    if (!r.ok)
        return fail(r.error);
    QTextStream(stdout) << QCoreApplication::translate("cli", "%1: ok").arg(file) << "\n";
    return ExitOk;
}

} // namespace ug::cli

// underglass-cli replay SESSION --out FILE.ugproj [--scale K] [--force]
#include "CliCommand.h"
#include "CliUtil.h"

#include <core/Project.h>
#include <core/ProjectStore.h>
#include <core/SessionReplayer.h>

#include <input/SessionPlayer.h>
#include <input/SessionReader.h>

#include <sim/KernelIsa.h>
#include <sim/Stepper.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QTextStream>

namespace ug::cli {

namespace {
// Counts the events on their way to the replayer, for progress and Ctrl-C.
class CountingSink : public input::SessionSink
{
public:
    CountingSink(core::SessionReplayer& r, qint64 total) : m_r(r), m_total(total), m_progress(QCoreApplication::translate("cli", "replaying")) {}
    void onContact(const input::Contact& c) override
    {
        if (m_stopped)
            return;
        m_r.onContact(c);
        tick();
    }
    void onCommand(const input::SessionCommand& c) override
    {
        if (m_stopped)
            return;
        m_r.onCommand(c);
        tick();
    }
    bool stopped() const { return m_stopped; }
    // The file's line of the event the replay failed on (0 while it has not): the header is line
    // 1 and every event a line, in the file's order (the reader refuses time going backwards, so
    // the player's order is the file's).
    qint64 errorLine() const { return m_errorLine; }
    void finish() { m_progress.finish(); }

private:
    void tick()
    {
        if (m_errorLine == 0 && m_r.hasError())
            m_errorLine = m_done + 2;
        ++m_done;
        if (m_done % 64 == 0 || m_done == m_total)
            m_stopped = !m_callback(m_done, m_total) || m_stopped;
    }
    core::SessionReplayer& m_r;
    qint64 m_total;
    qint64 m_done = 0;
    qint64 m_errorLine = 0;
    bool m_stopped = false;
    ProgressPrinter m_progress;
    core::ProjectStore::Progress m_callback = m_progress.callback();
};
} // namespace

int runReplay(const QStringList& arguments)
{
    const QString cmd = QStringLiteral("replay");
    QCommandLineParser p;
    p.setApplicationDescription(QCoreApplication::translate("cli", "Build a project by replaying a recorded session (.ugsession)."));
    p.addHelpOption();
    p.addPositionalArgument(QStringLiteral("SESSION"), QCoreApplication::translate("cli", "The .ugsession file."));
    p.addOption({QStringLiteral("out"), QCoreApplication::translate("cli", "The .ugproj file to write."), QStringLiteral("FILE")});
    p.addOption({QStringLiteral("scale"), QCoreApplication::translate("cli", "Simulate at K times the recorded resolution (same size in mm)."), QStringLiteral("K"), QStringLiteral("1")});
    p.addOption({QStringLiteral("threads"), QCoreApplication::translate("cli", "Simulation threads (0: all cores). The result does not depend on it."), QStringLiteral("N"), QStringLiteral("0")});
    p.addOption({QStringLiteral("force"), QCoreApplication::translate("cli", "Overwrite an existing output file.")});
    p.addOption({QStringLiteral("backend"), QCoreApplication::translate("cli", "Simulation backend: cpu (the reference, default) or gl (OpenGL 4.3 compute; needs a display)."), QStringLiteral("NAME"), QStringLiteral("cpu")});
    if (!p.parse(arguments))
        return usageError(cmd, p.errorText());
    if (p.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << helpText(p, arguments.value(0));
        return ExitOk;
    }
    if (p.positionalArguments().size() != 1)
        return usageError(cmd, QCoreApplication::translate("cli", "expected one SESSION"));
    if (!p.isSet(QStringLiteral("out")))
        return usageError(cmd, QCoreApplication::translate("cli", "--out FILE is required"));
    double scale = 1.0;
    int threads = 0;
    QString err;
    if (!parseDouble(QStringLiteral("--scale"), p.value(QStringLiteral("scale")), 0.125, 16.0, scale, err) ||
        !parseInt(QStringLiteral("--threads"), p.value(QStringLiteral("threads")), 0, 256, threads, err))
        return usageError(cmd, err);
    sim::Backend backend = sim::Backend::Cpu;
    if (!sim::parseBackend(p.value(QStringLiteral("backend")).toStdString(), backend))
        return usageError(cmd, QCoreApplication::translate("cli", "unknown backend '%1' (cpu, gl)").arg(p.value(QStringLiteral("backend"))));
    if (backend == sim::Backend::Gl) {
        QString why;
        if (!enableGlBackend(&why))
            return fail(QCoreApplication::translate("cli", "the GL backend is not available: %1").arg(why));
    }
    // A bare file name that is not in this folder may be one of the installed sessions
    // (demo/demo.ugsession); a path with a folder in it is always the file it names.
    QString session = p.positionalArguments().first();
    if (!QFileInfo::exists(session)) {
        const QString installed = !session.isEmpty() && QFileInfo(session).fileName() == session
                                      ? installedDataPath(QStringLiteral("demo/") + session)
                                      : QString();
        if (installed.isEmpty() || !QFileInfo(installed).isFile())
            return fail(QCoreApplication::translate("cli", "%1: no such file").arg(session));
        QTextStream(stderr) << QCoreApplication::translate(
                                   "cli", "%1 is not in this folder; replaying the installed %2")
                                   .arg(session, installed)
                            << "\n";
        session = installed;
    }

    const QString out = p.value(QStringLiteral("out"));
    if (const QString why = projectFileNameError(QStringLiteral("--out"), out); !why.isEmpty())
        return usageError(cmd, why);
    // --force replaces a project, never the recording it is made from.
    if (QFileInfo(out).exists() &&
        QFileInfo(out).canonicalFilePath() == QFileInfo(session).canonicalFilePath())
        return usageError(
            cmd, QCoreApplication::translate(
                     "cli", "--out %1 is the session being replayed: it would be replaced by the project")
                     .arg(out));
    if (const QString why = checkProjectOutput(out); !why.isEmpty())
        return fail(why);
    if (QFileInfo::exists(out) && !p.isSet(QStringLiteral("force")))
        return fail(QCoreApplication::translate("cli", "%1: the file exists (use --force to overwrite)").arg(out));

    input::SessionHeader header;
    QList<input::SessionEvent> events;
    if (!input::SessionReader::readAll(session, &header, &events, &err))
        return fail(err);
    if (scale != 1.0) {
        const sim::CanvasGeometry recorded{header.canvasWidthCells, header.canvasHeightCells,
                                           header.canvasWidthMm, header.canvasHeightMm};
        sim::CanvasGeometry scaled;
        if (recorded.isValid() && !core::Project::scaledGeometry(recorded, scale, scaled, &err))
            return usageError(cmd,
                              QStringLiteral("--scale %1: %2").arg(p.value(QStringLiteral("scale")), err));
    }
    auto project = core::SessionReplayer::createProject(header, scale, &err);
    if (!project) // the header's settings: line 1
        return fail(QStringLiteral("%1:1: %2").arg(session, err));
    const core::Id shot = project->scenes().front().shots.front().id;
    core::SessionReplayer replayer(*project, shot, 0, backend, threads);
    replayer.setHeader(header);
    CountingSink sink(replayer, events.size());
    input::SessionPlayer player;
    player.setSink(&sink);
    player.setEvents(events);
    // Headless, event by event, so that Ctrl-C stops between events.
    while (!player.atEnd() && !sink.stopped() && !replayer.hasError())
        player.playAll();
    sink.finish();
    if (replayer.hasError())
        return fail(
            QStringLiteral("%1:%2: %3").arg(session, QString::number(sink.errorLine()), replayer.error()));
    if (sink.stopped())
        return fail(QCoreApplication::translate("cli", "interrupted; %1 was not written").arg(out));
    replayer.finish();
    ProgressPrinter saving(QCoreApplication::translate("cli", "saving"));
    const auto r =
        core::ProjectStore::save(*project, out, saving.callback(), core::ProjectStore::SaveMode::Replace);
    saving.finish();
    if (r.cancelled)
        return fail(QCoreApplication::translate("cli", "interrupted; %1 was not written").arg(out));
    if (!r.ok)
        return fail(r.error);
    QString backendText = QString::fromLatin1(replayer.simulation().backendName());
    if (backendText == QLatin1String("cpu")) // which instruction set its kernels run with
        backendText += QStringLiteral(" (%1)").arg(QString::fromLatin1(sim::kernelIsaName(sim::kernelIsa())));
    QTextStream(stderr) << QCoreApplication::translate("cli", "backend: %1").arg(backendText) << "\n";
    QTextStream(stderr) << QCoreApplication::translate("cli", "replayed %1 events into %2: %3 frame(s), %4x%5 cells")
                               .arg(events.size())
                               .arg(out)
                               .arg(project->frameCount())
                               .arg(project->settings().geometry.width)
                               .arg(project->settings().geometry.height)
                        << "\n";
    return ExitOk;
}

} // namespace ug::cli

#include "CliUtil.h"

#include <core/Palette.h>

#ifdef UG_HAVE_SIM_GL
#include <sim/gl/GlBackend.h>
#include <QGuiApplication>
#endif
#include <core/ProjectFill.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTextStream>

#include <csignal>
#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace ug::cli {

namespace {
volatile std::sig_atomic_t g_interrupted = 0;
void onSignal(int)
{
    g_interrupted = 1;
}
QString tr(const char* s)
{
    return QCoreApplication::translate("cli", s);
}
} // namespace

QString helpText(const QCommandLineParser& parser, const QString& commandLine)
{
    QString text = parser.helpText();
    const QStringList args = QCoreApplication::arguments();
    const qsizetype lineEnd = text.indexOf(QLatin1Char('\n'));
    if (!args.isEmpty() && !args.constFirst().isEmpty()) {
        const qsizetype at = text.left(lineEnd < 0 ? text.size() : lineEnd).indexOf(args.constFirst());
        if (at >= 0)
            text.replace(at, args.constFirst().size(), commandLine);
    }
    return text;
}

QString installedDataPath(const QString& relative)
{
    const QString path = QDir::cleanPath(QCoreApplication::applicationDirPath() +
                                         QStringLiteral("/../share/underglass/") + relative);
    return QFileInfo::exists(path) ? path : QString();
}

bool parseSize(const QString& text, int& w, int& h, QString& error)
{
    static const QRegularExpression re(QStringLiteral("^(\\d{1,6})x(\\d{1,6})$"));
    const auto m = re.match(text);
    if (!m.hasMatch()) {
        error = tr("--size '%1' is not WxH (e.g. 1024x1024)").arg(text);
        return false;
    }
    w = m.captured(1).toInt();
    h = m.captured(2).toInt();
    if (w < 1 || h < 1 || w > 16384 || h > 16384) {
        error = tr("--size %1 is outside 1x1 to 16384x16384").arg(text);
        return false;
    }
    return true;
}

bool parseSizeMm(const QString& text, double& w, double& h, QString& error)
{
    const QStringList parts = text.split(QLatin1Char('x'));
    bool ok1 = false, ok2 = false;
    if (parts.size() == 2) {
        w = parts[0].toDouble(&ok1);
        h = parts[1].toDouble(&ok2);
    }
    if (!ok1 || !ok2 || !std::isfinite(w) || !std::isfinite(h) || w <= 0.0 || h <= 0.0 || w > 1e6 || h > 1e6) {
        error = tr("--mm '%1' is not a positive WxH in millimetres (e.g. 200x150)").arg(text);
        return false;
    }
    return true;
}

bool parseInt64(const QString& option, const QString& text, qint64 lo, qint64 hi, qint64& out, QString& error)
{
    bool ok = false;
    const qint64 v = text.toLongLong(&ok);
    if (!ok || v < lo || v > hi) {
        error = tr("%1 '%2' must be a whole number from %3 to %4").arg(option, text).arg(lo).arg(hi);
        return false;
    }
    out = v;
    return true;
}

bool parseInt(const QString& option, const QString& text, int lo, int hi, int& out, QString& error)
{
    qint64 v = 0;
    if (!parseInt64(option, text, lo, hi, v, error))
        return false;
    out = int(v);
    return true;
}

bool parseDouble(const QString& option, const QString& text, double lo, double hi, double& out, QString& error)
{
    bool ok = false;
    const double v = text.toDouble(&ok);
    if (!ok || !std::isfinite(v) || v < lo || v > hi) {
        error = tr("%1 '%2' must be a number from %3 to %4").arg(option, text).arg(lo).arg(hi);
        return false;
    }
    out = v;
    return true;
}

bool enableGlBackend(QString* why)
{
#ifdef UG_HAVE_SIM_GL
    std::string reason;
    if (!qobject_cast<QGuiApplication*>(QCoreApplication::instance())) {
        *why = tr("the command runs without a window system (start it with a display)");
        return false;
    }
    if (!sim::gl::registerGlBackend(&reason)) {
        *why = QString::fromStdString(reason);
        return false;
    }
    return true;
#else
    *why = tr("this build has no OpenGL backend");
    return false;
#endif
}

QString projectFileNameError(const QString& option, const QString& path)
{
    if (path.isEmpty())
        return QCoreApplication::translate("cli", "%1 is empty: name the project file to write").arg(option);
    if (path.endsWith(QLatin1Char('/')) || path.endsWith(QStringLiteral("/.")) ||
        path == QLatin1String(".") || path.endsWith(QStringLiteral("/..")) || path == QLatin1String(".."))
        return QCoreApplication::translate("cli",
                                           "%1 '%2' names a folder: name the project file to write in it")
            .arg(option, path);
    return {};
}

QString checkProjectOutput(const QString& path)
{
    const QFileInfo info(path);
    if (info.isDir())
        return QCoreApplication::translate("cli", "%1 is a folder, not a project file").arg(path);
    const QFileInfo folder(info.absolutePath());
    // A missing folder is made, as export makes its output folder.
    if (!folder.exists() && !QDir().mkpath(folder.filePath()))
        return QCoreApplication::translate("cli", "%1: cannot create the folder %2")
            .arg(path, folder.filePath());
    if (!QFileInfo(folder.filePath()).isDir() || !QFileInfo(folder.filePath()).isWritable())
        return QCoreApplication::translate("cli", "%1: the folder %2 is not writable")
            .arg(path, folder.filePath());
    return {};
}

std::vector<sim::Pigment> defaultPalette()
{
    return core::Palette::defaultPalette();
}

void fillProject(core::Project& project, std::uint32_t seed)
{
    core::fillProject(project, seed);
}

ProgressPrinter::ProgressPrinter(const QString& what) : m_what(what), m_tty(isatty(STDERR_FILENO) != 0)
{
    installSignalHandlers();
}

bool ProgressPrinter::interrupted()
{
    return g_interrupted != 0;
}

void ProgressPrinter::installSignalHandlers()
{
    // A closed terminal or ssh session (SIGHUP) stops the work as Ctrl-C does, so that nothing
    // half-written is left; a reader of the progress that went away (`2>&1 | head`) is no reason
    // to stop: the progress is dropped and the work finishes.
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    // Under nohup (SIGHUP ignored when started) a hang-up stays ignored.
    if (std::signal(SIGHUP, SIG_IGN) != SIG_IGN)
        std::signal(SIGHUP, onSignal);
    std::signal(SIGPIPE, SIG_IGN);
}

core::ProjectStore::Progress ProgressPrinter::callback()
{
    return [this](std::int64_t done, std::int64_t total) {
        const int pct = total > 0 ? int(done * 100 / total) : 100;
        if (m_tty) {
            const int bars = pct / 4;
            std::fprintf(stderr, "\r%s [%-25s] %3d%%", m_what.toLocal8Bit().constData(),
                         QByteArray(bars, '#').constData(), pct);
            std::fflush(stderr);
        } else if (pct / 10 != m_lastShown / 10) {
            std::fprintf(stderr, "%s: %d%%\n", m_what.toLocal8Bit().constData(), pct);
        }
        m_lastShown = pct;
        return !interrupted();
    };
}

void ProgressPrinter::finish()
{
    if (m_tty && m_lastShown >= 0)
        std::fprintf(stderr, "\n");
}

} // namespace ug::cli

// underglass-cli: batch front end. Thin: every command calls into ug::core / ug::input.
#include "CliCommand.h"
#include "CliUtil.h"

#include <QCoreApplication>
#ifdef UG_HAVE_SIM_GL
#include <QGuiApplication>
#endif

#include <memory>
#include <QLibraryInfo>
#include <QLocale>
#include <QTextStream>
#include <QTranslator>

#include <array>
#include <cstdio>

namespace ug::cli {

namespace {
// Retries a missed lookup under "ug::any", where translations/ files every message again:
// some messages are looked up by a file's context that lupdate does not see.
class FallbackTranslator : public QTranslator
{
public:
    using QTranslator::QTranslator;
    QString translate(const char* context, const char* source, const char* disambiguation, int n) const override
    {
        QString t = QTranslator::translate(context, source, disambiguation, n);
        if (t.isNull())
            t = QTranslator::translate("ug::any", source, disambiguation, n);
        return t;
    }
};

const std::array kCommands = {
    CliCommand{"new", QT_TRANSLATE_NOOP("cli", "Create a project file"), &runNew},
    CliCommand{"info", QT_TRANSLATE_NOOP("cli", "Describe a project file (--json for programs)"), &runInfo},
    CliCommand{"validate", QT_TRANSLATE_NOOP("cli", "Check a project file; exit 1 naming the problem"), &runValidate},
    CliCommand{"export", QT_TRANSLATE_NOOP("cli", "Export shots as colour-managed image sequences"), &runExport},
    CliCommand{"replay", QT_TRANSLATE_NOOP("cli", "Build a project by replaying a recorded session"), &runReplay},
    CliCommand{"track", QT_TRANSLATE_NOOP("cli", "Track an FTIR video; contacts as JSON Lines on stdout"), &runTrack},
};

void printUsage(FILE* to)
{
    QTextStream out(to);
    out << QCoreApplication::translate("cli", "Usage: underglass-cli COMMAND [options]") << "\n\n"
        << QCoreApplication::translate("cli", "Commands:") << "\n";
    for (const auto& c : kCommands)
        out << "  " << QString::fromLatin1(c.name).leftJustified(10) << QCoreApplication::translate("cli", c.summary)
            << "\n";
    out << "\n" << QCoreApplication::translate("cli", "Run 'underglass-cli COMMAND --help' for a command's options.")
        << "\n";
}
} // namespace

int fail(const QString& message)
{
    QTextStream(stderr) << "underglass-cli: " << message << "\n";
    return ExitFailed;
}

int usageError(const QString& command, const QString& message)
{
    QTextStream(stderr) << "underglass-cli " << command << ": " << message << "\n"
                        << QCoreApplication::translate("cli", "Try 'underglass-cli %1 --help'.").arg(command) << "\n";
    return ExitUsage;
}

} // namespace ug::cli

namespace {
// The GL backend needs a window-system connection: only then is the application a GUI one.
bool wantsGl(int argc, char** argv)
{
    // Without a display Qt would abort; the command then says why GL is unavailable.
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        return false;
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "--backend=gl" || (a == "--backend" && i + 1 < argc && QByteArray(argv[i + 1]) == "gl"))
            return true;
    }
    return false;
}
} // namespace

int main(int argc, char** argv)
{
#ifdef UG_HAVE_SIM_GL
    std::unique_ptr<QCoreApplication> holder(wantsGl(argc, argv) ? new QGuiApplication(argc, argv)
                                                                 : new QCoreApplication(argc, argv));
#else
    std::unique_ptr<QCoreApplication> holder(new QCoreApplication(argc, argv));
#endif
    QCoreApplication& app = *holder;
    Q_UNUSED(app);
    QCoreApplication::setApplicationName(QStringLiteral("underglass-cli"));
    QCoreApplication::setOrganizationName(QStringLiteral("Underglass"));
    QCoreApplication::setApplicationVersion(QStringLiteral(UG_VERSION));
    // Messages in the language of the locale (LANGUAGE, LC_ALL, LC_MESSAGES, LANG), when
    // there is a translation; see translations/.
    ug::cli::FallbackTranslator ours;
    QTranslator qt;
    const QString translations = ug::cli::installedDataPath(QStringLiteral("translations"));
    if (!translations.isEmpty() &&
        ours.load(QLocale::system(), QStringLiteral("underglass"), QStringLiteral("_"), translations)) {
        if (qt.load(QLocale::system(), QStringLiteral("qtbase"), QStringLiteral("_"),
                    QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
            QCoreApplication::installTranslator(&qt);
        QCoreApplication::installTranslator(&ours);
    }

    QStringList args = QCoreApplication::arguments();
    if (args.size() < 2) {
        ug::cli::printUsage(stderr);
        return ug::cli::ExitUsage;
    }
    const QString first = args.at(1);
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        QTextStream(stdout) << "underglass-cli " << QCoreApplication::applicationVersion() << "\n";
        return ug::cli::ExitOk;
    }
    if (first == QLatin1String("--help") || first == QLatin1String("-h") || first == QLatin1String("help")) {
        ug::cli::printUsage(stdout);
        return ug::cli::ExitOk;
    }
    for (const auto& c : ug::cli::kCommands) {
        if (first == QLatin1String(c.name)) {
            args.removeAt(1);
            args[0] = QStringLiteral("underglass-cli ") + first;
            return c.run(args);
        }
    }
    QTextStream(stderr) << "underglass-cli: " << QCoreApplication::translate("cli", "unknown command '%1'").arg(first)
                        << "\n";
    ug::cli::printUsage(stderr);
    return ug::cli::ExitUsage;
}

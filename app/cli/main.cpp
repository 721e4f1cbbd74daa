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
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <string>

#include <csignal>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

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
// Whether something listens on the stream socket `addr` (connect within two seconds).
bool answers(int family, const sockaddr* addr, socklen_t len)
{
    const int fd = ::socket(family, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    if (fd < 0)
        return false;
    bool ok = ::connect(fd, addr, len) == 0;
    if (!ok && errno == EINPROGRESS) {
        pollfd p{fd, POLLOUT, 0};
        int err = 0;
        socklen_t el = sizeof err;
        ok = ::poll(&p, 1, 2000) == 1 && ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &el) == 0 && err == 0;
    }
    ::close(fd);
    return ok;
}

bool unixAnswers(const std::string& path, bool abstract)
{
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    const std::size_t off = abstract ? 1 : 0;
    if (path.size() + off >= sizeof a.sun_path)
        return false;
    std::memcpy(a.sun_path + off, path.data(), path.size());
    return answers(AF_UNIX, reinterpret_cast<const sockaddr*>(&a),
                   socklen_t(offsetof(sockaddr_un, sun_path) + off + path.size() + (abstract ? 0 : 1)));
}

// Whether an X server answers on `display` ([host]:N[.screen]): ':N' and 'unix:N' are the
// socket /tmp/.X11-unix/XN (abstract or on disk), '/path:N' that path, 'host:N' TCP 6000 + N.
// Qt's xcb plugin aborts the process when it cannot connect, so the CLI asks first.
bool xServerAnswers(const QByteArray& display)
{
    const int colon = display.lastIndexOf(':');
    if (colon < 0)
        return false;
    const QByteArray host = display.left(colon);
    if (host.endsWith(':'))
        return true; // DECnet: let Qt try
    QByteArray num = display.mid(colon + 1);
    if (const int dot = num.indexOf('.'); dot >= 0)
        num.truncate(dot);
    bool ok = false;
    const int n = num.toInt(&ok);
    if (!ok || n < 0 || n > 59535)
        return false;
    if (host.startsWith('/'))
        return unixAnswers(display.toStdString(), false) || unixAnswers(host.toStdString(), false);
    if (host.isEmpty() || host == "unix") {
        const std::string path = "/tmp/.X11-unix/X" + std::to_string(n);
        return unixAnswers(path, true) || unixAnswers(path, false);
    }
    addrinfo hints{};
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* list = nullptr;
    if (::getaddrinfo(host.constData(), std::to_string(6000 + n).c_str(), &hints, &list) != 0)
        return false;
    bool up = false;
    for (addrinfo* a = list; a && !up; a = a->ai_next)
        up = answers(a->ai_family, a->ai_addr, a->ai_addrlen);
    ::freeaddrinfo(list);
    return up;
}

// Whether a QGuiApplication starts here: tried in a child process (Qt ends the process when no
// platform plugin starts: a Wayland display that is not there, an unknown QT_QPA_PLATFORM), with
// its messages silenced and its fatal one an exit (no abort, so no core dump or crash report).
// One that has not started within ten seconds does not. Asked only where xServerAnswers cannot
// tell; runs before the process has threads.
bool guiStarts(int argc, char** argv)
{
    std::fflush(nullptr);
    // With SIGCHLD ignored the child would be reaped unseen, and its failure read as a start.
    struct sigaction dfl
    {
    }, before{};
    dfl.sa_handler = SIG_DFL;
    ::sigemptyset(&dfl.sa_mask);
    ::sigaction(SIGCHLD, &dfl, &before);
    const pid_t pid = ::fork();
    if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
        if (null >= 0) {
            ::dup2(null, STDOUT_FILENO);
            ::dup2(null, STDERR_FILENO);
        }
#ifdef UG_HAVE_SIM_GL
        qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString&) {
            if (type == QtFatalMsg)
                ::_exit(1);
        });
        {
            QGuiApplication probe(argc, argv);
        }
#endif
        ::_exit(0);
    }
    bool started = false;
    if (pid > 0) {
        int status = 0;
        pid_t done = 0;
        for (int waited = 0; (done = ::waitpid(pid, &status, WNOHANG)) == 0 && waited < 10000; waited += 20)
            ::usleep(20000);
        if (done == 0) {
            ::kill(pid, SIGKILL);
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
            }
        } else {
            started = done == pid && WIFEXITED(status) && WEXITSTATUS(status) == 0;
        }
    }
    ::sigaction(SIGCHLD, &before, nullptr);
    return started;
}

// The GL backend needs a window-system connection: only then is the application a GUI one.
// When it would connect to an X server that does not answer (a stale DISPLAY), *deadDisplay
// names the display and the answer is false; when another platform would not start (Wayland,
// or whatever QT_QPA_PLATFORM names), *deadPlatform names it.
bool wantsGl(int argc, char** argv, QByteArray* deadDisplay, QByteArray* deadPlatform)
{
    bool gl = false;
    for (int i = 1; i < argc; ++i) {
        const QByteArray a(argv[i]);
        if (a == "--backend=gl" || (a == "--backend" && i + 1 < argc && QByteArray(argv[i + 1]) == "gl"))
            gl = true;
    }
    // Without a display Qt would abort; the command then says why GL is unavailable.
    if (!gl || (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
                qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")))
        return false;
    // Qt connects to X when asked for xcb, or by default when there is no Wayland display.
    const QByteArray platform = qgetenv("QT_QPA_PLATFORM");
    const bool x11 =
        platform.startsWith("xcb") || (platform.isEmpty() && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"));
    if (x11 && !xServerAnswers(qgetenv("DISPLAY"))) {
        *deadDisplay = qgetenv("DISPLAY");
        return false;
    }
    if (!x11 && !guiStarts(argc, argv)) {
        // With no QT_QPA_PLATFORM Qt picks one itself (Wayland, or X when that fails).
        *deadPlatform = platform.isEmpty() ? QByteArray("WAYLAND_DISPLAY='" + qgetenv("WAYLAND_DISPLAY") +
                                                        "', DISPLAY='" + qgetenv("DISPLAY") + "'")
                                           : QByteArray("QT_QPA_PLATFORM='" + platform + "'");
        return false;
    }
    return true;
}
} // namespace

int main(int argc, char** argv)
{
#ifdef UG_HAVE_SIM_GL
    QByteArray deadDisplay, deadPlatform;
    std::unique_ptr<QCoreApplication> holder(wantsGl(argc, argv, &deadDisplay, &deadPlatform)
                                                 ? new QGuiApplication(argc, argv)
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
#ifdef UG_HAVE_SIM_GL
            // Where the GL backend's window system would not start, the command says so (its
            // --help still works).
            const bool help = args.contains(QLatin1String("--help")) || args.contains(QLatin1String("-h"));
            if (!deadDisplay.isNull() && !help)
                return ug::cli::fail(QCoreApplication::translate("cli",
                                                                 "the GL backend needs a display, but no X "
                                                                 "server answers on DISPLAY '%1'")
                                         .arg(QString::fromLocal8Bit(deadDisplay)));
            if (!deadPlatform.isNull() && !help)
                return ug::cli::fail(QCoreApplication::translate("cli",
                                                                 "the GL backend needs a display, but no Qt "
                                                                 "platform starts with %1")
                                         .arg(QString::fromLocal8Bit(deadPlatform)));
#endif
            // Qt reads arguments (and so file names) as UTF-8: a name in another encoding would
            // come out as a different name, and be "no such file".
            for (int i = 2; i < argc; ++i) {
                const QByteArray raw(argv[i]);
                if (QString::fromUtf8(raw).toUtf8() == raw)
                    continue;
                QString shown;
                for (const char ch : raw) {
                    const auto b = static_cast<unsigned char>(ch);
                    shown += b >= 0x20 && b < 0x7f ? QString(QLatin1Char(char(b)))
                                                   : QStringLiteral("\\x%1").arg(b, 2, 16, QLatin1Char('0'));
                }
                return ug::cli::usageError(
                    first, QCoreApplication::translate("cli", "argument '%1' is not valid UTF-8, "
                                                              "which is how file names and options "
                                                              "are read: rename the file")
                               .arg(shown));
            }
            return c.run(args);
        }
    }
    QTextStream(stderr) << "underglass-cli: " << QCoreApplication::translate("cli", "unknown command '%1'").arg(first)
                        << "\n";
    ug::cli::printUsage(stderr);
    return ug::cli::ExitUsage;
}

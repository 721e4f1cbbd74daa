#pragma once
// Argument parsing and progress output shared by the CLI commands.
#include <core/ProjectStore.h>

#include <QString>

class QCommandLineParser;

#include <cstdint>
#include <vector>

namespace ug::core {
class Project;
}
namespace ug::sim {
struct Pigment;
}

namespace ug::cli {

bool parseSize(const QString& text, int& w, int& h, QString& error);
bool parseSizeMm(const QString& text, double& w, double& h, QString& error);
bool parseInt(const QString& option, const QString& text, int lo, int hi, int& out, QString& error);
bool parseInt64(const QString& option, const QString& text, qint64 lo, qint64 hi, qint64& out, QString& error);
bool parseDouble(const QString& option, const QString& text, double lo, double hi, double& out, QString& error);

// An installed data file or folder: <exe>/../share/underglass/RELATIVE (so /usr/share/underglass
// for /usr/bin/underglass-cli); empty when it is not there.
QString installedDataPath(const QString& relative);

// Empty when a project file can be written at `path` (its folder exists, made if missing, and
// is writable, and the path is not a folder); else the reason, naming the path. Asked before
// the work starts.
QString checkProjectOutput(const QString& path);
// Empty when `path` can name a project file to write (not empty, not ending in a folder
// separator); else the reason, for a usage error before anything is made.
QString projectFileNameError(const QString& option, const QString& path);

// A command's --help text with its usage line naming `commandLine` ("underglass-cli export"):
// QCommandLineParser names the program by the path it was started from.
QString helpText(const QCommandLineParser& parser, const QString& commandLine);

std::vector<sim::Pigment> defaultPalette();
// Registers the OpenGL backend when this build has it and a GL 4.3 context can be made
// (the CLI then runs a QGuiApplication, see main.cpp); false with the reason otherwise.
bool enableGlBackend(QString* why);
void fillProject(core::Project& project, std::uint32_t seed);

// Progress on stderr: a bar on a terminal, a line per 10% otherwise. Stops the work
// (callback returns false) once SIGINT or SIGTERM arrived.
class ProgressPrinter
{
public:
    explicit ProgressPrinter(const QString& what);
    core::ProjectStore::Progress callback();
    void finish();
    static bool interrupted();
    static void installSignalHandlers();

private:
    QString m_what;
    int m_lastShown = -1;
    bool m_tty;
};

} // namespace ug::cli

#pragma once
// One `underglass-cli` command. Each command parses its own arguments with
// QCommandLineParser (so each has --help) and returns the exit status of
// CONVENTIONS.md: 0 success, 1 the work failed, 2 bad usage.
#include <QStringList>

namespace ug::cli {

enum ExitCode { ExitOk = 0, ExitFailed = 1, ExitUsage = 2 };

struct CliCommand
{
    const char* name;
    const char* summary; // untranslated source text; shown through tr()
    int (*run)(const QStringList& arguments); // arguments[0] is "underglass-cli COMMAND"
};

// Prints "underglass-cli: MESSAGE" on stderr and returns ExitFailed.
int fail(const QString& message);
// Prints the usage error and a hint to --help on stderr; returns ExitUsage.
int usageError(const QString& command, const QString& message);

// The commands, each in its own file.
int runNew(const QStringList& arguments);
int runInfo(const QStringList& arguments);
int runValidate(const QStringList& arguments);
int runTrack(const QStringList& arguments);
int runReplay(const QStringList& arguments);
int runExport(const QStringList& arguments);

} // namespace ug::cli

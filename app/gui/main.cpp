// underglass: the desktop application. Thin on purpose: the window and everything in it
// live in ug::ui.
#include <ui/LanguageSetting.h>
#include <ui/MainWindow.h>
#include <ui/SimulationController.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

namespace {
// The application's ID: the installed .desktop file (packaging/) and icon (resources/icons/)
// are named after it, so the desktop matches windows to the launcher and its icon.
constexpr auto kAppId = "org.underglass.Underglass";

// The icon theme's icon when installed; else the PNGs of an install prefix or a build tree
// next to the executable.
QIcon applicationIcon()
{
    const QString id = QString::fromLatin1(kAppId);
    QIcon icon = QIcon::fromTheme(id);
    if (!icon.isNull())
        return icon;
    const QDir bin(QApplication::applicationDirPath());
    for (const QString& root :
         {QStringLiteral("../share/icons/hicolor"), QStringLiteral("../../resources/icons/hicolor")}) {
        for (int size : {16, 22, 24, 48, 64, 128, 512}) {
            const QString png =
                bin.filePath(QStringLiteral("%1/%2x%2/apps/%3.png").arg(root).arg(size).arg(id));
            if (QFileInfo::exists(png))
                icon.addFile(png, QSize(size, size));
        }
        if (!icon.isNull())
            break;
    }
    return icon;
}
} // namespace

int main(int argc, char** argv)
{
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Underglass"));
    QApplication::setOrganizationName(QStringLiteral("Underglass"));
    QApplication::setApplicationVersion(QStringLiteral(UG_VERSION));
    QGuiApplication::setDesktopFileName(QString::fromLatin1(kAppId));
    QApplication::setWindowIcon(applicationIcon());
    ug::ui::LanguageSetting::installTranslators(app);

    QCommandLineParser parser;
    parser.setApplicationDescription(QApplication::translate("main", "Paint-on-glass animation"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QApplication::translate("main", "A project to open (.ugproj)"),
                                 QStringLiteral("[FILE]"));
    const QCommandLineOption backend(
        QStringLiteral("backend"),
        QApplication::translate("main", "Simulation backend for this run: auto (the GPU unless it is a software "
                                        "renderer), cpu (the reference) or gl (OpenGL 4.3 compute). Default: the "
                                        "Canvas > Simulation Backend choice."),
        QStringLiteral("NAME"));
    parser.addOption(backend);
    parser.process(app);
    ug::ui::SimulationController::BackendChoice choice{};
    if (parser.isSet(backend) && !ug::ui::SimulationController::choiceFromKey(parser.value(backend), choice)) {
        std::fprintf(stderr, "%s\n",
                     qPrintable(QApplication::translate("main", "unknown backend '%1' (auto, cpu, gl)").arg(parser.value(backend))));
        return 2;
    }

    ug::ui::MainWindow window;
    if (parser.isSet(backend))
        window.setBackendChoice(choice);
    ug::ui::LanguageSetting::addMenuTo(&window);
    window.show();
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty())
        window.openFile(QFileInfo(files.first()).absoluteFilePath());
    else
        QTimer::singleShot(0, &window, &ug::ui::MainWindow::offerRecovery);
    return app.exec();
}

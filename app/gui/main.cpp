// underglass: the desktop application. Thin on purpose: the window and everything in it
// live in ug::ui.
#include <ui/LanguageSetting.h>
#include <ui/MainWindow.h>
#include <ui/SimulationController.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

int main(int argc, char** argv)
{
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("Underglass"));
    QApplication::setOrganizationName(QStringLiteral("Underglass"));
    QApplication::setApplicationVersion(QStringLiteral(UG_VERSION));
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

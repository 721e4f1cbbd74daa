// underglass: the desktop application. Thin on purpose: the window and everything in it
// live in ug::ui.
#include <ui/LanguageSetting.h>
#include <ui/MainWindow.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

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
    parser.process(app);

    ug::ui::MainWindow window;
    ug::ui::LanguageSetting::addMenuTo(&window);
    window.show();
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty())
        window.openFile(QFileInfo(files.first()).absoluteFilePath());
    else
        QTimer::singleShot(0, &window, &ug::ui::MainWindow::offerRecovery);
    return app.exec();
}

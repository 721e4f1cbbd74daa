#include "LanguageSetting.h"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QTranslator>

namespace ug::ui {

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
} // namespace

QString LanguageSetting::translationsDir()
{
    const QString env = qEnvironmentVariable("UG_TRANSLATIONS_DIR");
    if (!env.isEmpty())
        return env;
    return QDir::cleanPath(QCoreApplication::applicationDirPath() + QStringLiteral("/../share/underglass/translations"));
}

QStringList LanguageSetting::availableLanguages()
{
    QStringList codes;
    const QStringList files = QDir(translationsDir()).entryList({QStringLiteral("underglass_*.qm")}, QDir::Files, QDir::Name);
    for (const QString& f : files)
        codes << f.mid(11, f.size() - 14); // underglass_ ... .qm
    return codes;
}

QString LanguageSetting::chosenLanguage()
{
    return QSettings().value(settingsKey()).toString();
}

void LanguageSetting::setChosenLanguage(const QString& code)
{
    QSettings().setValue(settingsKey(), code);
}

QString LanguageSetting::installTranslators(QCoreApplication& app)
{
    const QString chosen = chosenLanguage();
    const QLocale locale = chosen.isEmpty() ? QLocale::system() : QLocale(chosen);
    if (!chosen.isEmpty())
        QLocale::setDefault(locale);
    auto* ours = new FallbackTranslator(&app);
    if (!ours->load(locale, QStringLiteral("underglass"), QStringLiteral("_"), translationsDir())) {
        // No translation for that language: English, with its plural forms ("1 frame").
        if (ours->load(QStringLiteral("underglass_en"), translationsDir()))
            QCoreApplication::installTranslator(ours);
        else
            delete ours;
        return QStringLiteral("en");
    }
    // Qt's own strings (standard buttons, the command line help), when installed.
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);
    else
        delete qt;
    QCoreApplication::installTranslator(ours);
    return ours->language();
}

QString LanguageSetting::nativeName(const QString& code)
{
    QString name = QLocale(code).nativeLanguageName();
    if (name.isEmpty())
        return code;
    name[0] = name[0].toUpper();
    return name;
}

QMenu* LanguageSetting::createMenu(QWidget* parent)
{
    auto* menu = new QMenu(tr("&Language"), parent);
    menu->setObjectName(QStringLiteral("menuLanguage"));
    auto* group = new QActionGroup(menu);
    const QString current = chosenLanguage();
    auto add = [&](const QString& code, const QString& label) {
        QAction* a = menu->addAction(label);
        a->setCheckable(true);
        a->setChecked(code == current);
        a->setData(code);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, menu, [code, parent] {
            if (code == chosenLanguage())
                return;
            setChosenLanguage(code);
            QMessageBox::information(parent, tr("Language"),
                                     tr("The language will change the next time Underglass starts."));
        });
    };
    add(QString(), tr("System Language"));
    menu->addSeparator();
    add(QStringLiteral("en"), QStringLiteral("English"));
    for (const QString& code : availableLanguages())
        if (code != QLatin1String("en")) // the plural forms of the sources, listed above
            add(code, nativeName(code));
    return menu;
}

void LanguageSetting::addMenuTo(QMainWindow* window)
{
    QMenu* menu = createMenu(window);
    // The Edit menu holds the other settings (undo budget, autosave): find it by one of them.
    if (auto* autosave = window->findChild<QAction*>(QStringLiteral("actionAutosave"))) {
        for (QObject* o : autosave->associatedObjects()) {
            if (auto* edit = qobject_cast<QMenu*>(o)) {
                edit->addMenu(menu);
                return;
            }
        }
    }
    window->menuBar()->addMenu(menu);
}

} // namespace ug::ui

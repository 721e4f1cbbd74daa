#pragma once
// The interface language: the system locale unless the user chose one (QSettings
// "ui/language": a language code such as "nl", empty for the system's). Installs Qt's and
// Underglass's translators at start-up and offers the choice as an Edit > Language menu;
// a change takes effect at the next start, as the widgets do not retranslate live.
#include <QCoreApplication>
#include <QString>
#include <QStringList>

class QMainWindow;
class QMenu;
class QWidget;

namespace ug::ui {

class LanguageSetting
{
    Q_DECLARE_TR_FUNCTIONS(ug::ui::LanguageSetting)

public:
    static QString settingsKey() { return QStringLiteral("ui/language"); }

    // Where underglass_<lang>.qm live: <exe>/../share/underglass/translations (installed, and
    // the build tree), or $UG_TRANSLATIONS_DIR.
    static QString translationsDir();
    // The languages there are translations for, as codes ("fr", "nl"); English is built in.
    static QStringList availableLanguages();
    // The chosen language code, or empty for the system's.
    static QString chosenLanguage();
    static void setChosenLanguage(const QString& code);
    // Loads and installs the translators for the chosen language (or the system locale).
    // Returns the language in use, "en" when none of ours matched.
    static QString installTranslators(QCoreApplication& app);
    // The language's own name for itself, e.g. "Nederlands".
    static QString nativeName(const QString& code);
    // A menu of the languages, checked at the current choice; choosing one saves it and says
    // that it applies at the next start.
    static QMenu* createMenu(QWidget* parent);
    // Adds that menu to the window's Edit menu (after its other settings), or to the menu bar.
    static void addMenuTo(QMainWindow* window);
};

} // namespace ug::ui

#pragma once
// A plugin as its metadata describes it, known before the plugin is loaded.
#include <QString>

namespace ug::input {

struct InputSourceInfo
{
    QString id;          // "mouse", "tablet", "touch", "ftir"
    QString kind;        // "pointer" or "camera"
    int apiVersion = 0;
    QString name;        // untranslated; translate with QCoreApplication::translate("ug::input::plugins", ...)
    QString description; // likewise
    QString fileName;    // empty for a static plugin
};

} // namespace ug::input

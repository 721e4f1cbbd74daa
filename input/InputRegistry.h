#pragma once
// Finds input plugins, static and dynamic, by reading their metadata without loading them,
// lists them, and instantiates one by id. Plugins built for another API version are listed
// in rejected() with the reason, never loaded.
#include "InputSourceInfo.h"

#include <QCoreApplication>
#include <QList>
#include <QStringList>

class QObject;

namespace ug::input {

class InputSource;

class InputRegistry
{
    Q_DECLARE_TR_FUNCTIONS(ug::input::InputRegistry)

public:
    InputRegistry();

    // Rescans the static plugins and every file in the search paths.
    void refresh();
    void setSearchPaths(const QStringList& paths);
    QStringList searchPaths() const { return m_searchPaths; }

    QList<InputSourceInfo> available() const { return m_available; }
    bool contains(const QString& id) const;
    InputSourceInfo info(const QString& id) const;
    QStringList rejected() const { return m_rejected; }

    // Loads the plugin (if not yet) and creates a source; null with errorString() on failure.
    InputSource* create(const QString& id, QObject* parent = nullptr);
    QString errorString() const { return m_error; }

private:
    bool accept(const QJsonObject& metaData, const QString& fileName, InputSourceInfo* info);

    QStringList m_searchPaths;
    QList<InputSourceInfo> m_available;
    QStringList m_rejected;
    QString m_error;
};

} // namespace ug::input

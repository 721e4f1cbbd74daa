#include "InputRegistry.h"

#include "InputSource.h"
#include "InputSourceFactory.h"

#include <QDir>
#include <QJsonObject>
#include <QLibrary>
#include <QPluginLoader>

namespace ug::input {

InputRegistry::InputRegistry()
{
    refresh();
}

void InputRegistry::setSearchPaths(const QStringList& paths)
{
    m_searchPaths = paths;
    refresh();
}

bool InputRegistry::accept(const QJsonObject& metaData, const QString& fileName, InputSourceInfo* info)
{
    if (metaData.value(QLatin1String("IID")).toString() != QLatin1String(UgInputSourceFactory_iid))
        return false; // another kind of plugin: not ours to judge
    const QJsonObject md = metaData.value(QLatin1String("MetaData")).toObject();
    const QString where = fileName.isEmpty() ? metaData.value(QLatin1String("className")).toString() : fileName;
    InputSourceInfo i;
    i.id = md.value(QLatin1String("id")).toString();
    i.kind = md.value(QLatin1String("kind")).toString();
    i.apiVersion = md.value(QLatin1String("apiVersion")).toInt();
    i.name = md.value(QLatin1String("name")).toString();
    i.description = md.value(QLatin1String("description")).toString();
    i.fileName = fileName;
    if (i.id.isEmpty()) {
        m_rejected << tr("%1: the plugin metadata has no id").arg(where);
        return false;
    }
    if (i.apiVersion != InputSourceFactory::kApiVersion) {
        m_rejected << tr("%1: input plugin API version %2, this Underglass needs %3")
                          .arg(where)
                          .arg(i.apiVersion)
                          .arg(InputSourceFactory::kApiVersion);
        return false;
    }
    if (contains(i.id)) {
        m_rejected << tr("%1: a plugin with id '%2' is already registered").arg(where, i.id);
        return false;
    }
    *info = i;
    return true;
}

void InputRegistry::refresh()
{
    m_available.clear();
    m_rejected.clear();
    InputSourceInfo info;
    for (const QStaticPlugin& plugin : QPluginLoader::staticPlugins())
        if (accept(plugin.metaData(), QString(), &info))
            m_available.append(info);
    for (const QString& path : std::as_const(m_searchPaths)) {
        const QDir dir(path);
        for (const QFileInfo& file : dir.entryInfoList(QDir::Files)) {
            if (!QLibrary::isLibrary(file.fileName()))
                continue;
            QPluginLoader loader(file.absoluteFilePath());
            if (accept(loader.metaData(), file.absoluteFilePath(), &info))
                m_available.append(info);
        }
    }
}

bool InputRegistry::contains(const QString& id) const
{
    return !info(id).id.isEmpty();
}

InputSourceInfo InputRegistry::info(const QString& id) const
{
    for (const InputSourceInfo& i : m_available)
        if (i.id == id)
            return i;
    return {};
}

InputSource* InputRegistry::create(const QString& id, QObject* parent)
{
    m_error.clear();
    const InputSourceInfo i = info(id);
    if (i.id.isEmpty()) {
        m_error = tr("no input source '%1' is installed").arg(id);
        return nullptr;
    }
    QObject* instance = nullptr;
    if (i.fileName.isEmpty()) {
        for (const QStaticPlugin& plugin : QPluginLoader::staticPlugins()) {
            const QJsonObject md = plugin.metaData();
            if (md.value(QLatin1String("IID")).toString() == QLatin1String(UgInputSourceFactory_iid)
                && md.value(QLatin1String("MetaData")).toObject().value(QLatin1String("id")).toString() == id) {
                instance = plugin.instance();
                break;
            }
        }
    } else {
        QPluginLoader loader(i.fileName);
        instance = loader.instance();
        if (!instance)
            m_error = tr("cannot load input plugin %1: %2").arg(i.fileName, loader.errorString());
    }
    auto* factory = qobject_cast<InputSourceFactory*>(instance);
    if (!factory) {
        if (m_error.isEmpty())
            m_error = tr("input plugin '%1' does not provide a source factory").arg(id);
        return nullptr;
    }
    InputSource* source = factory->createSource(parent);
    if (!source)
        m_error = tr("input plugin '%1' could not create its source").arg(id);
    return source;
}

} // namespace ug::input

#pragma once
// The tablet plugin: registers TabletSource under the metadata of tablet.json.
#include <input/InputSourceFactory.h>

#include <QObject>

namespace ug::input {

class TabletPlugin : public QObject, public InputSourceFactory
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID UgInputSourceFactory_iid FILE "tablet.json")
    Q_INTERFACES(ug::input::InputSourceFactory)

public:
    InputSource* createSource(QObject* parent) override;
};

} // namespace ug::input

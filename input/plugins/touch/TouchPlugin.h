#pragma once
// The touch plugin: registers TouchSource under the metadata of touch.json.
#include <input/InputSourceFactory.h>

#include <QObject>

namespace ug::input {

class TouchPlugin : public QObject, public InputSourceFactory
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID UgInputSourceFactory_iid FILE "touch.json")
    Q_INTERFACES(ug::input::InputSourceFactory)

public:
    InputSource* createSource(QObject* parent) override;
};

} // namespace ug::input

#pragma once
// The mouse plugin: registers MouseSource under the metadata of mouse.json.
#include <input/InputSourceFactory.h>

#include <QObject>

namespace ug::input {

class MousePlugin : public QObject, public InputSourceFactory
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID UgInputSourceFactory_iid FILE "mouse.json")
    Q_INTERFACES(ug::input::InputSourceFactory)

public:
    InputSource* createSource(QObject* parent) override;
};

} // namespace ug::input

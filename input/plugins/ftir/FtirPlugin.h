#pragma once
// The FTIR plugin: registers FtirSource under the metadata of ftir.json.
#include <input/InputSourceFactory.h>

#include <QObject>

namespace ug::input {

class FtirPlugin : public QObject, public InputSourceFactory
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID UgInputSourceFactory_iid FILE "ftir.json")
    Q_INTERFACES(ug::input::InputSourceFactory)

public:
    InputSource* createSource(QObject* parent) override;
};

} // namespace ug::input

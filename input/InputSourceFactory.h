#pragma once
// What an input plugin exports: a factory, declared with Q_PLUGIN_METADATA and a JSON file
// {"id", "kind", "apiVersion", "name"} that InputRegistry reads before instantiating anything.
#include <QtPlugin>

namespace ug::input {

class InputSource;

class InputSourceFactory
{
public:
    static constexpr int kApiVersion = 1;
    virtual ~InputSourceFactory() = default;
    virtual InputSource* createSource(QObject* parent) = 0;
};

} // namespace ug::input

#define UgInputSourceFactory_iid "org.underglass.InputSourceFactory/1"
Q_DECLARE_INTERFACE(ug::input::InputSourceFactory, UgInputSourceFactory_iid)

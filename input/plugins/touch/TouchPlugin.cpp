#include "TouchPlugin.h"

#include "TouchSource.h"

namespace ug::input {

InputSource* TouchPlugin::createSource(QObject* parent)
{
    return new TouchSource(parent);
}

} // namespace ug::input

#include "MousePlugin.h"

#include "MouseSource.h"

namespace ug::input {

InputSource* MousePlugin::createSource(QObject* parent)
{
    return new MouseSource(parent);
}

} // namespace ug::input

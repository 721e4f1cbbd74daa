#include "TabletPlugin.h"

#include "TabletSource.h"

namespace ug::input {

InputSource* TabletPlugin::createSource(QObject* parent)
{
    return new TabletSource(parent);
}

} // namespace ug::input

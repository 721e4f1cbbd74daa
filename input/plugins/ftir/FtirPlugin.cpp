#include "FtirPlugin.h"

#include "FtirSource.h"

namespace ug::input {

InputSource* FtirPlugin::createSource(QObject* parent)
{
    return new FtirSource(parent);
}

} // namespace ug::input

// Registers the statically linked input plugins with Qt (QPluginLoader::staticPlugins()).
// Compiled into every executable that links ug::input_plugins.
#include <QtPlugin>

Q_IMPORT_PLUGIN(MousePlugin)
Q_IMPORT_PLUGIN(TabletPlugin)
Q_IMPORT_PLUGIN(TouchPlugin)
Q_IMPORT_PLUGIN(FtirPlugin)

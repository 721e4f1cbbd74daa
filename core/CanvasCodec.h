#pragma once
// A compact, exact byte form of one canvas or mask grid, for places that carry paint outside
// a project file: a recorded session that starts on a painted frame, or an edit that no
// contact made (undo, a mask stroke loaded from elsewhere). Only planes that exist are
// written, and the whole is zstd-compressed; decoding gives back the same grid bit for bit,
// with the same empty planes.
#include <sim/CanvasState.h>
#include <sim/TiledGrid.h>

#include <QByteArray>
#include <QString>

namespace ug::core {

class CanvasCodec
{
public:
    static QByteArray encode(const sim::TiledGrid& grid);
    static QByteArray encode(const sim::CanvasState& state);
    // False with *error naming what is wrong (size, channel count, damaged data). With
    // `width` and `height` (cells) the data must be of that size, checked before anything
    // is allocated: data from a file cannot ask for more memory than such a canvas needs.
    static bool decode(const QByteArray& bytes, sim::TiledGrid& out, QString* error, int width = 0, int height = 0);
    static bool decode(const QByteArray& bytes, sim::CanvasState& out, QString* error, int width = 0, int height = 0);
};

} // namespace ug::core

#pragma once
// The one JSON form of a Contact, shared by session files and `underglass-cli track`, so a
// tracked video, a recording and a replay all speak the same lines. Parsing is strict: it
// names the first problem and never returns a half-filled contact. The limits a contact must
// meet live here once, so the writer refuses exactly what the reader would.
#include "Contact.h"

#include <QJsonObject>

namespace ug::input {

struct SessionHeader;

class ContactJson
{
public:
    // Footprint cells finer or coarser than this are absurd (a source's cell setting too).
    static constexpr double kMinFootprintCellMm = 0.001;
    static constexpr double kMaxFootprintCellMm = 100.0;

    // {"event":"contact","t":...,...}: every field that differs from its default is written;
    // doubles are written shortest-round-trip by QJsonDocument, so reading gives the same bits.
    static QJsonObject toJson(const Contact& contact);
    // False with a translated problem (no file or line: the caller adds them). Checks the
    // types and checkValues(), not the canvas (the caller's checkPlacement()).
    static bool fromJson(const QJsonObject& object, Contact* contact, QString* problem);
    // The limits that need no canvas: finite, a sane speed, pressure, tilt and footprint size.
    static bool checkValues(const Contact& contact, QString* problem);
    // The position and the footprint lie within header.marginMm() of the canvas, and the
    // footprint near the position.
    static bool checkPlacement(const Contact& contact, const SessionHeader& header, QString* problem);
    // Both: what a session on `header`'s canvas accepts, read or written.
    static bool check(const Contact& contact, const SessionHeader& header, QString* problem);
    // True when every double of the contact is finite (JSON cannot carry NaN or infinity).
    static bool isFinite(const Contact& contact);
};

} // namespace ug::input

#pragma once
// The one JSON form of a Contact, shared by session files and `underglass-cli track`, so a
// tracked video, a recording and a replay all speak the same lines. Parsing is strict: it
// names the first problem and never returns a half-filled contact.
#include "Contact.h"

#include <QJsonObject>

namespace ug::input {

class ContactJson
{
public:
    // {"event":"contact","t":...,...}: every field that differs from its default is written;
    // doubles are written shortest-round-trip by QJsonDocument, so reading gives the same bits.
    static QJsonObject toJson(const Contact& contact);
    // False with a translated problem (no file or line: the caller adds them).
    static bool fromJson(const QJsonObject& object, Contact* contact, QString* problem);
    // True when every double of the contact is finite (JSON cannot carry NaN or infinity).
    static bool isFinite(const Contact& contact);
};

} // namespace ug::input

#pragma once
// A tool or document command (tool, medium, pigment, new frame, layer, undo, ...) as it is
// recorded in a session. input does not know the document: it carries the command's name
// and JSON arguments untouched, and the application's SessionSink gives them meaning.
#include <QJsonObject>
#include <QString>

namespace ug::input {

struct SessionCommand
{
    qint64 timeUs = 0;
    QString type;     // e.g. "tool.select", "frame.new", "undo"
    QJsonObject args; // command-specific, may be empty

    bool operator==(const SessionCommand& o) const = default;
};

} // namespace ug::input

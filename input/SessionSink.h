#pragma once
// Where contacts and commands go, live or replayed. The application implements it once
// (the canvas controller); InputRouter feeds it from live sources, SessionPlayer from a file,
// so a replay runs through exactly the code the artist's hands ran through.
#include "Contact.h"
#include "SessionCommand.h"

namespace ug::input {

class SessionSink
{
public:
    virtual ~SessionSink() = default;
    virtual void onContact(const Contact& contact) = 0;
    virtual void onCommand(const SessionCommand& command) = 0;
};

} // namespace ug::input

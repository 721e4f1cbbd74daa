#pragma once
// One line of a session after the header: a contact or a command, in file order.
#include "Contact.h"
#include "SessionCommand.h"

namespace ug::input {

struct SessionEvent
{
    enum class Kind : quint8 { Contact, Command };
    Kind kind = Kind::Contact;
    Contact contact; // valid when kind == Contact
    SessionCommand command; // valid when kind == Command

    qint64 timeUs() const { return kind == Kind::Contact ? contact.timeUs : command.timeUs; }
};

} // namespace ug::input

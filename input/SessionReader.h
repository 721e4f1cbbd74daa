#pragma once
// Reads a .ugsession file as a stream (next()) or whole (readAll()), validating every line:
// a truncated line, an unknown event, a newer version, absurd values, time going backwards or
// a contact that moves before it went down are refused with "FILE:LINE: problem". A file cut
// short inside its last line (a crash while writing) is refused too, naming the last complete
// line, and so is one that ends with a contact still down (a replay would drop its stroke).
#include "SessionEvent.h"
#include "SessionHeader.h"

#include <QCoreApplication>
#include <QList>
#include <memory>

class QIODevice;

namespace ug::input {

class SessionReader
{
    Q_DECLARE_TR_FUNCTIONS(ug::input::SessionReader)

public:
    SessionReader();
    ~SessionReader();
    SessionReader(const SessionReader&) = delete;
    SessionReader& operator=(const SessionReader&) = delete;

    // Opens the file and reads the header. False with errorString() on any problem.
    bool open(const QString& path);
    // Reads from a device the caller owns (a buffer holding a frame's recorded input);
    // `name` stands for the file in messages.
    bool open(QIODevice* device, const QString& name);
    const SessionHeader& header() const;

    // The next event; false at the end of the file (hasError() false) or on a problem; the
    // end with a contact still down is a problem.
    bool next(SessionEvent* event);
    bool hasError() const;
    QString errorString() const;
    int lineNumber() const;

    static bool readAll(const QString& path, SessionHeader* header, QList<SessionEvent>* events, QString* error);
    // A frame's recorded input may be stored while a stroke is still in progress (a save or
    // an autosave mid-stroke): that stroke is not in the document yet, and a replay leaves it
    // out too. Such input is read with OpenAtEnd::Allow; a session file must end with every
    // contact up.
    enum class OpenAtEnd { Refuse, Allow };
    void setOpenAtEnd(OpenAtEnd open); // kept by open()
    static bool readAll(const QByteArray& data, const QString& name, SessionHeader* header,
                        QList<SessionEvent>* events, QString* error, OpenAtEnd open = OpenAtEnd::Refuse);

private:
    bool fail(const QString& problem);
    bool readHeader();

    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace ug::input

#pragma once
// Reads a .ugsession file as a stream (next()) or whole (readAll()), validating every line:
// a truncated line, an unknown event, a newer version, absurd values, time going backwards or
// a contact that moves before it went down are refused with "FILE:LINE: problem".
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

    // The next event; false at the end of the file (hasError() false) or on a problem.
    bool next(SessionEvent* event);
    bool hasError() const;
    QString errorString() const;
    int lineNumber() const;

    static bool readAll(const QString& path, SessionHeader* header, QList<SessionEvent>* events, QString* error);
    static bool readAll(const QByteArray& data, const QString& name, SessionHeader* header, QList<SessionEvent>* events,
                        QString* error);

private:
    bool fail(const QString& problem);
    bool readHeader();

    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace ug::input

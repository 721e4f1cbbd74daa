#pragma once
// Records a session: the header, then one JSON line per contact or command, in time order.
// It refuses what the reader would refuse (ContactJson::check(): non-finite or absurd values,
// a position or footprint far off the canvas; time going backwards, a contact moving before
// it went down), so what it wrote replays once every contact still down has its up; each line
// is flushed, so a crash loses at most the last one.
#include "SessionHeader.h"

#include <QCoreApplication>
#include <QList>
#include <memory>

class QIODevice;

namespace ug::input {

struct Contact;
struct SessionCommand;

class SessionWriter
{
    Q_DECLARE_TR_FUNCTIONS(ug::input::SessionWriter)

public:
    SessionWriter();
    ~SessionWriter();
    SessionWriter(const SessionWriter&) = delete;
    SessionWriter& operator=(const SessionWriter&) = delete;

    // Creates (truncates) the file and writes the header line.
    bool open(const QString& path, const SessionHeader& header);
    // Writes to a device the caller owns and keeps open (a buffer, stdout).
    bool open(QIODevice* device, const SessionHeader& header);
    bool isOpen() const;
    void close();

    // False, writing nothing, for a contact the reader would refuse (errorString() says why).
    bool writeContact(const Contact& contact);
    bool writeCommand(const SessionCommand& command);

    // The last contact written of each one still down, by source and id.
    QList<Contact> downContacts() const;
    qint64 eventCount() const;
    QString errorString() const;

private:
    bool writeLine(const QByteArray& json, qint64 timeUs);

    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace ug::input

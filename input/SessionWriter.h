#pragma once
// Records a session: the header, then one JSON line per contact or command, in time order.
// It refuses what the reader would refuse (non-finite values, time going backwards), so a
// file it wrote always replays; each line is flushed, so a crash loses at most the last one.
#include "SessionHeader.h"

#include <QCoreApplication>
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

    bool writeContact(const Contact& contact);
    bool writeCommand(const SessionCommand& command);

    qint64 eventCount() const;
    QString errorString() const;

private:
    bool writeLine(const QByteArray& json, qint64 timeUs);

    struct Private;
    std::unique_ptr<Private> d;
};

} // namespace ug::input

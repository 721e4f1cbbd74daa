#include "SessionWriter.h"

#include "Contact.h"
#include "ContactJson.h"
#include "SessionCommand.h"

#include <QFile>
#include <QJsonDocument>

#include <map>

namespace ug::input {

struct SessionWriter::Private
{
    std::unique_ptr<QFile> file;
    QIODevice* device = nullptr;
    SessionHeader header;
    std::map<quint64, Contact> down; // by Contact::key()
    qint64 lastTimeUs = 0;
    qint64 events = 0;
    QString error;
};

SessionWriter::SessionWriter()
    : d(std::make_unique<Private>())
{
}

SessionWriter::~SessionWriter()
{
    close();
}

bool SessionWriter::open(const QString& path, const SessionHeader& header)
{
    close();
    auto file = std::make_unique<QFile>(path);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        d->error = tr("%1: cannot write: %2").arg(path, file->errorString());
        return false;
    }
    d->file = std::move(file);
    return open(d->file.get(), header);
}

bool SessionWriter::open(QIODevice* device, const SessionHeader& header)
{
    d->device = device;
    d->header = header;
    d->down.clear();
    d->lastTimeUs = 0;
    d->events = 0;
    d->error.clear();
    QString problem;
    SessionHeader check;
    if (!SessionHeader::fromJson(header.toJson(), &check, &problem)) {
        d->error = tr("session header: %1").arg(problem);
        d->device = nullptr;
        d->file.reset();
        return false;
    }
    QByteArray line = QJsonDocument(header.toJson()).toJson(QJsonDocument::Compact);
    line += '\n';
    auto* file = qobject_cast<QFileDevice*>(device);
    if (device->write(line) != line.size() || (file && !file->flush())) {
        d->error = tr("cannot write the session header: %1").arg(device->errorString());
        d->device = nullptr;
        return false;
    }
    return true;
}

bool SessionWriter::isOpen() const
{
    return d->device != nullptr;
}

void SessionWriter::close()
{
    if (d->file)
        d->file->close();
    d->file.reset();
    d->device = nullptr;
}

bool SessionWriter::writeContact(const Contact& contact)
{
    QString problem;
    const bool isDown = d->down.count(contact.key()) > 0;
    bool ok = ContactJson::check(contact, d->header, &problem);
    if (ok && contact.phase == ContactPhase::Down && isDown) {
        problem = tr("contact %1 goes down twice").arg(contact.id);
        ok = false;
    } else if (ok && contact.phase != ContactPhase::Down && !isDown) {
        problem = tr("contact %1 %2 before it went down").arg(contact.id).arg(phaseName(contact.phase));
        ok = false;
    }
    if (!ok) {
        d->error = tr("contact %1 at %2 us: %3").arg(contact.id).arg(contact.timeUs).arg(problem);
        return false;
    }
    if (!writeLine(QJsonDocument(ContactJson::toJson(contact)).toJson(QJsonDocument::Compact),
                   contact.timeUs))
        return false;
    if (contact.phase == ContactPhase::Up)
        d->down.erase(contact.key());
    else
        d->down[contact.key()] = contact;
    return true;
}

QList<Contact> SessionWriter::downContacts() const
{
    QList<Contact> out;
    for (const auto& [key, c] : d->down)
        out.append(c);
    return out;
}

bool SessionWriter::writeCommand(const SessionCommand& command)
{
    if (command.type.isEmpty()) {
        d->error = tr("a command needs a type");
        return false;
    }
    QJsonObject o;
    o.insert(QStringLiteral("event"), QStringLiteral("command"));
    o.insert(QStringLiteral("t"), command.timeUs);
    o.insert(QStringLiteral("type"), command.type);
    o.insert(QStringLiteral("args"), command.args);
    return writeLine(QJsonDocument(o).toJson(QJsonDocument::Compact), command.timeUs);
}

bool SessionWriter::writeLine(const QByteArray& json, qint64 timeUs)
{
    if (!d->device) {
        d->error = tr("the session is not open");
        return false;
    }
    if (timeUs < d->lastTimeUs || timeUs < 0) {
        d->error = tr("timestamp %1 us is earlier than the previous event (%2 us)").arg(timeUs).arg(d->lastTimeUs);
        return false;
    }
    QByteArray line = json;
    line += '\n';
    if (d->device->write(line) != line.size()) {
        d->error = tr("cannot write the session: %1").arg(d->device->errorString());
        return false;
    }
    // A file is flushed line by line, whoever opened it: a crash loses at most this line, and
    // a full disk is found here, not at close.
    if (auto* file = qobject_cast<QFileDevice*>(d->device); file && !file->flush()) {
        d->error = tr("cannot write the session: %1").arg(file->errorString());
        return false;
    }
    d->lastTimeUs = timeUs;
    ++d->events;
    return true;
}

qint64 SessionWriter::eventCount() const
{
    return d->events;
}

QString SessionWriter::errorString() const
{
    return d->error;
}

} // namespace ug::input

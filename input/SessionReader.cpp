#include "SessionReader.h"

#include "ContactJson.h"

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QJsonDocument>
#include <QJsonParseError>

namespace ug::input {

namespace {
constexpr qint64 kMaxLineBytes = 4 * 1024 * 1024;
}

struct SessionReader::Private
{
    QFile file;
    QIODevice* dev = nullptr; // &file, or a device the caller owns
    QString name;
    SessionHeader header;
    int line = 0;
    qint64 lastTimeUs = 0;
    QHash<quint64, int> down; // contacts down, with the line of their last event
    SessionReader::OpenAtEnd openAtEnd = SessionReader::OpenAtEnd::Refuse;
    QString error;
    bool failed = false;
};

SessionReader::SessionReader()
    : d(std::make_unique<Private>())
{
}

SessionReader::~SessionReader() = default;

bool SessionReader::fail(const QString& problem)
{
    d->failed = true;
    d->error = QStringLiteral("%1:%2: %3").arg(d->name).arg(d->line).arg(problem);
    return false;
}

bool SessionReader::open(const QString& path)
{
    {
        const OpenAtEnd keep = d ? d->openAtEnd : OpenAtEnd::Refuse; // a setting, not state
        d = std::make_unique<Private>();
        d->openAtEnd = keep;
    }
    d->name = path;
    d->file.setFileName(path);
    if (!d->file.open(QIODevice::ReadOnly)) {
        d->failed = true;
        d->error = tr("%1: cannot read: %2").arg(path, d->file.errorString());
        return false;
    }
    d->dev = &d->file;
    return readHeader();
}

bool SessionReader::open(QIODevice* device, const QString& name)
{
    {
        const OpenAtEnd keep = d ? d->openAtEnd : OpenAtEnd::Refuse; // a setting, not state
        d = std::make_unique<Private>();
        d->openAtEnd = keep;
    }
    d->name = name;
    d->dev = device;
    if (!device->isOpen() && !device->open(QIODevice::ReadOnly)) {
        d->failed = true;
        d->error = tr("%1: cannot read: %2").arg(name, device->errorString());
        return false;
    }
    return readHeader();
}

bool SessionReader::readHeader()
{
    ++d->line;
    const QByteArray line = d->dev->readLine(kMaxLineBytes);
    if (line.isEmpty())
        return fail(tr("empty file (no session header)"));
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(line, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return fail(tr("the session header is not a JSON object"));
    QString problem;
    if (!SessionHeader::fromJson(doc.object(), &d->header, &problem))
        return fail(problem);
    return true;
}

const SessionHeader& SessionReader::header() const
{
    return d->header;
}

bool SessionReader::next(SessionEvent* event)
{
    if (d->failed || !d->dev || !d->dev->isOpen())
        return false;
    if (d->dev->atEnd()) {
        if (d->down.isEmpty() || d->openAtEnd == OpenAtEnd::Allow)
            return false;
        // A stroke without its up: a replay would drop it, so the file is refused.
        auto first = d->down.cbegin();
        for (auto it = d->down.cbegin(); it != d->down.cend(); ++it)
            if (it.value() < first.value())
                first = it;
        d->failed = true;
        d->error = tr("%1: contact %2 is still down at the end of the file (its last event is line %3)")
                       .arg(d->name)
                       .arg(quint32(first.key()))
                       .arg(first.value());
        return false;
    }
    ++d->line;
    const QByteArray line = d->dev->readLine(kMaxLineBytes);
    const bool endsLine = line.endsWith('\n');
    if (!endsLine && !d->dev->atEnd())
        return fail(tr("line longer than %1 bytes").arg(kMaxLineBytes));
    if (line.trimmed().isEmpty())
        return fail(tr("empty line"));

    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(line, &error);
    if (error.error != QJsonParseError::NoError) {
        if (!endsLine)
            return fail(tr("the file is cut short: it ends inside this line (the last complete line is %1)")
                            .arg(d->line - 1));
        return fail(tr("malformed JSON at column %1: %2").arg(error.offset + 1).arg(error.errorString()));
    }
    if (!doc.isObject())
        return fail(tr("an event must be a JSON object"));
    const QJsonObject o = doc.object();
    const QString kind = o.value(QLatin1String("event")).toString();

    SessionEvent e;
    QString problem;
    if (kind == QLatin1String("contact")) {
        e.kind = SessionEvent::Kind::Contact;
        if (!ContactJson::fromJson(o, &e.contact, &problem))
            return fail(problem);
        const Contact& c = e.contact;
        if (!ContactJson::checkPlacement(c, d->header, &problem))
            return fail(problem);
        const bool isDown = d->down.contains(c.key());
        if (c.phase == ContactPhase::Down) {
            if (isDown)
                return fail(tr("contact %1 goes down twice").arg(c.id));
            d->down.insert(c.key(), d->line);
        } else if (!isDown) {
            return fail(tr("contact %1 %2 before it went down").arg(c.id).arg(phaseName(c.phase)));
        } else if (c.phase == ContactPhase::Up) {
            d->down.remove(c.key());
        } else {
            d->down.insert(c.key(), d->line);
        }
    } else if (kind == QLatin1String("command")) {
        e.kind = SessionEvent::Kind::Command;
        const QJsonValue t = o.value(QLatin1String("t"));
        const qint64 time = t.toInteger(-1);
        if (!t.isDouble() || time < 0 || double(time) != t.toDouble())
            return fail(tr("command without a valid time 't'"));
        const QJsonValue type = o.value(QLatin1String("type"));
        if (!type.isString() || type.toString().isEmpty())
            return fail(tr("command without a 'type'"));
        const QJsonValue args = o.value(QLatin1String("args"));
        if (!args.isUndefined() && !args.isObject())
            return fail(tr("command '%1': 'args' is not an object").arg(type.toString()));
        e.command.timeUs = time;
        e.command.type = type.toString();
        e.command.args = args.toObject();
    } else if (kind.isEmpty()) {
        return fail(tr("event without an 'event' type"));
    } else {
        return fail(tr("unknown event type '%1'").arg(kind));
    }

    if (e.timeUs() < d->lastTimeUs)
        return fail(tr("timestamp %1 us is earlier than the previous event (%2 us)")
                        .arg(e.timeUs())
                        .arg(d->lastTimeUs));
    d->lastTimeUs = e.timeUs();
    *event = e;
    return true;
}

bool SessionReader::hasError() const
{
    return d->failed;
}

QString SessionReader::errorString() const
{
    return d->error;
}

int SessionReader::lineNumber() const
{
    return d->line;
}

namespace {
// Reads every event of an opened reader.
bool drain(SessionReader& reader, SessionHeader* header, QList<SessionEvent>* events, QString* error)
{
    QList<SessionEvent> all;
    SessionEvent e;
    while (reader.next(&e))
        all.append(e);
    if (reader.hasError()) {
        *error = reader.errorString();
        return false;
    }
    if (header)
        *header = reader.header();
    *events = std::move(all);
    return true;
}
} // namespace

bool SessionReader::readAll(const QString& path, SessionHeader* header, QList<SessionEvent>* events, QString* error)
{
    SessionReader reader;
    if (!reader.open(path)) {
        *error = reader.errorString();
        return false;
    }
    return drain(reader, header, events, error);
}

void SessionReader::setOpenAtEnd(OpenAtEnd open)
{
    d->openAtEnd = open;
}

bool SessionReader::readAll(const QByteArray& data, const QString& name, SessionHeader* header,
                            QList<SessionEvent>* events, QString* error, OpenAtEnd open)
{
    QBuffer buffer;
    buffer.setData(data);
    buffer.open(QIODevice::ReadOnly);
    SessionReader reader;
    reader.setOpenAtEnd(open);
    if (!reader.open(&buffer, name)) {
        *error = reader.errorString();
        return false;
    }
    return drain(reader, header, events, error);
}

} // namespace ug::input

// Sessions: what is recorded replays bit for bit through the same sink live input reached;
// the format round-trips every double exactly; broken files in tests/data/bad/sessions are
// refused with FILE:LINE: problem, each exactly as its .expected file says; real-time replay
// follows an injected clock.
#include <input/ContactJson.h>
#include <input/InputRouter.h>
#include <input/InputSource.h>
#include <input/SessionClock.h>
#include <input/SessionPlayer.h>
#include <input/SessionReader.h>
#include <input/SessionSink.h>
#include <input/SessionWriter.h>
#include <tablet/TabletSource.h>
#include <touch/TouchSource.h>

#include <QBuffer>
#include <QDir>
#include <QPointingDevice>
#include <QTabletEvent>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>

using namespace ug::input;

namespace {
class FakeClock final : public SessionClock
{
public:
    qint64 nowUs() const override { return m_now; }
    void set(qint64 us) { m_now = us; }
    void advance(qint64 us) { m_now += us; }

private:
    qint64 m_now = 0;
};

class RecordingSink final : public SessionSink
{
public:
    void onContact(const Contact& c) override { contacts.append(c); }
    void onCommand(const SessionCommand& c) override { commands.append(c); }
    QList<Contact> contacts;
    QList<SessionCommand> commands;
};

SessionHeader header()
{
    SessionHeader h;
    h.canvasWidthMm = 400.0;
    h.canvasHeightMm = 300.0;
    h.canvasWidthCells = 800;
    h.canvasHeightCells = 600;
    h.application = QStringLiteral("Underglass test");
    h.settings = QJsonObject{{QStringLiteral("tool"), QStringLiteral("finger")}};
    return h;
}

Contact tricky(quint32 id, ContactPhase phase, qint64 t)
{
    Contact c;
    c.id = id;
    c.source = 3;
    c.phase = phase;
    c.timeUs = t;
    c.positionMm = QPointF(1.0 / 3.0 + id, std::nextafter(200.0, 300.0));
    c.velocityMmPerS = QPointF(-1e-300, 12345.678901234567);
    c.angularVelocity = std::numbers::pi;
    c.pressure = 0.1 + 0.2;
    c.tiltXDeg = -89.99999999999999;
    c.tiltYDeg = 1e-17;
    c.rotationDeg = 359.99999999999994;
    c.tool = ToolHint::Tissue;
    c.capabilities = Contact::HasPressure | Contact::HasFootprint | Contact::HasAngularVelocity;
    c.footprint = Footprint::ellipse(c.positionMm, 7.3, 3.1, 17.0, 0.37);
    return c;
}

// A source whose contacts a test sends by hand; `still` says whether it reports while still.
class HandSource final : public InputSource
{
public:
    explicit HandSource(bool still) : m_still(still) {}
    QString id() const override { return QStringLiteral("hand"); }
    bool reportsWhileStill() const override { return m_still; }
    void send(const Contact& c) { Q_EMIT contactReady(c); }

private:
    bool m_still;
};

// One contact of `count` samples (down, then moves) `spacingUs` apart from `startUs`.
QList<SessionEvent> strokeEvents(int count, qint64 spacingUs, qint64 startUs = 0)
{
    QList<SessionEvent> events;
    for (int i = 0; i < count; ++i) {
        SessionEvent e;
        e.contact = tricky(1, i == 0 ? ContactPhase::Down : ContactPhase::Move, startUs + i * spacingUs);
        events.append(e);
    }
    return events;
}
} // namespace

class TestInputSession : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private Q_SLOTS:
    void roundTripIsExact()
    {
        const QString path = m_dir.filePath(QStringLiteral("trip.ugsession"));
        SessionWriter writer;
        QVERIFY2(writer.open(path, header()), qPrintable(writer.errorString()));
        QList<Contact> written;
        written << tricky(1, ContactPhase::Down, 0) << tricky(1, ContactPhase::Move, 16667)
                << tricky(2, ContactPhase::Down, 16667) << tricky(1, ContactPhase::Up, (qint64(1) << 52) + 1)
                << tricky(2, ContactPhase::Up, (qint64(1) << 52) + 1);
        SessionCommand cmd;
        cmd.timeUs = 16667;
        cmd.type = QStringLiteral("pigment.select");
        cmd.args = QJsonObject{{QStringLiteral("pigment"), QStringLiteral("quinacridone rose")},
                               {QStringLiteral("load"), 0.7}};
        for (int i = 0; i < 3; ++i)
            QVERIFY(writer.writeContact(written[i]));
        QVERIFY(writer.writeCommand(cmd));
        QVERIFY(writer.writeContact(written[3]));
        QVERIFY(writer.writeContact(written[4]));
        QCOMPARE(writer.eventCount(), qint64(6));
        writer.close();

        SessionHeader h;
        QList<SessionEvent> events;
        QString error;
        QVERIFY2(SessionReader::readAll(path, &h, &events, &error), qPrintable(error));
        QCOMPARE(h.canvasWidthMm, 400.0);
        QCOMPARE(h.canvasHeightCells, 600);
        QCOMPARE(h.settings, header().settings);
        QCOMPARE(events.size(), 6);
        QCOMPARE(events[3].kind, SessionEvent::Kind::Command);
        QCOMPARE(events[3].command, cmd);
        int k = 0;
        for (const SessionEvent& e : events) {
            if (e.kind != SessionEvent::Kind::Contact)
                continue;
            QVERIFY2(e.contact.isIdenticalTo(written[k]), qPrintable(QString::number(k)));
            ++k;
        }
    }

    void writerRefusesWhatReaderWould()
    {
        QBuffer buffer;
        QVERIFY(buffer.open(QIODevice::WriteOnly));
        SessionWriter writer;
        QVERIFY(writer.open(&buffer, header()));
        Contact c = tricky(1, ContactPhase::Down, 100);
        c.pressure = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!writer.writeContact(c));
        QCOMPARE(writer.errorString(),
                 QStringLiteral("contact 1 at 100 us: field 'pressure' is not a finite number"));
        QVERIFY(writer.writeContact(tricky(1, ContactPhase::Down, 100)));
        QVERIFY(!writer.writeContact(tricky(1, ContactPhase::Move, 99)));
        QCOMPARE(writer.errorString(), QStringLiteral("timestamp 99 us is earlier than the previous event (100 us)"));
        SessionHeader bad = header();
        bad.canvasWidthCells = 0;
        SessionWriter second;
        QVERIFY(!second.open(&buffer, bad));
    }

    // The writer applies the reader's own checks (ContactJson::check()): a contact it refuses
    // writes nothing, and the same contact written by hand is what the reader refuses.
    void writerAppliesTheReaderLimits_data()
    {
        QTest::addColumn<Contact>("contact");
        QTest::addColumn<QString>("expected");
        Contact far = tricky(1, ContactPhase::Move, 200);
        far.positionMm = QPointF(5000, 10);
        far.footprint = {};
        QTest::newRow("position far outside")
            << far << QStringLiteral("position (5000, 10) mm is far outside the 400 x 300 mm canvas");
        Contact fast = tricky(1, ContactPhase::Move, 200);
        fast.velocityMmPerS = QPointF(2e5, 0);
        QTest::newRow("absurd velocity") << fast << QStringLiteral("velocity (200000, 0) mm/s is absurd");
        Contact spin = tricky(1, ContactPhase::Move, 200);
        spin.angularVelocity = -2e4;
        QTest::newRow("absurd spin") << spin << QStringLiteral("angular velocity -20000 rad/s is absurd");
        Contact tilt = tricky(1, ContactPhase::Move, 200);
        tilt.tiltYDeg = 91;
        QTest::newRow("tilt") << tilt << QStringLiteral("tilt (-90, 91) is outside -90..90 degrees");
        Contact fp = tricky(1, ContactPhase::Move, 200);
        fp.footprint.setOriginMm(QPointF(5000, 10));
        QTest::newRow("footprint far outside")
            << fp
            << QStringLiteral(
                   "footprint at (5000, 10) mm, %1 x %2 mm, is far outside the 400 x 300 mm canvas")
                   .arg(QString::number(fp.footprint.width() * fp.footprint.cellMm(), 'g',
                                        QLocale::FloatingPointShortest),
                        QString::number(fp.footprint.height() * fp.footprint.cellMm(), 'g',
                                        QLocale::FloatingPointShortest));
        Contact away = tricky(1, ContactPhase::Move, 200);
        away.footprint = Footprint::ellipse(QPointF(350, 50), 2.0, 2.0, 0.0, 0.5);
        QTest::newRow("footprint not near")
            << away
            << QStringLiteral("footprint at (%1, %2) mm, %3 x %4 mm, is not near the contact at (%5, %6) mm")
                   .arg(QString::number(away.footprint.originMm().x(), 'g', QLocale::FloatingPointShortest),
                        QString::number(away.footprint.originMm().y(), 'g', QLocale::FloatingPointShortest),
                        QString::number(away.footprint.width() * 0.5, 'g', QLocale::FloatingPointShortest),
                        QString::number(away.footprint.height() * 0.5, 'g', QLocale::FloatingPointShortest),
                        QString::number(away.positionMm.x(), 'g', QLocale::FloatingPointShortest),
                        QString::number(away.positionMm.y(), 'g', QLocale::FloatingPointShortest));
        Contact cell = tricky(1, ContactPhase::Move, 200);
        cell.footprint = Footprint(cell.positionMm, 1e-300, 2, 2);
        QTest::newRow("footprint cell") << cell << QStringLiteral("footprint: cell size 1e-300 mm is absurd");
        QTest::newRow("down twice") << tricky(1, ContactPhase::Down, 200)
                                    << QStringLiteral("contact 1 goes down twice");
        QTest::newRow("move before down")
            << tricky(2, ContactPhase::Move, 200) << QStringLiteral("contact 2 move before it went down");
    }

    void writerAppliesTheReaderLimits()
    {
        QFETCH(Contact, contact);
        QFETCH(QString, expected);
        QBuffer buffer;
        QVERIFY(buffer.open(QIODevice::ReadWrite));
        SessionWriter writer;
        QVERIFY(writer.open(&buffer, header()));
        QVERIFY(writer.writeContact(tricky(1, ContactPhase::Down, 100)));
        const QByteArray good = buffer.data();
        QVERIFY(!writer.writeContact(contact));
        QCOMPARE(writer.errorString(),
                 QStringLiteral("contact %1 at 200 us: %2").arg(contact.id).arg(expected));
        QCOMPARE(buffer.data(), good); // nothing half written
        QCOMPARE(writer.downContacts().size(), 1);

        // Written anyway, the reader refuses that line with the same problem.
        QByteArray bad =
            good + QJsonDocument(ContactJson::toJson(contact)).toJson(QJsonDocument::Compact) + '\n';
        QList<SessionEvent> events;
        QString error;
        QVERIFY(!SessionReader::readAll(bad, QStringLiteral("bad"), nullptr, &events, &error));
        QCOMPARE(error, QStringLiteral("bad:3: ") + expected);

        // The good part, with the stroke ended, replays.
        Contact up = writer.downContacts().first();
        up.phase = ContactPhase::Up;
        up.timeUs = 300;
        QVERIFY(writer.writeContact(up));
        QVERIFY(writer.downContacts().isEmpty());
        QVERIFY2(SessionReader::readAll(buffer.data(), QStringLiteral("good"), nullptr, &events, &error),
                 qPrintable(error));
        QCOMPARE(events.size(), 2);
    }

    // A session that ends with a contact down loses that stroke on replay: refused, naming the
    // contact and its last line, whether read whole or streamed.
    void openContactAtTheEndIsRefused()
    {
        QBuffer buffer;
        QVERIFY(buffer.open(QIODevice::ReadWrite));
        SessionWriter writer;
        QVERIFY(writer.open(&buffer, header()));
        QVERIFY(writer.writeContact(tricky(7, ContactPhase::Down, 100)));
        QVERIFY(writer.writeContact(tricky(7, ContactPhase::Move, 200)));
        QList<SessionEvent> events;
        QString error;
        QVERIFY(!SessionReader::readAll(buffer.data(), QStringLiteral("open"), nullptr, &events, &error));
        QCOMPARE(error,
                 QStringLiteral(
                     "open: contact 7 is still down at the end of the file (its last event is line 3)"));
        SessionReader reader;
        buffer.seek(0);
        QVERIFY(reader.open(&buffer, QStringLiteral("open")));
        SessionEvent e;
        QVERIFY(reader.next(&e));
        QVERIFY(reader.next(&e));
        QVERIFY(!reader.next(&e));
        QVERIFY(reader.hasError());
        QCOMPARE(reader.errorString(), error);
        // A frame's recorded input stored mid-stroke (a save while painting) reads whole: the
        // stroke is not in the document yet, and its replay leaves it out too.
        events.clear();
        QVERIFY2(SessionReader::readAll(buffer.data(), QStringLiteral("open"), nullptr, &events, &error,
                                        SessionReader::OpenAtEnd::Allow),
                 qPrintable(error));
        QCOMPARE(events.size(), 2);
    }

    void malformedSessionsAreRefused_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        const QDir dir(QStringLiteral(UG_TEST_DATA "/bad/sessions"));
        const QStringList files = dir.entryList({QStringLiteral("*.ugsession")}, QDir::Files, QDir::Name);
        QVERIFY(files.size() >= 12);
        for (const QString& f : files) {
            QFile expected(dir.filePath(QFileInfo(f).completeBaseName() + QStringLiteral(".expected")));
            QVERIFY2(expected.open(QIODevice::ReadOnly), qPrintable(f + QStringLiteral(" has no .expected")));
            QTest::newRow(qPrintable(f)) << dir.filePath(f) << QString::fromUtf8(expected.readAll()).trimmed();
        }
    }

    void malformedSessionsAreRefused()
    {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        QList<SessionEvent> events;
        QString error;
        QVERIFY(!SessionReader::readAll(file, nullptr, &events, &error));
        // Messages name the file as it was given; the table names it relative to its folder.
        const QString prefix = QFileInfo(file).absolutePath() + QLatin1Char('/');
        QVERIFY2(error.startsWith(prefix), qPrintable(error));
        QCOMPARE(error.mid(prefix.size()), expected);
    }

    void streamingStopsAtTheBadLine()
    {
        SessionReader reader;
        QVERIFY(reader.open(QStringLiteral(UG_TEST_DATA "/bad/sessions/negative-pressure.ugsession")));
        SessionEvent e;
        QVERIFY(reader.next(&e)); // line 2 is fine
        QCOMPARE(e.contact.phase, ContactPhase::Down);
        QVERIFY(!reader.next(&e));
        QVERIFY(reader.hasError());
        QCOMPARE(reader.lineNumber(), 3);
        QVERIFY(!reader.next(&e));
    }

    void realTimeReplayFollowsTheClock()
    {
        QList<SessionEvent> events = strokeEvents(4, 10000, 1000000);
        SessionEvent cmd;
        cmd.kind = SessionEvent::Kind::Command;
        cmd.command.timeUs = 1015000;
        cmd.command.type = QStringLiteral("frame.new");
        events.append(cmd); // out of order on purpose: the player sorts by time
        FakeClock clock;
        clock.set(500);
        RecordingSink sink;
        SessionPlayer player;
        player.setAutoPoll(false);
        player.setClock(&clock);
        player.setSink(&sink);
        player.setEvents(events);
        QSignalSpy finished(&player, &SessionPlayer::finished);
        player.start(); // the first event is due now
        QCOMPARE(sink.contacts.size(), 1);
        clock.advance(9999);
        QCOMPARE(player.poll(), 0);
        clock.advance(1);
        QCOMPARE(player.poll(), 1);
        clock.advance(5000);
        QCOMPARE(player.poll(), 1);
        QCOMPARE(sink.commands.size(), 1);
        QCOMPARE(player.nextDueUs(), qint64(500 + 20000));
        clock.advance(100000);
        QCOMPARE(player.poll(), 2);
        QVERIFY(player.atEnd());
        QCOMPARE(finished.size(), 1);

        // Twice the speed: the same events, half the clock time.
        RecordingSink fast;
        SessionPlayer twice;
        twice.setAutoPoll(false);
        twice.setClock(&clock);
        twice.setSink(&fast);
        twice.setSpeed(2.0);
        twice.setEvents(events);
        twice.start();
        clock.advance(15000);
        QCOMPARE(twice.poll(), 4);
        QCOMPARE(fast.contacts.size() + fast.commands.size(), 5); // 0, 5, 7.5, 10, 15 ms at 2x
    }

    // A speed change mid-replay goes on from where the replay is: the time already played is
    // not rescaled (no burst of events when it gets faster).
    void speedChangeGoesOnFromNow()
    {
        const QList<SessionEvent> events = strokeEvents(11, 10000);
        FakeClock clock;
        RecordingSink sink;
        SessionPlayer player;
        player.setAutoPoll(false);
        player.setClock(&clock);
        player.setSink(&sink);
        player.setEvents(events);
        player.start();
        clock.advance(50000);
        QCOMPARE(player.poll(), 5);
        QCOMPARE(sink.contacts.size(), 6); // 0 .. 50 ms
        player.setSpeed(2.0);
        QCOMPARE(player.nextDueUs(), qint64(55000)); // 60 ms of session, 10 ms on at 2x
        QCOMPARE(player.poll(), 0);
        clock.advance(4999);
        QCOMPARE(player.poll(), 0);
        clock.advance(1);
        QCOMPARE(player.poll(), 1);
        player.setSpeed(0.5);
        clock.advance(19999);
        QCOMPARE(player.poll(), 0);
        clock.advance(1);
        QCOMPARE(player.poll(), 1);
        QCOMPARE(sink.contacts.size(), 8);
    }

    // A sink that stops the replay (an error, the user) gets no further event from that poll.
    void sinkCanStopTheReplay()
    {
        const QList<SessionEvent> events = strokeEvents(4, 10000);
        FakeClock clock;
        SessionPlayer player;
        struct StoppingSink final : SessionSink
        {
            SessionPlayer* player = nullptr;
            int seen = 0;
            void onContact(const Contact&) override
            {
                if (++seen == 2)
                    player->stop();
            }
            void onCommand(const SessionCommand&) override {}
        } sink;
        sink.player = &player;
        player.setAutoPoll(false);
        player.setClock(&clock);
        player.setSink(&sink);
        player.setEvents(events);
        QSignalSpy finished(&player, &SessionPlayer::finished);
        player.start();
        QCOMPARE(sink.seen, 1);
        clock.advance(100000);      // everything is due
        QCOMPARE(player.poll(), 1); // the event that stopped it, nothing after
        QCOMPARE(sink.seen, 2);
        QCOMPARE(player.position(), 2);
        QVERIFY(!player.isRunning());
        QCOMPARE(finished.size(), 0);
    }

    void autoPollPlaysInRealTime()
    {
        const QList<SessionEvent> events = strokeEvents(3, 20000);
        RecordingSink sink;
        SessionPlayer player;
        player.setSink(&sink);
        player.setEvents(events);
        QSignalSpy finished(&player, &SessionPlayer::finished);
        QElapsedTimer t;
        t.start();
        player.start();
        QVERIFY(finished.wait(2000));
        QCOMPARE(sink.contacts.size(), 3);
        QVERIFY(t.elapsed() >= 39);
    }

    // Contacts keep their own timestamps' spacing on the session clock: a burst delivered at
    // once keeps the hand's 8 ms intervals; a stalled device clock, one running far ahead,
    // or one going backwards is taken up again from the arrivals; timestamp 0 is arrival time.
    void routerKeepsTheDeviceSpacing()
    {
        FakeClock clock;
        clock.set(5'000'000);
        RecordingSink sink;
        InputRouter router;
        router.setClock(&clock);
        router.setSink(&sink);
        auto send = [&](quint32 source, qint64 deviceUs, ContactPhase phase) {
            Contact c;
            c.source = source;
            c.id = 1;
            c.phase = phase;
            c.timeUs = deviceUs;
            c.positionMm = {1.0, 1.0};
            router.dispatchContact(c);
            return sink.contacts.last().timeUs;
        };
        // Ten moves stamped 8 ms apart arrive within the same microsecond.
        const qint64 t0 = send(1, 700'000, ContactPhase::Down);
        QCOMPARE(t0, 5'000'000);
        for (int i = 1; i <= 10; ++i)
            QCOMPARE(send(1, 700'000 + i * 8000, ContactPhase::Move), t0 + i * 8000);
        // The device clock stalls while the arrivals go on: 150 ms later it is taken up again.
        clock.advance(230'000);
        QCOMPARE(send(1, 780'000, ContactPhase::Move), 5'230'000);
        // Backwards (a device restarted its clock): taken up from the arrival, never earlier.
        clock.advance(1000);
        QCOMPARE(send(1, 10, ContactPhase::Move), 5'231'000);
        // Far ahead of the arrivals (more than 2 s): taken up again too.
        QCOMPARE(send(1, 10 + 3'000'000, ContactPhase::Move), 5'231'000);
        // Another source has its own timeline; no timestamp means the arrival.
        clock.advance(500);
        QCOMPARE(send(2, 42, ContactPhase::Down), 5'231'500);
        clock.advance(500);
        QCOMPARE(send(3, 0, ContactPhase::Down), 5'232'000);
        for (qsizetype i = 1; i < sink.contacts.size(); ++i)
            QVERIFY(sink.contacts[i].timeUs >= sink.contacts[i - 1].timeUs);
    }

    // A sample with a value that is not a number is dropped (it would reach the paint and not
    // the recording), but a release is not left out: it ends the contact where its last good
    // sample was, live and in the recording alike.
    void routerEndsAContactWhoseReleaseIsBroken()
    {
        FakeClock clock;
        clock.set(1000);
        RecordingSink sink;
        InputRouter router;
        router.setClock(&clock);
        router.setSink(&sink);
        auto sample = [](ContactPhase phase, double x, qint64 t) {
            Contact c;
            c.source = 1;
            c.id = 4;
            c.phase = phase;
            c.timeUs = t;
            c.positionMm = {x, 2.0};
            c.pressure = 0.5;
            return c;
        };
        router.dispatchContact(sample(ContactPhase::Down, 1.0, 100));
        router.dispatchContact(sample(ContactPhase::Move, 2.0, 200));
        Contact bad = sample(ContactPhase::Move, 3.0, 300);
        bad.pressure = std::numeric_limits<double>::quiet_NaN();
        router.dispatchContact(bad);
        QCOMPARE(sink.contacts.size(), 2); // a broken move is dropped
        Contact badUp = sample(ContactPhase::Up, std::numeric_limits<double>::infinity(), 400);
        router.dispatchContact(badUp);
        QCOMPARE(sink.contacts.size(), 3);
        const Contact& up = sink.contacts.last();
        QCOMPARE(up.phase, ContactPhase::Up);
        QCOMPARE(up.key(), badUp.key());
        QCOMPARE(up.positionMm, QPointF(2.0, 2.0));
        QVERIFY(up.timeUs >= sink.contacts[1].timeUs);
        // Ended: another broken release of it, or of a contact never seen, sends nothing.
        router.dispatchContact(badUp);
        Contact stranger = badUp;
        stranger.id = 9;
        router.dispatchContact(stranger);
        QCOMPARE(sink.contacts.size(), 3);
    }

    // A mouse held still sends nothing, but the dryer under it must go on drying: the router
    // repeats a contact down and silent for one interval with its latest sample (same place,
    // pressure and footprint; no velocity) at the session time, once per interval, until a
    // real sample or the up. The repeats are recorded, and a replay gives them back, adding none.
    void routerRepeatsAContactHeldStill()
    {
        FakeClock clock;
        clock.set(1'000'000);
        RecordingSink live;
        QBuffer buffer;
        QVERIFY(buffer.open(QIODevice::WriteOnly));
        SessionWriter writer;
        QVERIFY(writer.open(&buffer, header()));
        InputRouter router;
        router.setClock(&clock);
        router.setAutoRepeat(false); // this test says when the timer would have fired
        router.setSink(&live);
        router.setRecorder(&writer);
        QSignalSpy failures(&router, &InputRouter::recordingFailed);
        constexpr qint64 kRepeat = InputRouter::kRepeatUs;

        Contact c = tricky(1, ContactPhase::Down, 0);
        router.dispatchContact(c);
        QCOMPARE(router.repeatSilentContacts(), 0); // it just landed
        clock.advance(8000);
        c.phase = ContactPhase::Move;
        c.positionMm += QPointF(0.5, 0.25);
        c.footprint.setOriginMm(c.footprint.originMm() + QPointF(0.5, 0.25));
        router.dispatchContact(c);
        const Contact moved = live.contacts.last();
        QVERIFY(moved.velocityMmPerS != QPointF());
        // Held still: nothing before one interval has passed, then one repeat.
        clock.advance(kRepeat - 1);
        QCOMPARE(router.repeatSilentContacts(), 0);
        clock.advance(1);
        QCOMPARE(router.repeatSilentContacts(), 1);
        const Contact r = live.contacts.last();
        QCOMPARE(r.phase, ContactPhase::Move);
        QCOMPARE(r.key(), moved.key());
        QCOMPARE(r.timeUs, clock.nowUs());
        QCOMPARE(r.timeUs - moved.timeUs, kRepeat);
        QCOMPARE(r.positionMm, moved.positionMm);
        QCOMPARE(r.pressure, moved.pressure);
        QCOMPARE(r.footprint.originMm(), moved.footprint.originMm());
        QVERIFY(r.footprint == moved.footprint);
        QCOMPARE(r.velocityMmPerS, QPointF());
        QCOMPARE(r.angularVelocity, 0.0);
        QCOMPARE(r.tool, moved.tool);
        QCOMPARE(r.capabilities, moved.capabilities);
        QCOMPARE(router.repeatSilentContacts(), 0); // once per interval
        // The next interval counts from the repeat; a late timer sends one repeat, at its time.
        clock.advance(kRepeat - 1);
        QCOMPARE(router.repeatSilentContacts(), 0);
        clock.advance(4 * kRepeat);
        QCOMPARE(router.repeatSilentContacts(), 1);
        QCOMPARE(live.contacts.last().timeUs, clock.nowUs());
        // A real sample takes over, and the interval counts from it.
        clock.advance(5000);
        c.positionMm += QPointF(0.5, 0.0);
        c.footprint.setOriginMm(c.footprint.originMm() + QPointF(0.5, 0.0));
        router.dispatchContact(c);
        clock.advance(kRepeat - 1);
        QCOMPARE(router.repeatSilentContacts(), 0);
        clock.advance(1);
        QCOMPARE(router.repeatSilentContacts(), 1);
        QCOMPARE(live.contacts.last().positionMm, c.positionMm);
        // Up: no more repeats, however long.
        clock.advance(3000);
        c.phase = ContactPhase::Up;
        router.dispatchContact(c);
        clock.advance(10 * kRepeat);
        QCOMPARE(router.repeatSilentContacts(), 0);
        QCOMPARE(live.contacts.size(), 7); // down, move, 3 repeats, move, up
        for (qsizetype i = 1; i < live.contacts.size(); ++i)
            QVERIFY(live.contacts[i].timeUs - live.contacts[i - 1].timeUs >= 3000);
        writer.close();
        QCOMPARE(failures.size(), 0);

        // Recorded like any sample; a replay (in real time, polled far apart) adds none.
        SessionHeader h;
        QList<SessionEvent> events;
        QString error;
        QVERIFY2(SessionReader::readAll(buffer.data(), QStringLiteral("held.ugsession"), &h, &events, &error),
                 qPrintable(error));
        QCOMPARE(events.size(), live.contacts.size());
        FakeClock replayClock;
        RecordingSink replayed;
        SessionPlayer player;
        player.setClock(&replayClock);
        player.setAutoPoll(false);
        player.setSink(&replayed);
        player.setEvents(events);
        player.start();
        for (int i = 0; i < 20 && player.isRunning(); ++i) {
            replayClock.advance(10 * kRepeat);
            player.poll();
        }
        QCOMPARE(replayed.contacts.size(), live.contacts.size());
        for (qsizetype i = 0; i < live.contacts.size(); ++i)
            QVERIFY2(replayed.contacts[i].isIdenticalTo(live.contacts[i]), qPrintable(QString::number(i)));
    }

    // A source that reports its contacts while they are still (a camera, even at 30 frames a
    // second; a tablet that keeps reporting) gets no repeats; a silent one beside it does.
    void routerRepeatsOnlySilentContacts()
    {
        FakeClock clock;
        clock.set(2'000'000);
        RecordingSink sink;
        InputRouter router;
        router.setClock(&clock);
        router.setAutoRepeat(false);
        router.setSink(&sink);
        HandSource camera(true), tablet(false), mouse(false);
        const quint32 cameraNo = router.addSource(&camera);
        const quint32 tabletNo = router.addSource(&tablet);
        const quint32 mouseNo = router.addSource(&mouse);
        auto sample = [&](ContactPhase phase) {
            Contact c;
            c.id = 1;
            c.phase = phase;
            c.positionMm = {10.0, 10.0};
            c.timeUs = 0; // arrival time
            return c;
        };
        camera.send(sample(ContactPhase::Down));
        tablet.send(sample(ContactPhase::Down));
        mouse.send(sample(ContactPhase::Down));
        int repeats = 0;
        for (qint64 t = 1000; t <= 500'000; t += 1000) {
            clock.set(2'000'000 + t);
            if (t % 33'000 == 0)
                camera.send(sample(ContactPhase::Move));
            if (t % 8000 == 0)
                tablet.send(sample(ContactPhase::Move));
            repeats += router.repeatSilentContacts();
        }
        QList<qint64> mouseTimes;
        for (const Contact& c : std::as_const(sink.contacts)) {
            if (c.source == mouseNo)
                mouseTimes.append(c.timeUs);
            else
                QVERIFY(c.source == cameraNo || c.source == tabletNo);
        }
        QCOMPARE(sink.contacts.size(), 3 + 500 / 33 + 500 / 8 + repeats);
        // Only the mouse was repeated: once per interval, polled every millisecond.
        QCOMPARE(mouseTimes.size(), 1 + repeats);
        QVERIFY(repeats >= 500'000 / (InputRouter::kRepeatUs + 1000));
        for (qsizetype i = 1; i < mouseTimes.size(); ++i) {
            const qint64 gap = mouseTimes[i] - mouseTimes[i - 1];
            QVERIFY2(gap >= InputRouter::kRepeatUs && gap < InputRouter::kRepeatUs + 1000,
                     qPrintable(QString::number(gap)));
        }
        // A removed source's contact, which will never get its up from it, is not repeated.
        tablet.send(sample(ContactPhase::Up));
        router.removeSource(&mouse);
        clock.advance(10 * InputRouter::kRepeatUs);
        QCOMPARE(router.repeatSilentContacts(), 0);
    }

    // On the router's own clock and timer: a contact held down is repeated while the event loop
    // runs, and stops being repeated at its up.
    void routerRepeatsOnItsOwnTimer()
    {
        RecordingSink sink;
        InputRouter router;
        router.setSink(&sink);
        Contact c;
        c.source = 1;
        c.id = 1;
        c.positionMm = {5.0, 5.0};
        c.tool = ToolHint::Mouse;
        router.dispatchContact(c);
        QTRY_VERIFY(sink.contacts.size() >= 3);
        c.phase = ContactPhase::Up;
        router.dispatchContact(c);
        const qsizetype n = sink.contacts.size();
        for (qsizetype i = 1; i + 1 < n; ++i) {
            QCOMPARE(sink.contacts[i].phase, ContactPhase::Move);
            QCOMPARE(sink.contacts[i].positionMm, c.positionMm);
            QVERIFY(sink.contacts[i].timeUs - sink.contacts[i - 1].timeUs >= InputRouter::kRepeatUs);
        }
        QTest::qWait(5 * InputRouter::kRepeatUs / 1000);
        QCOMPARE(sink.contacts.size(), n);
    }

    void replayIsBitIdenticalToLive()
    {
        const QString path = m_dir.filePath(QStringLiteral("live.ugsession"));
        FakeClock clock;
        clock.set(1000);
        RecordingSink live;
        SessionWriter writer;
        QVERIFY(writer.open(path, header()));
        InputRouter router;
        router.setClock(&clock);
        router.setSink(&live);
        router.setRecorder(&writer);
        QSignalSpy failures(&router, &InputRouter::recordingFailed);

        // A rotated, scaled view makes every coordinate use its whole mantissa.
        QTransform view;
        view.rotate(17.0);
        view.scale(0.2647, 0.2647);
        TouchSource touch;
        touch.setViewTransform(view);
        touch.setFootprintCellMm(0.33);
        TabletSource tablet;
        tablet.setViewTransform(view);
        router.addSource(&touch);
        router.addSource(&tablet);

        router.dispatchCommand(QStringLiteral("tool.select"), QJsonObject{{QStringLiteral("tool"), QStringLiteral("finger")}});
        for (int f = 0; f < 20; ++f) {
            clock.advance(8333);
            for (int finger = 0; finger < 3; ++finger) {
                TouchSource::Point p;
                p.deviceId = 1 + finger / 2;
                p.pointId = finger;
                p.phase = f == 0 ? ContactPhase::Down : (f == 19 ? ContactPhase::Up : ContactPhase::Move);
                p.position = QPointF(100.0 + 13.7 * finger + 3.1 * f, 200.0 + std::sin(f * 0.7) * 40.0);
                p.ellipseDiameters = QSizeF(30.0 + f, 22.0);
                p.ellipseRotationDeg = 11.0 * f;
                touch.handlePoint(p, clock.nowUs());
            }
            if (f == 10)
                router.dispatchCommand(QStringLiteral("undo"));
        }
        const QPointingDevice pen(QStringLiteral("pen"), 9, QInputDevice::DeviceType::Stylus,
                                  QPointingDevice::PointerType::Pen,
                                  QInputDevice::Capability::Position | QInputDevice::Capability::Pressure
                                      | QInputDevice::Capability::XTilt | QInputDevice::Capability::YTilt,
                                  1, 1);
        for (int i = 0; i < 5; ++i) {
            clock.advance(5000);
            const QEvent::Type type = i == 0 ? QEvent::TabletPress : (i == 4 ? QEvent::TabletRelease : QEvent::TabletMove);
            QTabletEvent e(type, &pen, QPointF(300 + i * 0.77, 310), QPointF(), 0.1 * i + 0.05, float(i * 3.3),
                           -7.1f, 0.0f, 0.0, 0.0f, Qt::NoModifier, Qt::LeftButton, Qt::LeftButton);
            e.setTimestamp(ulong(clock.nowUs() / 1000));
            QVERIFY(tablet.handleEvent(&e));
        }
        // A contact with signed zeros: the router canonicalises them, live and recorded alike.
        Contact zeros = tricky(77, ContactPhase::Down, 0);
        zeros.velocityMmPerS = QPointF(-0.0, -0.0);
        zeros.angularVelocity = -0.0;
        router.dispatchContact(zeros);
        QVERIFY(!std::signbit(live.contacts.last().velocityMmPerS.x()));
        zeros.phase = ContactPhase::Up; // a session ends with every contact up
        router.dispatchContact(zeros);
        writer.close();
        QCOMPARE(failures.size(), 0);
        QCOMPARE(live.contacts.size(), 3 * 20 + 5 + 2);
        QCOMPARE(live.commands.size(), 2);

        SessionHeader h;
        QList<SessionEvent> events;
        QString error;
        QVERIFY2(SessionReader::readAll(path, &h, &events, &error), qPrintable(error));
        RecordingSink replayed;
        SessionPlayer player;
        player.setSink(&replayed);
        player.setEvents(events);
        QCOMPARE(player.playAll(), live.contacts.size() + live.commands.size());
        QCOMPARE(replayed.contacts.size(), live.contacts.size());
        for (qsizetype i = 0; i < live.contacts.size(); ++i)
            QVERIFY2(replayed.contacts[i].isIdenticalTo(live.contacts[i]), qPrintable(QString::number(i)));
        QCOMPARE(replayed.commands, live.commands);
        // Sources are numbered; ids are per source.
        QCOMPARE(live.contacts.first().source, quint32(1));
        QCOMPARE(live.contacts.at(60).source, quint32(2));
        // The same sink, a second time from the file: the same again (no hidden state).
        RecordingSink again;
        SessionPlayer second;
        second.setSink(&again);
        second.setEvents(events);
        second.playAll();
        for (qsizetype i = 0; i < live.contacts.size(); ++i)
            QVERIFY(again.contacts[i].isIdenticalTo(replayed.contacts[i]));
    }

    void contactJsonIsTheCliFormat()
    {
        const Contact c = tricky(5, ContactPhase::Down, 42);
        const QJsonObject o = ContactJson::toJson(c);
        QCOMPARE(o.value(QStringLiteral("event")).toString(), QStringLiteral("contact"));
        QCOMPARE(o.value(QStringLiteral("phase")).toString(), QStringLiteral("down"));
        QCOMPARE(o.value(QStringLiteral("tool")).toString(), QStringLiteral("tissue"));
        Contact back;
        QString problem;
        QVERIFY(ContactJson::fromJson(o, &back, &problem));
        QVERIFY(back.isIdenticalTo(c));
    }
};

QTEST_GUILESS_MAIN(TestInputSession)
#include "test_input_session.moc"

// Sessions replayed into projects: determinism, per-frame recordings, ripple re-simulation
// (equal, bit for bit, to replaying the edited session), cancel, re-simulation at scale.
#include "TestUtil.h"

#include <core/CanvasCodec.h>
#include <zstd.h>

#include <core/FrameSimulation.h>
#include <core/Palette.h>
#include <core/Resimulator.h>
#include <core/SessionReplayer.h>
#include <core/commands/FrameCommands.h>
#include <cstring>

#include <input/SessionPlayer.h>
#include <input/SessionReader.h>
#include <input/SessionWriter.h>

#include <QtTest>

using namespace ug;
using namespace ug::core;

namespace {
// Builds a session in memory, event by event.
class SessionBuilder
{
public:
    SessionBuilder()
    {
        m_header.canvasWidthMm = 16.0;
        m_header.canvasHeightMm = 12.0;
        m_header.canvasWidthCells = 64;
        m_header.canvasHeightCells = 48;
        m_header.settings = {{QStringLiteral("layers"), 2}, {QStringLiteral("fps"), 12},
                             {QStringLiteral("media"), QJsonArray{QStringLiteral("watercolour"), QStringLiteral("gouache")}}};
    }
    void command(const QString& type, const QJsonObject& args = {})
    {
        m_t += 1000;
        input::SessionEvent e;
        e.kind = input::SessionEvent::Kind::Command;
        e.command.timeUs = m_t;
        e.command.type = type;
        e.command.args = args;
        m_events.append(e);
    }
    void stroke(double x0, double y0, double x1, double y1, int n = 10)
    {
        const quint32 id = m_nextId++;
        for (int i = 0; i <= n + 1; ++i) {
            m_t += 8000;
            input::SessionEvent e;
            e.kind = input::SessionEvent::Kind::Contact;
            e.contact.id = id;
            e.contact.timeUs = m_t;
            e.contact.phase = i == 0 ? input::ContactPhase::Down : i == n + 1 ? input::ContactPhase::Up : input::ContactPhase::Move;
            const double s = std::min(i, n) / double(n);
            e.contact.positionMm = {x0 + (x1 - x0) * s, y0 + (y1 - y0) * s};
            e.contact.tool = input::ToolHint::Mouse;
            m_events.append(e);
        }
    }
    const input::SessionHeader& header() const { return m_header; }
    QList<input::SessionEvent> events() const { return m_events; }
    // Inserts `other`'s events before event `at` (times shifted to keep order).
    void insert(int at, const QList<input::SessionEvent>& more) { m_events = m_events.mid(0, at) + more + m_events.mid(at); }
    int size() const { return int(m_events.size()); }
    qint64 time() const { return m_t; }
    void setTime(qint64 t) { m_t = t; }

private:
    input::SessionHeader m_header;
    QList<input::SessionEvent> m_events;
    qint64 m_t = 0;
    quint32 m_nextId = 1;
};

qint64 timeOf(const input::SessionEvent& e)
{
    return e.kind == input::SessionEvent::Kind::Contact ? e.contact.timeUs : e.command.timeUs;
}
void shiftTime(input::SessionEvent& e, qint64 by)
{
    if (e.kind == input::SessionEvent::Kind::Contact)
        e.contact.timeUs += by;
    else
        e.command.timeUs += by;
}
// Inserts `more` before event `at`, keeping the spacing inside both streams: the inserted
// events follow event at-1, and everything after moves later by their span.
QList<input::SessionEvent> spliced(const QList<input::SessionEvent>& events, int at, QList<input::SessionEvent> more)
{
    const qint64 base = at > 0 ? timeOf(events[at - 1]) : 0;
    const qint64 first = timeOf(more.front());
    for (auto& e : more)
        shiftTime(e, base + 1000 - first);
    const qint64 span = timeOf(more.back()) - base;
    QList<input::SessionEvent> out = events.mid(0, at) + more;
    for (auto e : events.mid(at)) {
        shiftTime(e, span);
        out.append(e);
    }
    return out;
}

std::unique_ptr<Project> replay(const input::SessionHeader& h, const QList<input::SessionEvent>& events, QString* error = nullptr, int threads = 0)
{
    QString err;
    auto p = SessionReplayer::createProject(h, 1.0, &err);
    if (!p)
        return nullptr;
    SessionReplayer r(*p, p->scenes()[0].shots[0].id, 0, sim::Backend::Cpu, threads);
    r.setHeader(h);
    input::SessionPlayer player;
    player.setSink(&r);
    player.setEvents(events);
    player.playAll();
    r.finish();
    if (r.hasError()) {
        if (error)
            *error = r.error();
        return nullptr;
    }
    return p;
}

// Four frames: paint, then three frames made by pushing.
SessionBuilder animation()
{
    SessionBuilder b;
    b.command(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QStringLiteral("brush")}});
    b.command(QStringLiteral("tool.settings"), {{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("pigment"), 10}, {QStringLiteral("size"), 3.0}});
    b.stroke(2, 4, 12, 5);
    b.command(QStringLiteral("layer.select"), {{QStringLiteral("index"), 1}});
    b.command(QStringLiteral("tool.settings"), {{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("pigment"), 2}});
    b.stroke(3, 8, 11, 9);
    b.command(QStringLiteral("sim.step"), {{QStringLiteral("dt"), 0.05}, {QStringLiteral("count"), 3}});
    b.command(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QStringLiteral("finger")}});
    for (int f = 1; f < 4; ++f) {
        b.command(QStringLiteral("frame.new"));
        b.stroke(3 + f, 8, 6 + f, 8.5);
        b.command(QStringLiteral("sim.step"), {{QStringLiteral("dt"), 0.08}});
    }
    return b;
}

const Shot& firstShot(const Project& p)
{
    return p.scenes().front().shots.front();
}
} // namespace

class TestReplay : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void replayIsDeterministic()
    {
        const SessionBuilder b = animation();
        auto a = replay(b.header(), b.events(), nullptr, 1);
        auto c = replay(b.header(), b.events(), nullptr, 2);
        QVERIFY(a && c);
        QCOMPARE(a->frameCount(), 4);
        QVERIFY(test::sameDocument(*a, *c));
        // Frames differ from each other: the pushes did something.
        QVERIFY(!(firstShot(*a).frames[1].canvases[1] == firstShot(*a).frames[2].canvases[1]));
        for (const Frame& f : firstShot(*a).frames)
            QVERIFY(!f.recordedInput.isEmpty());
    }

    void rippleEqualsReplayingTheEditedSession()
    {
        SessionBuilder b = animation();
        auto p = replay(b.header(), b.events());
        QVERIFY(p);
        const Shot& shot = firstShot(*p);
        // The edit: one more brush stroke on frame 2 (index 1), after its recorded input.
        SessionBuilder extra;
        extra.command(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QStringLiteral("brush")}});
        extra.stroke(1, 1, 8, 2);
        extra.command(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QStringLiteral("finger")}});
        {
            FrameSimulation sim(p->settings(), shot, 1);
            sim.setActiveLayer(1);
            sim.tools().setActiveTool(ToolId::Brush);
            ToolSettings s = sim.tools().settings(ToolId::Brush);
            s.pigment = 2;
            s.sizeMm = 4.0;
            sim.tools().setSettings(ToolId::Brush, s);
            for (const auto& e : extra.events())
                if (e.kind == input::SessionEvent::Kind::Contact)
                    sim.applyContact(e.contact);
            pushStroke(*p, shot.id, shot.frames[1].id, sim.takeStroke());
        }
        const auto before = std::make_unique<Project>();
        before->resetDocument(p->settings(), p->scenes(), p->nextId());
        const int steps = p->undoStack()->index();
        const auto r = Resimulator::rippleForward(*p, shot.id, 1);
        QVERIFY2(r.ok, qPrintable(r.error));
        QCOMPARE(r.framesDone, 2);
        QCOMPARE(p->undoStack()->index(), steps + 1); // one undo step

        // The same edit inside the session: at the end of frame 2's input.
        QList<input::SessionEvent> events = b.events();
        int at = 0, frameNews = 0;
        for (int i = 0; i < events.size(); ++i)
            if (events[i].kind == input::SessionEvent::Kind::Command && events[i].command.type == QLatin1String("frame.new") && ++frameNews == 2)
                at = i;
        QList<input::SessionEvent> edit = extra.events();
        input::SessionEvent brush;
        brush.kind = input::SessionEvent::Kind::Command;
        brush.command.type = QStringLiteral("tool.settings");
        brush.command.args = {{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("pigment"), 2}, {QStringLiteral("size"), 4.0}};
        edit.prepend(brush);
        events = spliced(events, at, edit);
        auto q = replay(b.header(), events);
        QVERIFY(q);
        for (int f = 0; f < 4; ++f)
            for (int l = 0; l < 2; ++l)
                QVERIFY2(firstShot(*p).frames[std::size_t(f)].canvases[std::size_t(l)] == firstShot(*q).frames[std::size_t(f)].canvases[std::size_t(l)],
                         qPrintable(QStringLiteral("frame %1 layer %2 differs").arg(f + 1).arg(l + 1)));
        p->undoStack()->undo();
        QVERIFY(test::sameDocument(*p, *before));
    }

    void cancelledRippleLeavesTheDocument()
    {
        const SessionBuilder b = animation();
        auto p = replay(b.header(), b.events());
        QVERIFY(p);
        // Edited first, so that a re-run that ran to the end would change the later frames (an
        // unedited one leaves them as they are, and a cancel that applied would pass unseen).
        editFirstFrame(*p);
        const auto before = std::make_unique<Project>();
        before->resetDocument(p->settings(), p->scenes(), p->nextId());
        const int count = p->undoStack()->count();
        const auto r = Resimulator::rippleForward(*p, firstShot(*p).id, 0, [](int done, int) { return done < 2; });
        QVERIFY(r.cancelled);
        QCOMPARE(p->undoStack()->count(), count);
        QVERIFY(test::sameDocument(*p, *before));
        // Not cancelled, the same re-run does change them.
        const auto full = Resimulator::rippleForward(*p, firstShot(*p).id, 0, [](int, int) { return true; });
        QVERIFY2(full.ok, qPrintable(full.error));
        QVERIFY(!test::sameDocument(*p, *before));
    }

    // A frame edited on frame 1 (index 0): one more stroke there, pushed as an undo step.
    static void editFirstFrame(Project& p)
    {
        const Shot& shot = firstShot(p);
        FrameSimulation sim(p.settings(), shot, 0);
        sim.setActiveLayer(0);
        sim.tools().setActiveTool(ToolId::Brush);
        SessionBuilder extra;
        extra.stroke(2, 2, 10, 3);
        for (const auto& e : extra.events())
            sim.applyContact(e.contact);
        pushStroke(p, shot.id, shot.frames[0].id, sim.takeStroke());
    }

    void rippleStopsAtAFrameNotPaintedFromTheOneBefore()
    {
        const SessionBuilder b = animation();
        {
            // Unchanged input, unchanged frames: nothing to undo either.
            auto p = replay(b.header(), b.events());
            QVERIFY(p);
            const int count = p->undoStack()->count();
            const auto r = Resimulator::rippleForward(*p, firstShot(*p).id, 0);
            QVERIFY2(r.ok, qPrintable(r.error));
            QCOMPARE(r.framesDone, 3);
            QCOMPARE(r.stoppedAt, -1);
            QCOMPARE(p->undoStack()->count(), count);
        }
        {
            // A blank frame inserted before frame 4: frames 2 and 3 are re-run, the blank
            // one and frame 4 stay as they were.
            auto p = replay(b.header(), b.events());
            QVERIFY(p);
            const Id shot = firstShot(*p).id;
            p->undoStack()->push(new InsertFrameCommand(p.get(), shot, 3, InsertFrameCommand::Blank));
            const std::vector<sim::CanvasState> fourth = firstShot(*p).frames[4].canvases;
            editFirstFrame(*p);
            const auto r = Resimulator::rippleForward(*p, shot, 0);
            QVERIFY2(r.ok, qPrintable(r.error));
            QCOMPARE(r.framesDone, 2);
            QCOMPARE(r.stoppedAt, 3);
            QVERIFY(r.stopReason.contains(QStringLiteral("no recorded input")));
            QVERIFY(!(firstShot(*p).frames[1].canvases[0] == firstShot(*p).frames[4].canvases[0]));
            QVERIFY(firstShot(*p).frames[4].canvases == fourth);
        }
        {
            // Frame 4 moved to second place: its recording was made on frame 3, so nothing
            // after frame 1 can be re-run.
            auto p = replay(b.header(), b.events());
            QVERIFY(p);
            const Id shot = firstShot(*p).id;
            p->undoStack()->push(new MoveFrameCommand(p.get(), shot, 3, 1));
            editFirstFrame(*p);
            const int count = p->undoStack()->count();
            const auto r = Resimulator::rippleForward(*p, shot, 0);
            QVERIFY(!r.ok);
            QVERIFY2(r.error.startsWith(QStringLiteral("frame 2: ")) &&
                         r.error.contains(QStringLiteral("another frame")),
                     qPrintable(r.error));
            QCOMPARE(p->undoStack()->count(), count);
            // The same for the re-simulation of the whole shot.
            Resimulator::Result rs;
            QVERIFY(!Resimulator::resimulatedShot(*p, shot, 1.0, &rs));
            QVERIFY2(rs.error.startsWith(QStringLiteral("frame 2: ")), qPrintable(rs.error));
        }
        {
            // A duplicate of frame 2 after it is frame 2 held: the ripple passes through it,
            // and frame 3 (recorded on frame 2) is still re-run after it.
            auto p = replay(b.header(), b.events());
            QVERIFY(p);
            const Id shot = firstShot(*p).id;
            auto* dup = new InsertFrameCommand(p.get(), shot, 2, InsertFrameCommand::CopyOf,
                                               firstShot(*p).frames[1].id);
            p->undoStack()->push(dup);
            p->setRecordedInput(
                shot, dup->frameId(),
                Resimulator::holdRecording(p->settings(), firstShot(*p).frames[1].id, firstShot(*p).layers));
            editFirstFrame(*p);
            const auto r = Resimulator::rippleForward(*p, shot, 0);
            QVERIFY2(r.ok, qPrintable(r.error));
            QCOMPARE(r.stoppedAt, -1);
            QCOMPARE(r.framesDone, 4);
            const Shot& s = firstShot(*p);
            QVERIFY(s.frames[2].canvases == s.frames[1].canvases);
            // And it equals the ripple of the same edit without the duplicate.
            auto q = replay(b.header(), b.events());
            editFirstFrame(*q);
            QVERIFY(Resimulator::rippleForward(*q, firstShot(*q).id, 0).ok);
            for (int f = 0; f < 4; ++f)
                QVERIFY2(firstShot(*q).frames[std::size_t(f)].canvases ==
                             s.frames[std::size_t(f < 2 ? f : f + 1)].canvases,
                         qPrintable(QStringLiteral("frame %1").arg(f + 1)));
        }
    }

    void rippleRefusedWhenTheShotChangedMeanwhile()
    {
        const SessionBuilder b = animation();
        auto p = replay(b.header(), b.events());
        QVERIFY(p);
        const Id shot = firstShot(*p).id;
        editFirstFrame(*p);
        Resimulator::Ripple ripple;
        QVERIFY(Resimulator::computeRipple(p->settings(), firstShot(*p), 0, &ripple).ok);
        const int count = p->undoStack()->count();
        // Paint that landed on frame 3 while the ripple ran.
        {
            sim::CanvasState c = firstShot(*p).frames[2].canvases[0];
            c.set(sim::Channel::Water, 5, 5, 0.5f);
            p->setCanvas(shot, firstShot(*p).frames[2].id, firstShot(*p).layers[0].id, std::move(c));
        }
        QVERIFY(!Resimulator::applyRipple(*p, ripple));
        QCOMPARE(p->undoStack()->count(), count);
        // Frames swapped meanwhile.
        auto q = replay(b.header(), b.events());
        editFirstFrame(*q);
        QVERIFY(Resimulator::computeRipple(q->settings(), firstShot(*q), 0, &ripple).ok);
        q->undoStack()->push(new MoveFrameCommand(q.get(), firstShot(*q).id, 2, 3));
        const int qCount = q->undoStack()->count();
        QVERIFY(!Resimulator::applyRipple(*q, ripple));
        QCOMPARE(q->undoStack()->count(), qCount);
        q->undoStack()->undo();
        QVERIFY(Resimulator::applyRipple(*q, ripple));
    }

    void laterLocksDoNotChangeTheReplay()
    {
        // Frames 1 and 2 painted, then layer 1 locked on frame 3, where a stroke is refused.
        // Replaying the shot (the layer locked now) paints frames 1 and 2 as they were painted
        // and still refuses frame 3's stroke; the shot stays locked.
        SessionBuilder b;
        b.command(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QStringLiteral("brush")}});
        b.command(QStringLiteral("tool.settings"),
                  {{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("pigment"), 4}});
        b.stroke(2, 4, 12, 5);
        b.command(QStringLiteral("frame.new"));
        b.stroke(2, 8, 12, 8);
        b.command(QStringLiteral("frame.new"));
        b.command(QStringLiteral("layer.set"),
                  {{QStringLiteral("index"), 0}, {QStringLiteral("locked"), true}});
        b.stroke(2, 10, 12, 10);
        b.command(QStringLiteral("frame.new"));
        b.stroke(2, 2, 12, 2);
        auto p = replay(b.header(), b.events());
        QVERIFY(p);
        const Shot& shot = firstShot(*p);
        QVERIFY(shot.layers[0].locked);
        // Frame 3's stroke was refused: no more pigment than frame 2 had.
        auto amount = [](const sim::CanvasState& c) {
            double sum = 0.0;
            for (int k = 0; k < c.pigmentSlots(); ++k)
                sum += c.totalSuspended(k) + c.totalDeposited(k);
            return sum;
        };
        QVERIFY(amount(shot.frames[1].canvases[0]) > amount(shot.frames[0].canvases[0]));
        QVERIFY(std::abs(amount(shot.frames[2].canvases[0]) - amount(shot.frames[1].canvases[0])) <
                1e-6 * amount(shot.frames[1].canvases[0]));
        QVERIFY(shot.frames[1].recordedInput.contains("locked_layers"));
        Resimulator::Result r;
        auto again = Resimulator::resimulatedShot(*p, shot.id, 1.0, &r);
        QVERIFY2(again, qPrintable(r.error));
        for (int f = 0; f < 4; ++f)
            QVERIFY2(firstShot(*again).frames[std::size_t(f)].canvases ==
                         shot.frames[std::size_t(f)].canvases,
                     qPrintable(QStringLiteral("frame %1").arg(f + 1)));
        QVERIFY(firstShot(*again).layers[0].locked);
        // The ripple from frame 1 reproduces every frame: nothing to push.
        const int count = p->undoStack()->count();
        const auto rr = Resimulator::rippleForward(*p, shot.id, 0);
        QVERIFY2(rr.ok, qPrintable(rr.error));
        QCOMPARE(rr.framesDone, 3);
        QCOMPARE(p->undoStack()->count(), count);
        QVERIFY(firstShot(*p).layers[0].locked);
        // Unlocked now: frame 3's stroke is still refused in the replay, as it was painted.
        Layer l = firstShot(*p).layers[0];
        l.locked = false;
        p->setLayer(shot.id, l);
        auto unlocked = Resimulator::resimulatedShot(*p, shot.id, 1.0, &r);
        QVERIFY2(unlocked, qPrintable(r.error));
        for (int f = 0; f < 4; ++f)
            QVERIFY(firstShot(*unlocked).frames[std::size_t(f)].canvases ==
                    shot.frames[std::size_t(f)].canvases);
        QVERIFY(!firstShot(*unlocked).layers[0].locked);
    }

    void paletteCannotDropAPigmentInUse()
    {
        // A stroke with palette entry 11 claims it for layer 1; a palette of three pigments
        // would leave the layer naming a pigment the document lacks.
        SessionBuilder b;
        b.command(QStringLiteral("tool.select"), {{QStringLiteral("tool"), QStringLiteral("brush")}});
        b.command(QStringLiteral("tool.settings"),
                  {{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("pigment"), 10}});
        b.stroke(2, 4, 12, 5);
        std::vector<sim::Pigment> three = Palette::defaultPalette();
        three.resize(3);
        const QJsonArray small = QJsonDocument::fromJson(Palette::toJson(three)).array();
        SessionBuilder ok = b;
        b.command(QStringLiteral("palette.set"), {{QStringLiteral("palette"), small}});
        QString err;
        QVERIFY(!replay(b.header(), b.events(), &err));
        QVERIFY2(err.startsWith(QStringLiteral("command 'palette.set' at ")) &&
                     err.endsWith(QStringLiteral(
                         ": the new palette has 3 pigments; layer 'Layer 1' holds pigment 11")),
                 qPrintable(err));
        // Eleven or more pigments keep it.
        std::vector<sim::Pigment> eleven = Palette::defaultPalette();
        eleven.resize(11);
        ok.command(QStringLiteral("palette.set"),
                   {{QStringLiteral("palette"), QJsonDocument::fromJson(Palette::toJson(eleven)).array()}});
        auto p = replay(ok.header(), ok.events(), &err);
        QVERIFY2(p, qPrintable(err));
        QCOMPARE(p->settings().palette.size(), std::size_t(11));
    }

    void resimulationReproducesTheShot()
    {
        const SessionBuilder b = animation();
        auto p = replay(b.header(), b.events());
        QVERIFY(p);
        Resimulator::Result r;
        auto same = Resimulator::resimulatedShot(*p, firstShot(*p).id, 1.0, &r);
        QVERIFY2(same, qPrintable(r.error));
        for (int f = 0; f < 4; ++f)
            for (int l = 0; l < 2; ++l)
                QVERIFY(firstShot(*same).frames[std::size_t(f)].canvases[std::size_t(l)] == firstShot(*p).frames[std::size_t(f)].canvases[std::size_t(l)]);
        auto big = Resimulator::resimulatedShot(*p, firstShot(*p).id, 2.0, &r);
        QVERIFY2(big, qPrintable(r.error));
        QCOMPARE(big->settings().geometry.width, 128);
        QCOMPARE(big->settings().geometry.widthMm, 16.0);
        // Same physical strokes: about the same pigment per mm^2 (4x the cells, each a quarter).
        const double small = firstShot(*p).frames[3].canvases[1].totalDeposited(0) + firstShot(*p).frames[3].canvases[1].totalSuspended(0);
        const double large = firstShot(*big).frames[3].canvases[1].totalDeposited(0) + firstShot(*big).frames[3].canvases[1].totalSuspended(0);
        QVERIFY2(std::abs(large / 4.0 - small) < 0.35 * small, qPrintable(QStringLiteral("%1 vs %2").arg(large / 4.0).arg(small)));
    }

    void canvasCodecIsExact()
    {
        sim::CanvasState c(100, 70, 2);
        c.set(sim::Channel::Water, 3, 4, 0.25f);
        c.set(sim::Channel::Water, 99, 69, -0.0f);
        c.grid().set(sim::CanvasState::depositedChannel(1), 70, 10, 1e-30f);
        const QByteArray bytes = CanvasCodec::encode(c);
        sim::CanvasState back;
        QString err;
        QVERIFY2(CanvasCodec::decode(bytes, back, &err), qPrintable(err));
        QVERIFY(back == c);
        QCOMPARE(back.grid().nonEmptyPlanes(), c.grid().nonEmptyPlanes());
        QCOMPARE(back.pigmentSlots(), 2);
        sim::TiledGrid mask;
        QVERIFY(!CanvasCodec::decode(bytes, mask, &err));
        QCOMPARE(err, QStringLiteral("the data holds a canvas, not a mask"));
        QVERIFY(!CanvasCodec::decode(bytes.left(bytes.size() - 3), back, &err));
        QVERIFY(err.startsWith(QStringLiteral("the canvas data is damaged")));
        // A header that asks for a huge canvas is refused before anything is allocated.
        {
            QByteArray raw(4 + 20, '\0');
            std::memcpy(raw.data(), "UGC1", 4);
            const std::int32_t head[5] = {65536, 65536, 1024, -1, 1048576};
            std::memcpy(raw.data() + 4, head, sizeof head);
            QByteArray packed(int(ZSTD_compressBound(std::size_t(raw.size()))), '\0');
            packed.resize(int(ZSTD_compress(packed.data(), std::size_t(packed.size()), raw.constData(), std::size_t(raw.size()), 1)));
            sim::TiledGrid g;
            QVERIFY(!CanvasCodec::decode(packed, g, &err, 100, 70));
            QCOMPARE(err, QStringLiteral("the canvas data is 65536x65536 cells; the canvas is 100x70"));
            QVERIFY(!CanvasCodec::decode(packed, g, &err));
            QVERIFY2(err.contains(QStringLiteral("declares")), qPrintable(err));
        }
    }

    // A long payload arrives in data.part pieces; a canvas.load sets the frame's paint exactly.
    void canvasLoadInParts()
    {
        sim::CanvasState c(64, 48, 4);
        for (int y = 0; y < 48; ++y)
            for (int x = 0; x < 64; ++x)
                c.set(sim::Channel::Water, x, y, float(x * y) * 1e-3f);
        const QString text = QString::fromLatin1(CanvasCodec::encode(c).toBase64());
        SessionBuilder b;
        b.command(QStringLiteral("data.part"), {{QStringLiteral("data"), text.left(10)}});
        b.command(QStringLiteral("data.part"), {{QStringLiteral("data"), text.mid(10)}});
        b.command(QStringLiteral("canvas.load"), {{QStringLiteral("layer"), 1}, {QStringLiteral("data"), QStringLiteral("@parts")}});
        QString err;
        auto p = replay(b.header(), b.events(), &err);
        QVERIFY2(p, qPrintable(err));
        QVERIFY(firstShot(*p).frames[0].canvases[1] == c);
    }

    // A brush that keeps its load carries what it picked up into the next stroke; reload and
    // clean say what the next stroke starts with; replay and the tool state agree.
    void dirtyBrushBetweenStrokes()
    {
        SessionBuilder b;
        b.command(QStringLiteral("tool.settings"), {{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("load"), 1.0},
                                                    {QStringLiteral("size"), 3.0}, {QStringLiteral("pigment"), 2}});
        b.command(QStringLiteral("brush.keep"), {{QStringLiteral("on"), true}});
        b.stroke(2, 6, 14, 6, 30);
        // Replayed by hand, to look at the tool state after the stroke.
        auto q = SessionReplayer::createProject(b.header(), 1.0, nullptr);
        QVERIFY(q);
        SessionReplayer rr(*q, firstShot(*q).id, 0);
        input::SessionPlayer player;
        player.setSink(&rr);
        player.setEvents(b.events());
        player.playAll();
        QVERIFY2(!rr.hasError(), qPrintable(rr.error()));
        // A copy: cleanBrush() below empties the engine's own.
        const std::optional<sim::brush::BrushLoad> carried = rr.simulation().tools().carriedLoad();
        QVERIFY(carried.has_value());
        const double left = carried->totalPigment();
        QVERIFY(left > 0.0);
        QVERIFY(left < carried->pigmentCapacity()); // ran partly dry over the stroke
        // The tool state round-trips the carried load exactly.
        const input::SessionCommand st = SessionReplayer::toolState(rr.simulation(), 0);
        rr.simulation().tools().reloadBrush();
        QVERIFY(!rr.simulation().tools().carriedLoad());
        QString why;
        QVERIFY2(SessionReplayer::applyToolState(rr.simulation(), st.args, &why), qPrintable(why));
        QCOMPARE(rr.simulation().tools().carriedLoad()->totalPigment(), left);
        QVERIFY(rr.simulation().tools().keepBrushLoad());
        // Clean: the next stroke lays water, no pigment, but picks pigment up from the wet stroke.
        rr.simulation().tools().cleanBrush();
        QVERIFY(rr.simulation().tools().cleanNext());
        QVERIFY(!rr.simulation().tools().carriedLoad());
        // Another layer drops what the brush carried (its pigment slots are the old layer's).
        rr.simulation().tools().setCarried(*carried, false);
        rr.simulation().setActiveLayer(rr.simulation().activeLayer() == 0 ? 1 : 0);
        QVERIFY(!rr.simulation().tools().carriedLoad());
    }

    // A brush that keeps its load and passes through a flood fills up to its capacity, no
    // further, and the tool state of that brush replays (it used to hold more than its
    // capacity, and applyToolState refused the recording).
    void floodedBrushLoadRoundTrips()
    {
        sim::CanvasState flood(64, 48, 4);
        for (int c : {int(sim::Channel::Water)})
            flood.grid().fill(c, 3.0f);
        const QString text = QString::fromLatin1(CanvasCodec::encode(flood).toBase64());
        SessionBuilder b;
        for (int layer : {0, 1})
            b.command(QStringLiteral("canvas.load"),
                      {{QStringLiteral("layer"), layer}, {QStringLiteral("data"), text}});
        b.command(QStringLiteral("tool.settings"), {{QStringLiteral("tool"), QStringLiteral("brush")},
                                                    {QStringLiteral("load"), 0.5},
                                                    {QStringLiteral("size"), 3.0},
                                                    {QStringLiteral("pigment"), 1}});
        b.command(QStringLiteral("brush.keep"), {{QStringLiteral("on"), true}});
        b.stroke(2, 6, 14, 6, 30);
        b.stroke(2, 8, 14, 8, 30);
        auto q = SessionReplayer::createProject(b.header(), 1.0, nullptr);
        QVERIFY(q);
        SessionReplayer rr(*q, firstShot(*q).id, 0);
        input::SessionPlayer player;
        player.setSink(&rr);
        player.setEvents(b.events());
        player.playAll();
        QVERIFY2(!rr.hasError(), qPrintable(rr.error()));
        const auto carried = rr.simulation().tools().carriedLoad();
        QVERIFY(carried.has_value());
        qInfo("brush water after the flood: %.4f of %.4f mm^3", carried->water(), carried->capacity());
        QVERIFY(carried->water() <= carried->capacity());
        QVERIFY(carried->water() > 0.9 * carried->capacity()); // it did fill up
        const input::SessionCommand st = SessionReplayer::toolState(rr.simulation(), 0);
        rr.simulation().tools().reloadBrush();
        QString why;
        QVERIFY2(SessionReplayer::applyToolState(rr.simulation(), st.args, &why), qPrintable(why));
        QVERIFY(rr.simulation().tools().carriedLoad().has_value());
        QCOMPARE(rr.simulation().tools().carriedLoad()->water(), carried->water());
    }

    void badCommandsNameTheProblem_data()
    {
        QTest::addColumn<QString>("type");
        QTest::addColumn<QJsonObject>("args");
        QTest::addColumn<QString>("error");
        QTest::newRow("unknown") << QStringLiteral("paint.magic") << QJsonObject{} << QStringLiteral("command 'paint.magic' at 0.001 s: unknown command");
        QTest::newRow("tool") << QStringLiteral("tool.select") << QJsonObject{{QStringLiteral("tool"), QStringLiteral("chisel")}}
                              << QStringLiteral("command 'tool.select' at 0.001 s: unknown tool 'chisel'");
        QTest::newRow("layer") << QStringLiteral("layer.select") << QJsonObject{{QStringLiteral("index"), 5}}
                               << QStringLiteral("command 'layer.select' at 0.001 s: layer 5 does not exist (the shot has 2)");
        QTest::newRow("dt")
            << QStringLiteral("sim.step") << QJsonObject{{QStringLiteral("dt"), 100}}
            << QStringLiteral("command 'sim.step' at 0.001 s: argument 'dt' is 100, not a number in 0..10");
        QTest::newRow("size") << QStringLiteral("tool.settings") << QJsonObject{{QStringLiteral("tool"), QStringLiteral("brush")}, {QStringLiteral("size"), -3}}
                              << QStringLiteral("command 'tool.settings' at 0.001 s: tool size -3 is outside 0.05..500 mm");
        QTest::newRow("canvas base64") << QStringLiteral("canvas.load") << QJsonObject{{QStringLiteral("layer"), 0}, {QStringLiteral("data"), QStringLiteral("!!")}}
                                       << QStringLiteral("command 'canvas.load' at 0.001 s: the data is not base64");
        QTest::newRow("canvas damaged") << QStringLiteral("canvas.load") << QJsonObject{{QStringLiteral("layer"), 0}, {QStringLiteral("data"), QStringLiteral("AAAA")}}
                                        << QStringLiteral("command 'canvas.load' at 0.001 s: the canvas data is not a zstd frame");
        QTest::newRow("canvas size")
            << QStringLiteral("canvas.load")
            << QJsonObject{{QStringLiteral("layer"), 1},
                           {QStringLiteral("data"), QString::fromLatin1(CanvasCodec::encode(sim::CanvasState(32, 48, 4)).toBase64())}}
            << QStringLiteral("command 'canvas.load' at 0.001 s: the canvas data is 32x48 cells; the canvas is 64x48");
        QTest::newRow("parts") << QStringLiteral("canvas.load") << QJsonObject{{QStringLiteral("layer"), 0}, {QStringLiteral("data"), QStringLiteral("@parts")}}
                               << QStringLiteral("command 'canvas.load' at 0.001 s: '@parts' with no data.part before it");
        QTest::newRow("frame delete") << QStringLiteral("frame.delete") << QJsonObject{{QStringLiteral("index"), 0}}
                                      << QStringLiteral("command 'frame.delete' at 0.001 s: frame 0 cannot be deleted (the shot has 1)");
        QTest::newRow("layer move") << QStringLiteral("layer.move") << QJsonObject{{QStringLiteral("from"), 0}, {QStringLiteral("to"), 2}}
                                    << QStringLiteral("command 'layer.move' at 0.001 s: layer move 0 -> 2 is outside 0..1");
        QTest::newRow("slots") << QStringLiteral("layer.set") << QJsonObject{{QStringLiteral("index"), 0}, {QStringLiteral("pigment_slots"), QJsonArray{999}}}
                               << QStringLiteral("command 'layer.set' at 0.001 s: pigment slot names palette entry 999, which does not exist");
        QTest::newRow("brush") << QStringLiteral("brush.select") << QJsonObject{{QStringLiteral("index"), 7}}
                               << QStringLiteral("command 'brush.select' at 0.001 s: brush 7 does not exist (there are 7)");
        QTest::newRow("paper") << QStringLiteral("paper.set") << QJsonObject{{QStringLiteral("substrate"), QStringLiteral("vellum")}}
                               << QStringLiteral("command 'paper.set' at 0.001 s: unknown substrate 'vellum'");
    }
    // A header setting that is present must have its type: a mistyped one is refused, not
    // replaced by its default (or rounded, or wrapped around).
    void mistypedHeaderSettingsAreRefused_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("error");
        QTest::newRow("fps text") << QStringLiteral("fps") << QJsonValue(QStringLiteral("twelve"))
                                  << QStringLiteral("the session's setting 'fps' is not a number");
        QTest::newRow("fps null") << QStringLiteral("fps") << QJsonValue(QJsonValue::Null)
                                  << QStringLiteral("the session's setting 'fps' is not a number");
        QTest::newRow("fps zero") << QStringLiteral("fps") << QJsonValue(0)
                                  << QStringLiteral("the session's frame rate 0 is outside 0.001..1000");
        QTest::newRow("seed negative")
            << QStringLiteral("paper_seed") << QJsonValue(-7)
            << QStringLiteral(
                   "the session's setting 'paper_seed' is -7, not a whole number in 0..4294967295");
        QTest::newRow("seed fractional")
            << QStringLiteral("paper_seed") << QJsonValue(7.5)
            << QStringLiteral(
                   "the session's setting 'paper_seed' is 7.5, not a whole number in 0..4294967295");
        QTest::newRow("substrate number") << QStringLiteral("substrate") << QJsonValue(5)
                                          << QStringLiteral("the session's setting 'substrate' is not text");
        QTest::newRow("name number") << QStringLiteral("name") << QJsonValue(42)
                                     << QStringLiteral("the session's setting 'name' is not text");
        QTest::newRow("layers text") << QStringLiteral("layers") << QJsonValue(QStringLiteral("two"))
                                     << QStringLiteral("the session's setting 'layers' is not a number");
        QTest::newRow("layers zero")
            << QStringLiteral("layers") << QJsonValue(0)
            << QStringLiteral("the session's setting 'layers' is 0, not a whole number in 1..256");
        QTest::newRow("slots fractional")
            << QStringLiteral("pigment_slots") << QJsonValue(2.5)
            << QStringLiteral("the session's setting 'pigment_slots' is 2.5, not a whole number in 0..16");
        QTest::newRow("paused text") << QStringLiteral("drying_paused") << QJsonValue(QStringLiteral("yes"))
                                     << QStringLiteral(
                                            "the session's setting 'drying_paused' is not true or false");
        QTest::newRow("drying speed text")
            << QStringLiteral("drying_speed") << QJsonValue(QStringLiteral("fast"))
            << QStringLiteral("the session's setting 'drying_speed' is not a number");
        QTest::newRow("media not a list")
            << QStringLiteral("media") << QJsonValue(QStringLiteral("watercolour"))
            << QStringLiteral("the session's setting 'media' is not a list");
        QTest::newRow("media entry") << QStringLiteral("media") << QJsonValue(QJsonArray{1})
                                     << QStringLiteral(
                                            "the session's setting 'media' holds an entry that is not text");
        QTest::newRow("names entry")
            << QStringLiteral("layer_names") << QJsonValue(QJsonArray{QStringLiteral("Sky"), true})
            << QStringLiteral("the session's setting 'layer_names' holds an entry that is not text");
        // One entry per layer (2 here): a longer list was ignored past the last layer, unknown
        // media included.
        QTest::newRow("media longer")
            << QStringLiteral("media")
            << QJsonValue(QJsonArray{QStringLiteral("watercolour"), QStringLiteral("gouache"),
                                     QStringLiteral("bogus")})
            << QStringLiteral("the session's setting 'media' has length 3, not the 2 of 'layers'");
        QTest::newRow("media shorter")
            << QStringLiteral("media") << QJsonValue(QJsonArray{QStringLiteral("gouache")})
            << QStringLiteral("the session's setting 'media' has length 1, not the 2 of 'layers'");
        QTest::newRow("names longer")
            << QStringLiteral("layer_names")
            << QJsonValue(QJsonArray{QStringLiteral("Sky"), QStringLiteral("Sea"), QStringLiteral("Sand")})
            << QStringLiteral("the session's setting 'layer_names' has length 3, not the 2 of 'layers'");
        QTest::newRow("seed huge")
            << QStringLiteral("paper_seed") << QJsonValue(4294967296.0)
            << QStringLiteral(
                   "the session's setting 'paper_seed' is 4294967296, not a whole number in 0..4294967295");
        QTest::newRow("drying speed huge") // was converted to a float before its range was checked
            << QStringLiteral("drying_speed") << QJsonValue(1e300)
            << QStringLiteral("the session's drying speed 1e+300 is outside 0..100");
    }
    void mistypedHeaderSettingsAreRefused()
    {
        QFETCH(QString, key);
        QFETCH(QJsonValue, value);
        QFETCH(QString, error);
        SessionBuilder b;
        input::SessionHeader h = b.header();
        QString err;
        QVERIFY(SessionReplayer::createProject(h, 1.0, &err)); // the builder's header is sound
        h.settings.insert(key, value);
        QVERIFY(!SessionReplayer::createProject(h, 1.0, &err));
        QCOMPARE(err, error);
    }

    void mistypedToolSettingsAreRefused_data()
    {
        QTest::addColumn<QJsonObject>("args");
        QTest::addColumn<QString>("error");
        const QJsonObject brush{{QStringLiteral("tool"), QStringLiteral("brush")}};
        auto with = [&](const char* key, const QJsonValue& v) {
            QJsonObject o = brush;
            o.insert(QLatin1String(key), v);
            return o;
        };
        QTest::newRow("size text")
            << with("size", QStringLiteral("big"))
            << QStringLiteral("command 'tool.settings' at 0.001 s: argument 'size' is \"big\", not a number");
        QTest::newRow("load list")
            << with("load", QJsonArray{1})
            << QStringLiteral("command 'tool.settings' at 0.001 s: argument 'load' is [1], not a number");
        QTest::newRow("pigment fractional")
            << with("pigment", 1.5)
            << QStringLiteral(
                   "command 'tool.settings' at 0.001 s: argument 'pigment' is 1.5, not a whole number");
        QTest::newRow("tool number")
            << QJsonObject{{QStringLiteral("tool"), 3}}
            << QStringLiteral("command 'tool.settings' at 0.001 s: argument 'tool' is 3, not text");
    }
    void mistypedToolSettingsAreRefused()
    {
        QFETCH(QJsonObject, args);
        QFETCH(QString, error);
        SessionBuilder b;
        b.command(QStringLiteral("tool.settings"), args);
        QString err;
        QVERIFY(!replay(b.header(), b.events(), &err));
        QCOMPARE(err, error);
    }

    // A tool state that holds a pigment the palette lacks (the GUI keeps the index of a pigment
    // added and undone again, and paints clear water with it) replays as it painted.
    void toolStateKeepsAPigmentThePaletteLacks()
    {
        SessionBuilder b;
        b.command(QStringLiteral("tool.state"),
                  {{QStringLiteral("active"), QStringLiteral("brush")},
                   {QStringLiteral("tools"),
                    QJsonObject{{QStringLiteral("brush"), QJsonObject{{QStringLiteral("pigment"), 200}}}}}});
        QString err;
        QVERIFY2(replay(b.header(), b.events(), &err), qPrintable(err));
    }

    // tool.state sets every tool's settings as tool.settings does, with the same checks.
    void toolStateChecksTheSettingsAsToolSettings_data()
    {
        QTest::addColumn<QJsonObject>("brush");
        QTest::addColumn<QString>("error");
        QTest::newRow("size text")
            << QJsonObject{{QStringLiteral("size"), QStringLiteral("big")}}
            << QStringLiteral(
                   "command 'tool.state' at 0.001 s: tool.state: the settings of tool 'brush': argument "
                   "'size' is \"big\", not a number");
    }
    void toolStateChecksTheSettingsAsToolSettings()
    {
        QFETCH(QJsonObject, brush);
        QFETCH(QString, error);
        SessionBuilder b;
        b.command(QStringLiteral("tool.state"),
                  {{QStringLiteral("active"), QStringLiteral("brush")},
                   {QStringLiteral("tools"), QJsonObject{{QStringLiteral("brush"), brush}}}});
        QString err;
        QVERIFY(!replay(b.header(), b.events(), &err));
        QCOMPARE(err, error);
        // The same settings through tool.settings: refused too (the check tool.state lacked).
        SessionBuilder settings;
        QJsonObject args = brush;
        args.insert(QStringLiteral("tool"), QStringLiteral("brush"));
        settings.command(QStringLiteral("tool.settings"), args);
        QVERIFY(!replay(settings.header(), settings.events(), &err));
    }

    // A command argument of the wrong type, a fractional whole number or one out of range is
    // refused with its value as the file has it, never replaced by a default, rounded, wrapped
    // around or converted out of range.
    void mistypedCommandArgumentsAreRefused_data()
    {
        QTest::addColumn<QString>("type");
        QTest::addColumn<QJsonObject>("args");
        QTest::addColumn<QString>("error");
        const QString glass = QStringLiteral("glass");
        auto row = [](const char* name, const char* type, const QJsonObject& args, const char* error) {
            QTest::newRow(name) << QString::fromLatin1(type) << args
                                << QStringLiteral("command '%1' at 0.001 s: %2")
                                       .arg(QLatin1String(type), QString::fromUtf8(error));
        };
        auto layer0 = [](const char* key, const QJsonValue& v) {
            return QJsonObject{{QStringLiteral("index"), 0}, {QLatin1String(key), v}};
        };
        auto paper = [&](const QJsonValue& seed) {
            return QJsonObject{{QStringLiteral("substrate"), glass}, {QStringLiteral("seed"), seed}};
        };
        row("seed negative", "paper.set", paper(-1),
            "argument 'seed' is -1, not a whole number in 0..4294967295");
        row("seed huge", "paper.set", paper(1e300),
            "argument 'seed' is 1e+300, not a whole number in 0..4294967295");
        row("seed above 32 bits", "paper.set", paper(4294967296.0),
            "argument 'seed' is 4294967296, not a whole number in 0..4294967295");
        row("seed text", "paper.set", paper(QStringLiteral("abc")),
            "argument 'seed' is \"abc\", not a whole number in 0..4294967295");
        row("seed fractional", "paper.set", paper(1.5),
            "argument 'seed' is 1.5, not a whole number in 0..4294967295");
        row("substrate missing", "paper.set", QJsonObject{{QStringLiteral("seed"), 3}},
            "argument 'substrate' is missing");
        row("visible text", "layer.set", layer0("visible", QStringLiteral("no")),
            "argument 'visible' is \"no\", not true or false");
        row("locked number", "layer.set", layer0("locked", 1), "argument 'locked' is 1, not true or false");
        row("mask_clear object", "layer.set", layer0("mask_clear", QJsonObject{{QStringLiteral("a"), 1}}),
            "argument 'mask_clear' is {\"a\":1}, not true or false");
        row("name number", "layer.set", layer0("name", 5), "argument 'name' is 5, not text");
        row("medium number", "layer.set", layer0("medium", 2), "argument 'medium' is 2, not text");
        row("opacity text", "layer.set", layer0("opacity", QStringLiteral("x")),
            "argument 'opacity' is \"x\", not a number in 0..1");
        row("opacity huge", "layer.set", layer0("opacity", 1e300),
            "argument 'opacity' is 1e+300, not a number in 0..1");
        row("opacity above 1", "layer.set", layer0("opacity", 1.5),
            "argument 'opacity' is 1.5, not a number in 0..1");
        row("layer drying huge", "layer.set", layer0("drying_speed", -1e300),
            "argument 'drying_speed' is -1e+300, not a number in 0..100");
        row("slots not a list", "layer.set", layer0("pigment_slots", QStringLiteral("all")),
            "argument 'pigment_slots' is \"all\", not a list");
        row("slot text", "layer.set", layer0("pigment_slots", QJsonArray{1, QStringLiteral("a")}),
            "argument 'pigment_slots' holds \"a\", not a whole number");
        row("slot fractional", "layer.set", layer0("pigment_slots", QJsonArray{1.5}),
            "argument 'pigment_slots' holds 1.5, not a whole number");
        row("layer index missing", "layer.set", QJsonObject{{QStringLiteral("visible"), false}},
            "argument 'index' is missing");
        row("layer index fractional", "layer.set", QJsonObject{{QStringLiteral("index"), 0.5}},
            "argument 'index' is 0.5, not a whole number");
        row("layer index text", "layer.select", QJsonObject{{QStringLiteral("index"), QStringLiteral("1")}},
            "argument 'index' is \"1\", not a whole number");
        row("layer index beyond int", "layer.select", QJsonObject{{QStringLiteral("index"), 1e10}},
            "argument 'index' is 10000000000, not a whole number in -2147483648..2147483647");
        row("layer add name", "layer.add", QJsonObject{{QStringLiteral("name"), true}},
            "argument 'name' is true, not text");
        row("layer add index", "layer.add", QJsonObject{{QStringLiteral("index"), 1.5}},
            "argument 'index' is 1.5, not a whole number");
        row("layer remove missing", "layer.remove", QJsonObject{}, "argument 'index' is missing");
        row("layer move to", "layer.move",
            QJsonObject{{QStringLiteral("from"), 0}, {QStringLiteral("to"), 0.5}},
            "argument 'to' is 0.5, not a whole number");
        row("frame new index", "frame.new", QJsonObject{{QStringLiteral("index"), 0.5}},
            "argument 'index' is 0.5, not a whole number");
        row("frame new blank", "frame.new", QJsonObject{{QStringLiteral("blank"), QStringLiteral("yes")}},
            "argument 'blank' is \"yes\", not true or false");
        row("frame select", "frame.select", QJsonObject{{QStringLiteral("index"), QJsonValue::Null}},
            "argument 'index' is null, not a whole number");
        row("frame move", "frame.move", QJsonObject{{QStringLiteral("from"), 0}}, "argument 'to' is missing");
        row("hold fractional", "frame.hold", QJsonObject{{QStringLiteral("hold"), 2.5}},
            "argument 'hold' is 2.5, not a whole number in 1..1000");
        row("hold huge", "frame.hold", QJsonObject{{QStringLiteral("hold"), 1e300}},
            "argument 'hold' is 1e+300, not a whole number in 1..1000");
        row("hold missing", "frame.hold", QJsonObject{}, "argument 'hold' is missing");
        row("key text", "frame.key", QJsonObject{{QStringLiteral("key"), QStringLiteral("no")}},
            "argument 'key' is \"no\", not true or false");
        row("label number", "frame.key", QJsonObject{{QStringLiteral("label"), 3}},
            "argument 'label' is 3, not text");
        row("count fractional", "sim.step",
            QJsonObject{{QStringLiteral("dt"), 0.01}, {QStringLiteral("count"), 2.5}},
            "argument 'count' is 2.5, not a whole number in 1..100000");
        row("count zero", "sim.step", QJsonObject{{QStringLiteral("dt"), 0.01}, {QStringLiteral("count"), 0}},
            "argument 'count' is 0, not a whole number in 1..100000");
        row("dt missing", "sim.step", QJsonObject{{QStringLiteral("count"), 2}}, "argument 'dt' is missing");
        row("dt text", "sim.step", QJsonObject{{QStringLiteral("dt"), QStringLiteral("0.1")}},
            "argument 'dt' is \"0.1\", not a number in 0..10");
        row("drying speed huge", "drying.set", QJsonObject{{QStringLiteral("speed"), 1e300}},
            "argument 'speed' is 1e+300, not a number in 0..100");
        row("drying paused text", "drying.set", QJsonObject{{QStringLiteral("paused"), QStringLiteral("no")}},
            "argument 'paused' is \"no\", not true or false");
        row("dry layer", "dry.now", QJsonObject{{QStringLiteral("layer"), 0.5}},
            "argument 'layer' is 0.5, not a whole number");
        row("tool number", "tool.select", QJsonObject{{QStringLiteral("tool"), 5}},
            "argument 'tool' is 5, not text");
        row("tool missing", "tool.select", QJsonObject{}, "argument 'tool' is missing");
        row("tool state layer", "tool.state",
            QJsonObject{{QStringLiteral("active"), QStringLiteral("brush")}, {QStringLiteral("layer"), 0.5}},
            "tool.state: argument 'layer' is 0.5, not a whole number");
        row("tool state tools", "tool.state",
            QJsonObject{{QStringLiteral("active"), QStringLiteral("brush")},
                        {QStringLiteral("tools"), QJsonArray{}}},
            "tool.state: argument 'tools' is [], not an object");
        row("tool state keep", "tool.state",
            QJsonObject{{QStringLiteral("active"), QStringLiteral("brush")},
                        {QStringLiteral("keep_load"), 1}},
            "tool.state: argument 'keep_load' is 1, not true or false");
        row("brush index", "brush.select", QJsonObject{{QStringLiteral("index"), 0.5}},
            "argument 'index' is 0.5, not a whole number");
        row("brush keep", "brush.keep", QJsonObject{{QStringLiteral("on"), QStringLiteral("on")}},
            "argument 'on' is \"on\", not true or false");
        row("presets missing", "brush.presets", QJsonObject{}, "argument 'presets' is missing");
        row("palette object", "palette.set", QJsonObject{{QStringLiteral("palette"), QJsonObject{}}},
            "argument 'palette' is {}, not a list");
        row("data number", "data.part", QJsonObject{{QStringLiteral("data"), 5}},
            "argument 'data' is 5, not text");
        row("canvas layer text", "canvas.load",
            QJsonObject{{QStringLiteral("layer"), QStringLiteral("0")},
                        {QStringLiteral("data"), QStringLiteral("AAAA")}},
            "argument 'layer' is \"0\", not a whole number");
        QTest::newRow("long value cut")
            << QStringLiteral("layer.set") << layer0("name", QJsonArray{QString(100, QLatin1Char('x'))})
            << QStringLiteral("command 'layer.set' at 0.001 s: argument 'name' is [\"%1..., not text")
                   .arg(QString(55, QLatin1Char('x')));
    }
    void mistypedCommandArgumentsAreRefused()
    {
        QFETCH(QString, type);
        QFETCH(QJsonObject, args);
        QFETCH(QString, error);
        SessionBuilder b;
        b.command(type, args);
        QString err;
        QVERIFY(!replay(b.header(), b.events(), &err));
        QCOMPARE(err, error);
    }

    // The seed a paper.set names is the project's, all 32 bits of it.
    void paperSeedIsTakenWhole()
    {
        SessionBuilder b;
        b.command(QStringLiteral("paper.set"), {{QStringLiteral("substrate"), QStringLiteral("glass")},
                                                {QStringLiteral("seed"), 4294967295.0}});
        QString err;
        const auto p = replay(b.header(), b.events(), &err);
        QVERIFY2(p, qPrintable(err));
        QCOMPARE(p->settings().paperSeed, std::uint32_t(4294967295u));
    }

    void badCommandsNameTheProblem()
    {
        QFETCH(QString, type);
        QFETCH(QJsonObject, args);
        QFETCH(QString, error);
        SessionBuilder b;
        b.command(type, args);
        QString err;
        QVERIFY(!replay(b.header(), b.events(), &err));
        QCOMPARE(err, error);
    }
};

QTEST_MAIN(TestReplay)
#include "tst_replay.moc"

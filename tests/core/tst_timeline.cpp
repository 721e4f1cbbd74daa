// The timeline's core: onion-skin selection and composition against expected pixels,
// flipbook timing with a fake clock, keyframed guide interpolation and its undo.
#include "TestUtil.h"

#include <core/Flipbook.h>
#include <core/Guide.h>
#include <core/OnionSkin.h>
#include <core/commands/FrameCommands.h>
#include <core/commands/StructureCommands.h>

#include <QScopeGuard>
#include <QTranslator>
#include <QtTest>

#include <stdexcept>

using namespace ug;
using namespace ug::core;

namespace {
sim::Image solid(int w, int h, float r, float g, float b)
{
    sim::Image img;
    img.width = w;
    img.height = h;
    img.channels = 3;
    img.pixels.assign(std::size_t(w) * std::size_t(h) * 3, 0.f);
    for (std::size_t i = 0; i < std::size_t(w) * std::size_t(h); ++i) {
        img.pixels[i * 3] = r;
        img.pixels[i * 3 + 1] = g;
        img.pixels[i * 3 + 2] = b;
    }
    return img;
}
// Translates every text of `context` as «text»: a message whose every part went through
// translation is then made of «...» parts only.
class MarkingTranslator final : public QTranslator
{
public:
    explicit MarkingTranslator(const char* context) : m_context(context) {}
    bool isEmpty() const override { return false; }
    QString translate(const char* context, const char* source, const char*, int) const override
    {
        if (qstrcmp(context, m_context) != 0)
            return {};
        return QStringLiteral("\u00ab%1\u00bb").arg(QString::fromUtf8(source));
    }

private:
    const char* m_context;
};
} // namespace

class TestTimeline : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void onionPicksNeighbours_data()
    {
        QTest::addColumn<int>("current");
        QTest::addColumn<int>("before");
        QTest::addColumn<int>("after");
        QTest::addColumn<int>("step");
        QTest::addColumn<bool>("keysOnly");
        QTest::addColumn<QList<int>>("expected");
        QTest::newRow("2 and 1") << 5 << 2 << 1 << 1 << false << QList<int>{4, 3, 6};
        QTest::newRow("clipped at start") << 1 << 3 << 0 << 1 << false << QList<int>{0};
        QTest::newRow("step 2") << 6 << 2 << 2 << 2 << false << QList<int>{4, 2, 8};
        QTest::newRow("keys only") << 5 << 2 << 2 << 1 << true << QList<int>{3, 0, 7};
        QTest::newRow("ten each way") << 4 << 10 << 10 << 1 << false << QList<int>{3, 2, 1, 0, 5, 6, 7, 8, 9};
    }
    void onionPicksNeighbours()
    {
        QFETCH(int, current);
        QFETCH(int, before);
        QFETCH(int, after);
        QFETCH(int, step);
        QFETCH(bool, keysOnly);
        QFETCH(QList<int>, expected);
        auto p = test::makeProject(64, 64, 10, 1, false);
        Shot shot = p->scenes()[0].shots[0];
        for (int k : {0, 3, 7})
            shot.frames[std::size_t(k)].isKey = true;
        OnionSkinSettings s;
        s.enabled = true;
        s.before = before;
        s.after = after;
        s.step = step;
        s.keysOnly = keysOnly;
        s.opacity = 0.8f;
        s.falloff = 0.5f;
        QList<int> got;
        for (const OnionFrame& f : OnionSkin::frames(shot, current, s))
            got << f.frame;
        QCOMPARE(got, expected);
        const auto fs = OnionSkin::frames(shot, current, s);
        if (fs.size() >= 2 && fs[1].offset < 0) {
            QCOMPARE(fs[0].opacity, 0.8f);
            QCOMPARE(fs[1].opacity, 0.4f); // falloff per further neighbour
            QVERIFY(fs[0].tint == s.pastTint);
        }
    }

    void onionComposesExpectedPixels()
    {
        OnionSkinSettings s;
        s.enabled = true;
        s.pastTint = {1.f, 0.f, 0.f};
        s.futureTint = {0.f, 0.f, 1.f};
        // A neighbour half-dark (density 0.5) at opacity 0.8 under a live pixel of 0.9 grey:
        // under multiplies the live colour by 1 - a + a*tint, a = 0.8 * 0.5.
        sim::Image live = solid(2, 1, 0.9f, 0.9f, 0.9f);
        const sim::Image past = solid(2, 1, 0.5f, 0.5f, 0.5f);
        OnionFrame f{0, -1, 0.8f, s.pastTint};
        OnionSkin::compose(live, {{&past, f}}, s);
        QCOMPARE(live.at(0, 0, 0), 0.9f);
        QVERIFY(qAbs(live.at(0, 0, 1) - 0.9f * 0.6f) < 1e-6f);
        QVERIFY(qAbs(live.at(1, 0, 2) - 0.9f * 0.6f) < 1e-6f);
        // Over blends towards the tinted backdrop instead.
        s.over = true;
        sim::Image live2 = solid(1, 1, 0.2f, 0.2f, 0.2f);
        const sim::Image future = solid(1, 1, 0.f, 0.f, 0.f); // density 1
        OnionSkin::compose(live2, {{&future, OnionFrame{1, 1, 0.5f, s.futureTint}}}, s);
        QVERIFY(qAbs(live2.at(0, 0, 0) - 0.1f) < 1e-6f);
        QVERIFY(qAbs(live2.at(0, 0, 2) - 0.6f) < 1e-6f);
        // An empty neighbour (backdrop white) changes nothing.
        sim::Image live3 = solid(1, 1, 0.3f, 0.4f, 0.5f);
        const sim::Image blank = solid(1, 1, 1.f, 1.f, 1.f);
        OnionSkin::compose(live3, {{&blank, f}}, s);
        QCOMPARE(live3.at(0, 0, 1), 0.4f);
        // Over, the nearest neighbour lies on top of the farther ones, whatever the list's order
        // (frames() lists the nearest first): the farthest is blended first.
        const sim::Image dark = solid(1, 1, 0.f, 0.f, 0.f);
        const OnionFrame near{4, -1, 0.5f, s.pastTint}, far{3, -2, 0.5f, {0.f, 1.f, 0.f}};
        for (const bool nearFirst : {true, false}) {
            sim::Image px = solid(1, 1, 0.2f, 0.2f, 0.2f);
            if (nearFirst)
                OnionSkin::compose(px, {{&dark, near}, {&dark, far}}, s);
            else
                OnionSkin::compose(px, {{&dark, far}, {&dark, near}}, s);
            // far: 0.2 -> (0.1, 0.6, 0.1); then near (red): (0.55, 0.3, 0.05)
            QVERIFY2(qAbs(px.at(0, 0, 0) - 0.55f) < 1e-6f,
                     nearFirst ? "near listed first" : "far listed first");
            QVERIFY(qAbs(px.at(0, 0, 1) - 0.3f) < 1e-6f);
            QVERIFY(qAbs(px.at(0, 0, 2) - 0.05f) < 1e-6f);
        }
    }

    void onionSettingsAreChecked()
    {
        OnionSkinSettings s;
        s.before = 11;
        QCOMPARE(s.validate(), QStringLiteral("onion skin frames before 11 is outside 0..10"));
        s.before = 2;
        s.step = 0;
        QCOMPARE(s.validate(), QStringLiteral("onion skin step 0 is outside 1..100"));
    }

    // The field a message names is translated with the sentence around it.
    void onionSettingsErrorsAreTranslated()
    {
        MarkingTranslator marks("ug::core::OnionSkin");
        QCoreApplication::installTranslator(&marks);
        auto remove = qScopeGuard([&] { QCoreApplication::removeTranslator(&marks); });
        OnionSkinSettings s;
        s.before = 11;
        QCOMPARE(s.validate(),
                 QStringLiteral("\u00abonion skin \u00abframes before\u00bb 11 is outside 0..10\u00bb"));
        s.before = 2;
        s.opacity = 2.f;
        QCOMPARE(s.validate(),
                 QStringLiteral("\u00abonion skin \u00abopacity\u00bb 2 is outside 0..1\u00bb"));
    }

    // A frame edit that is refused says why in the user's language (it is shown after
    // "No new frame: ").
    void frameCommandRefusalsAreTranslated()
    {
        auto p = test::makeProject(64, 64, 2, 1, false);
        const Shot& shot = p->scenes()[0].shots[0];
        MarkingTranslator marks("ug::core::Commands");
        QCoreApplication::installTranslator(&marks);
        auto remove = qScopeGuard([&] { QCoreApplication::removeTranslator(&marks); });
        auto refusal = [](auto&& make) -> QString {
            try {
                make();
            } catch (const std::invalid_argument& e) {
                return QString::fromUtf8(e.what());
            }
            return QStringLiteral("(not refused)");
        };
        QCOMPARE(refusal([&] { InsertFrameCommand(p.get(), shot.id, 5, InsertFrameCommand::Blank); }),
                 QStringLiteral("\u00abframe index 5 is outside 0..2\u00bb"));
        QCOMPARE(
            refusal([&] { InsertFrameCommand(p.get(), shot.id, 0, InsertFrameCommand::CopyOf, 999999); }),
            QStringLiteral("\u00abno frame with id 999999\u00bb"));
        QCOMPARE(refusal([&] { InsertFrameCommand(p.get(), 999999, 0, InsertFrameCommand::Blank); }),
                 QStringLiteral("\u00abno shot with id 999999\u00bb"));
        QCOMPARE(refusal([&] { SetFrameMetaCommand(p.get(), shot.id, shot.frames[0].id, 0, false, {}); }),
                 QStringLiteral("\u00abhold 0 is outside 1..1000\u00bb"));
    }

    // A frame meta edit is named after what it changes: a key's label is not its hold.
    void frameMetaCommandIsNamedByWhatChanges()
    {
        auto p = test::makeProject(64, 64, 2, 1, false);
        const Shot& shot = p->scenes()[0].shots[0];
        const Id f = shot.frames[0].id;
        p->setFrameMeta(shot.id, f, 1, true, QStringLiteral("wing up"));
        QCOMPARE(SetFrameMetaCommand(p.get(), shot.id, f, 1, true, QStringLiteral("wing down")).text(),
                 QStringLiteral("Change key label"));
        QCOMPARE(SetFrameMetaCommand(p.get(), shot.id, f, 3, true, QStringLiteral("wing up")).text(),
                 QStringLiteral("Change frame hold"));
        QCOMPARE(SetFrameMetaCommand(p.get(), shot.id, f, 3, true, QStringLiteral("wing down")).text(),
                 QStringLiteral("Change frame"));
        QCOMPARE(SetFrameMetaCommand(p.get(), shot.id, f, 1, false, QStringLiteral("wing up")).text(),
                 QStringLiteral("Unmark key"));
        QCOMPARE(SetFrameMetaCommand(p.get(), shot.id, shot.frames[1].id, 1, true, {}).text(),
                 QStringLiteral("Mark key"));
    }

    void flipbookTiming_data()
    {
        QTest::addColumn<int>("mode");
        QTest::addColumn<QList<int>>("frames"); // frame due at t = k/24 s + 1 ms
        QTest::newRow("once") << int(Flipbook::Mode::Once) << QList<int>{1, 2, 3, 4, -1, -1};
        QTest::newRow("loop") << int(Flipbook::Mode::Loop) << QList<int>{1, 2, 3, 4, 1, 2};
        QTest::newRow("ping-pong") << int(Flipbook::Mode::PingPong) << QList<int>{1, 2, 3, 4, 3, 2, 1, 2};
    }
    void flipbookTiming()
    {
        QFETCH(int, mode);
        QFETCH(QList<int>, frames);
        Flipbook fb(24.0, 1, 4, Flipbook::Mode(mode));
        QList<int> got;
        for (int k = 0; k < frames.size(); ++k)
            got << fb.frameAt(std::int64_t(k) * 1000000 / 24 + 1000);
        QCOMPARE(got, frames);
    }

    void flipbookCountsLateFramesWithAFakeClock()
    {
        Flipbook fb(24.0, 1, 48, Flipbook::Mode::Loop);
        std::int64_t now = 1'000'000;
        fb.start(now);
        // A 60 Hz display: every frame slot gets shown, none late.
        for (int i = 0; i < 120; ++i) {
            fb.present(now);
            now += 16667;
        }
        QCOMPARE(fb.lateFrames(), std::int64_t(0));
        QCOMPARE(fb.shownFrames(), std::int64_t(48)); // 2 s at 24 fps, each slot once
        // A stall of 200 ms drops the slots it covers: 200 ms * 24 fps = 4.8, 4 whole slots.
        now += 200000;
        fb.present(now);
        QCOMPARE(fb.lateFrames(), std::int64_t(4));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Flipbook(0.0, 1, 2, Flipbook::Mode::Loop));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Flipbook(24.0, 3, 2, Flipbook::Mode::Loop));
    }

    // Standing still for a frame (the player waiting for the cache) moves every later deadline:
    // the frame due when it stopped is due again, for its whole slot, and nothing is late.
    void flipbookDelayKeepsTheSlots()
    {
        Flipbook fb(24.0, 1, 4, Flipbook::Mode::Once);
        const std::int64_t slot = fb.deadlineUs(1), t0 = 5'000'000;
        fb.start(t0);
        QCOMPARE(fb.present(t0 + 10), 1);
        QCOMPARE(fb.dueAt(t0 + slot + 10), 2);
        QCOMPARE(fb.slotStartUs(t0 + slot + 10), t0 + slot);
        QCOMPARE(fb.shownFrames(), std::int64_t(1)); // dueAt shows nothing
        const std::int64_t stoodStill = 3 * slot + 500;
        fb.delay(stoodStill);
        fb.delay(-slot); // no time runs backwards
        const std::int64_t now = t0 + slot + 10 + stoodStill;
        QCOMPARE(fb.present(now), 2);
        QCOMPARE(fb.present(now + slot - 20), 2);
        QCOMPARE(fb.present(now + slot), 3);
        QCOMPARE(fb.lateFrames(), std::int64_t(0));
        QCOMPARE(fb.present(now + 3 * slot), -1);
    }

    void guideInterpolates()
    {
        Guide g;
        g.outline = {{1, 0}};
        g.setKey({10, {0, 0}, 0, 1, 1, GuideKey::Easing::Linear});
        g.setKey({20, {10, 20}, 90, 4, 0, GuideKey::Easing::Ease});
        g.setKey({30, {10, 20}, 90, 4, 1, GuideKey::Easing::Hold});
        g.setKey({40, {0, 0}, 0, 1, 1, GuideKey::Easing::Linear});
        // Held before the first key and after the last.
        QCOMPARE(g.evaluate(0).positionMm, QPointF(0, 0));
        QCOMPARE(g.evaluate(99).positionMm, QPointF(0, 0));
        // Linear halfway; scale geometric (1 -> 4 halfway is 2).
        const GuideKey mid = g.evaluate(15);
        QCOMPARE(mid.positionMm, QPointF(5, 10));
        QCOMPARE(mid.rotationDeg, 45.0);
        QCOMPARE(mid.scale, 2.0);
        QCOMPARE(mid.opacity, 0.5);
        // Ease: smoothstep, slower than linear near the keys, equal halfway.
        QVERIFY(qAbs(g.evaluate(25).opacity - 0.5) < 1e-12);
        QVERIFY(g.evaluate(22).opacity < 0.2);
        // Hold: stays until the next key.
        QCOMPARE(g.evaluate(39.9).positionMm, QPointF(10, 20));
        // Placement: rotate 90 and scale 2 of (1, 0) around the origin at (5, 10).
        const auto placed = g.placedOutline(mid);
        QVERIFY(qAbs(placed[0].x() - (5 + 2 * std::cos(M_PI / 4))) < 1e-9);
        // Replace a key at an existing frame.
        g.setKey({20, {1, 1}, 0, 1, 1, GuideKey::Easing::Linear});
        QCOMPARE(g.keys.size(), std::size_t(4));
        QVERIFY(g.removeKey(30));
        QCOMPARE(g.keys.size(), std::size_t(3));
    }

    void guidesRoundTripAndAreChecked()
    {
        Guide g;
        g.name = QStringLiteral("bird");
        g.kind = Guide::Kind::Reference;
        g.outline = {{0.5, -1.25}, {3, 4}};
        g.setKey({2, {3.5, 7.25}, 12.5, 1.5, 0.75, GuideKey::Easing::Ease});
        std::vector<Guide> back;
        QString err;
        QVERIFY(guidesFromJson(guidesToJson({g}), back, &err));
        QCOMPARE(back.size(), std::size_t(1));
        QVERIFY(back[0] == g);
        QVERIFY(!guidesFromJson(QByteArray(R"([{"name":"x","kind":"outline","keys":[{"frame":1,"scale":-2}]}])"), back, &err));
        QCOMPARE(err, QStringLiteral("guide 'x': scale -2 at frame 1 is outside 0..1000"));
        QVERIFY(!guidesFromJson(QByteArray(R"([{"name":"x","kind":"spline"}])"), back, &err));
        QCOMPARE(err, QStringLiteral("guide 'x' has unknown kind 'spline'"));
    }

    void guideEditsAreUndoable()
    {
        auto p = test::makeProject(64, 64, 3, 1, false);
        const Id shot = p->scenes()[0].shots[0].id;
        Guide g;
        g.name = QStringLiteral("path");
        g.setKey({0, {1, 1}, 0, 1, 1, GuideKey::Easing::Linear});
        p->undoStack()->push(new SetGuidesCommand(p.get(), shot, {g}, QStringLiteral("Add guide")));
        QCOMPARE(p->shot(shot)->guides.size(), std::size_t(1));
        p->undoStack()->undo();
        QVERIFY(p->shot(shot)->guides.empty());
        Guide bad = g;
        bad.keys[0].opacity = 3;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SetGuidesCommand(p.get(), shot, {bad}, {}));
    }

    void guideKeysFollowTheirFrames()
    {
        // Keys name frames by index: inserting, deleting or moving a frame moves them with
        // their drawings, and undo puts them back as they were.
        auto p = test::makeProject(64, 64, 5, 1, false);
        const Id shot = p->scenes()[0].shots[0].id;
        QUndoStack* stack = p->undoStack();
        auto frameAt = [&](int i) { return p->shot(shot)->frames[std::size_t(i)].id; };
        auto keys = [&] {
            QList<int> out;
            for (const GuideKey& k : p->shot(shot)->guides[0].keys)
                out << k.frame;
            return out;
        };
        auto poseOn = [&](Id frame) {
            return p->shot(shot)->guides[0].evaluate(p->frameIndex(shot, frame)).positionMm;
        };
        const Id one = frameAt(1), three = frameAt(3);
        Guide g;
        g.name = QStringLiteral("path");
        g.setKey({1, {1, 1}, 0, 1, 1, GuideKey::Easing::Linear});
        g.setKey({3, {9, 9}, 0, 1, 1, GuideKey::Easing::Linear});
        stack->push(new SetGuidesCommand(p.get(), shot, {g}, QStringLiteral("Add guide")));

        stack->push(new InsertFrameCommand(p.get(), shot, 0, InsertFrameCommand::Blank));
        QCOMPARE(keys(), (QList<int>{2, 4}));
        QCOMPARE(poseOn(one), QPointF(1, 1));
        QCOMPARE(poseOn(three), QPointF(9, 9));
        stack->undo();
        QVERIFY(p->shot(shot)->guides[0] == g);
        stack->redo();
        QCOMPARE(keys(), (QList<int>{2, 4}));
        stack->undo();
        // After the last key: nothing moves.
        stack->push(new InsertFrameCommand(p.get(), shot, 4, InsertFrameCommand::CopyOf, frameAt(3)));
        QCOMPARE(keys(), (QList<int>{1, 3}));
        stack->undo();

        stack->push(new RemoveFrameCommand(p.get(), shot, frameAt(0)));
        QCOMPARE(keys(), (QList<int>{0, 2}));
        QCOMPARE(poseOn(three), QPointF(9, 9));
        stack->undo();
        QVERIFY(p->shot(shot)->guides[0] == g);
        // A keyed frame takes its key along.
        stack->push(new RemoveFrameCommand(p.get(), shot, one));
        QCOMPARE(keys(), QList<int>{2});
        QCOMPARE(poseOn(three), QPointF(9, 9));
        stack->undo();
        QVERIFY(p->shot(shot)->guides[0] == g);
        stack->redo();
        QCOMPARE(keys(), QList<int>{2});
        stack->undo();

        // The moved frame takes its key, the frames it passes move theirs one along.
        stack->push(new MoveFrameCommand(p.get(), shot, 3, 0));
        QCOMPARE(keys(), (QList<int>{0, 2}));
        QCOMPARE(poseOn(one), QPointF(1, 1));
        QCOMPARE(poseOn(three), QPointF(9, 9));
        stack->undo();
        QVERIFY(p->shot(shot)->guides[0] == g);
        stack->push(new MoveFrameCommand(p.get(), shot, 0, 4));
        QCOMPARE(keys(), (QList<int>{0, 2}));
        QCOMPARE(poseOn(three), QPointF(9, 9));
        stack->undo();
        QVERIFY(p->shot(shot)->guides[0] == g);

        // A guide's only key stays when its frame goes, on a frame that is left.
        Guide held = g;
        held.keys = {g.keys[1]};
        held.keys[0].frame = 4;
        stack->push(new SetGuidesCommand(p.get(), shot, {held}, QStringLiteral("Set guide")));
        stack->push(new RemoveFrameCommand(p.get(), shot, frameAt(4)));
        QCOMPARE(keys(), QList<int>{3});
        stack->undo();
        QCOMPARE(keys(), QList<int>{4});
    }
};

QTEST_MAIN(TestTimeline)
#include "tst_timeline.moc"

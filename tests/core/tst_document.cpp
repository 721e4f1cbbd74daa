// The document: structure, every undo command's round trip, the models' edits, and
// copy-on-write sharing between frames.
#include "TestUtil.h"

#include <core/LayerModel.h>
#include <core/TimelineModel.h>
#include <core/commands/FrameCommands.h>
#include <core/commands/LayerCommands.h>
#include <core/commands/StructureCommands.h>

#include <QtTest>

#include <functional>
#include <set>

using namespace ug;
using namespace ug::core;

namespace {
// A deep copy of the document to compare against (planes are shared, values compared).
std::unique_ptr<Project> cloneOf(const Project& p)
{
    auto c = std::make_unique<Project>();
    c->resetDocument(p.settings(), p.scenes(), p.nextId());
    return c;
}
bool same(const Project& a, const Project& b)
{
    // Commands allocate ids when built, which undo does not give back.
    auto ca = cloneOf(a);
    ca->resetDocument(a.settings(), a.scenes(), b.nextId());
    return test::sameDocument(*ca, b);
}
const Shot& firstShot(const Project& p)
{
    return p.scenes().front().shots.front();
}
} // namespace

using Edit = std::function<void(Project&)>;
Q_DECLARE_METATYPE(Edit)

class TestDocument : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void createsStructure()
    {
        auto p = test::makeProject(100, 70, 4, 3, false, 2, 3);
        QCOMPARE(p->sceneCount(), 2);
        QCOMPARE(p->shotCount(), 6);
        QCOMPARE(p->frameCount(), 24);
        const Shot& s = firstShot(*p);
        QCOMPARE(s.layers.size(), std::size_t(3));
        QCOMPARE(s.frames.front().canvases.size(), std::size_t(3));
        QCOMPARE(s.frames.front().canvases[0].width(), 100);
        QCOMPARE(s.frames.front().canvases[0].grid().tilesX(), 2);
        QCOMPARE(s.frames.front().canvases[0].grid().nonEmptyPlanes(), 0);
    }

    void rejectsBadStructure_data()
    {
        QTest::addColumn<int>("frames");
        QTest::addColumn<int>("layers");
        QTest::addColumn<int>("width");
        QTest::newRow("no frames") << 0 << 1 << 64;
        QTest::newRow("no layers") << 1 << 0 << 64;
        QTest::newRow("zero width") << 1 << 1 << 0;
        QTest::newRow("huge width") << 1 << 1 << 100000;
    }
    void rejectsBadStructure()
    {
        QFETCH(int, frames);
        QFETCH(int, layers);
        QFETCH(int, width);
        ProjectSettings s;
        s.geometry = {width, 64, 10.0, 10.0};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, Project::create(s, 1, 1, frames, layers));
    }

    void undoRoundTrip_data()
    {
        QTest::addColumn<Edit>("edit");
        auto shotId = [](Project& p) { return firstShot(p).id; };
        auto frameId = [](Project& p, int i) { return firstShot(p).frames[std::size_t(i)].id; };
        auto layerId = [](Project& p, int i) { return firstShot(p).layers[std::size_t(i)].id; };
        auto push = [](Project& p, QUndoCommand* c) { p.undoStack()->push(c); };
        QTest::newRow("add scene") << Edit([=](Project& p) { push(p, new AddSceneCommand(&p, 1, QStringLiteral("S2"), 2)); });
        QTest::newRow("remove scene") << Edit([=](Project& p) { push(p, new RemoveSceneCommand(&p, p.scenes()[0].id)); });
        QTest::newRow("add shot") << Edit([=](Project& p) { push(p, new AddShotCommand(&p, p.scenes()[0].id, 0, QStringLiteral("A"), 1)); });
        QTest::newRow("remove shot") << Edit([=](Project& p) {
            push(p, new AddShotCommand(&p, p.scenes()[0].id, 1, QStringLiteral("B"), 1));
            push(p, new RemoveShotCommand(&p, shotId(p)));
        });
        QTest::newRow("rename scene") << Edit([=](Project& p) { push(p, new RenameCommand(&p, RenameCommand::SceneName, p.scenes()[0].id, QStringLiteral("Intro"))); });
        QTest::newRow("rename shot") << Edit([=](Project& p) { push(p, new RenameCommand(&p, RenameCommand::ShotName, shotId(p), QStringLiteral("Bird"))); });
        QTest::newRow("reference") << Edit([=](Project& p) {
            ReferenceImage r;
            r.data = QByteArray("png-bytes");
            r.sourceName = QStringLiteral("ref.png");
            r.opacity = 0.3f;
            push(p, new SetReferenceCommand(&p, shotId(p), r));
        });
        QTest::newRow("settings") << Edit([=](Project& p) {
            ProjectSettings s = p.settings();
            s.fps = 12.5;
            s.dryingPaused = true;
            push(p, new SetSettingsCommand(&p, s, QStringLiteral("fps")));
        });
        QTest::newRow("next frame") << Edit([=](Project& p) { push(p, new InsertFrameCommand(&p, shotId(p), 1, InsertFrameCommand::CopyOf, frameId(p, 0))); });
        QTest::newRow("blank frame") << Edit([=](Project& p) { push(p, new InsertFrameCommand(&p, shotId(p), 0, InsertFrameCommand::Blank)); });
        QTest::newRow("remove frame") << Edit([=](Project& p) { push(p, new RemoveFrameCommand(&p, shotId(p), frameId(p, 1))); });
        QTest::newRow("move frame") << Edit([=](Project& p) { push(p, new MoveFrameCommand(&p, shotId(p), 0, 2)); });
        QTest::newRow("frame meta") << Edit([=](Project& p) { push(p, new SetFrameMetaCommand(&p, shotId(p), frameId(p, 1), 3, true, QStringLiteral("wing up"))); });
        QTest::newRow("add layer") << Edit([=](Project& p) { push(p, new AddLayerCommand(&p, shotId(p), 1, QStringLiteral("Glaze"), sim::Medium::Gouache)); });
        QTest::newRow("duplicate layer") << Edit([=](Project& p) { push(p, new DuplicateLayerCommand(&p, shotId(p), layerId(p, 0))); });
        QTest::newRow("remove layer") << Edit([=](Project& p) { push(p, new RemoveLayerCommand(&p, shotId(p), layerId(p, 0))); });
        QTest::newRow("move layer") << Edit([=](Project& p) { push(p, new MoveLayerCommand(&p, shotId(p), 0, 1)); });
        QTest::newRow("layer props") << Edit([=](Project& p) {
            Layer l = firstShot(p).layers[0];
            l.opacity = 0.25f;
            l.visible = false;
            l.locked = true;
            l.medium = sim::Medium::Impasto;
            l.permanentlyWet = true;
            push(p, new SetLayerCommand(&p, shotId(p), l, QStringLiteral("props")));
        });
        QTest::newRow("mask") << Edit([=](Project& p) {
            Layer l = firstShot(p).layers[1];
            l.mask = sim::TiledGrid(p.settings().geometry.width, p.settings().geometry.height, 1);
            l.mask.set(0, 5, 5, 1.0f);
            l.maskEnabled = true;
            l.maskInverted = true;
            push(p, new SetLayerCommand(&p, shotId(p), l, QStringLiteral("mask")));
        });
        QTest::newRow("paint") << Edit([=](Project& p) {
            const sim::CanvasState before = firstShot(p).frames[1].canvases[0];
            sim::CanvasState after = before;
            after.set(sim::Channel::Water, 3, 4, 0.75f);
            push(p, new PaintCommand(&p, shotId(p), frameId(p, 1), layerId(p, 0), before, after, QStringLiteral("stroke")));
        });
    }
    void undoRoundTrip()
    {
        QFETCH(Edit, edit);
        auto p = test::makeProject(96, 80, 3, 2);
        auto before = cloneOf(*p);
        edit(*p);
        auto after = cloneOf(*p);
        QVERIFY2(!same(*before, *after), "the edit changed nothing");
        const int steps = p->undoStack()->index();
        for (int i = 0; i < steps; ++i)
            p->undoStack()->undo();
        QVERIFY(same(*p, *before));
        for (int i = 0; i < steps; ++i)
            p->undoStack()->redo();
        QVERIFY(same(*p, *after));
    }

    void commandsRejectBadTargets()
    {
        auto p = test::makeProject(64, 64, 1, 1);
        const Id shot = firstShot(*p).id;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, RemoveFrameCommand(p.get(), shot, firstShot(*p).frames[0].id));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, RemoveLayerCommand(p.get(), shot, firstShot(*p).layers[0].id));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, MoveFrameCommand(p.get(), shot, 0, 5));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SetFrameMetaCommand(p.get(), shot, firstShot(*p).frames[0].id, 0, false, {}));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, InsertFrameCommand(p.get(), 9999, 0, InsertFrameCommand::Blank));
        Layer l = firstShot(*p).layers[0];
        l.opacity = 2.0f;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, SetLayerCommand(p.get(), shot, l, {}));
    }

    void nextFrameSharesEveryPlane()
    {
        auto p = test::makeProject(256, 256, 1, 2);
        const Shot& s = firstShot(*p);
        QVERIFY(s.frames[0].canvases[0].grid().nonEmptyPlanes() > 0);
        p->undoStack()->push(new InsertFrameCommand(p.get(), s.id, 1, InsertFrameCommand::CopyOf, s.frames[0].id));
        const Shot& t = firstShot(*p);
        for (std::size_t l = 0; l < 2; ++l) {
            const auto& a = t.frames[0].canvases[l].grid();
            const auto& b = t.frames[1].canvases[l].grid();
            QCOMPARE(b.uniqueBytes(&a), std::size_t(0));
        }
        // Painting the new frame detaches only the plane written.
        sim::CanvasState c = t.frames[1].canvases[0];
        c.set(sim::Channel::Water, 70, 10, 3.0f);
        const auto& a = t.frames[0].canvases[0].grid();
        QCOMPARE(c.grid().uniqueBytes(&a), sim::kPlaneBytes);
        QVERIFY(a.at(int(sim::Channel::Water), 70, 10) != 3.0f);
    }

    void hundredFramesCostLessThanTenFull()
    {
        auto p = test::makeProject(1024, 1024, 1, 1, false);
        fillProject(*p, 11, 0.05);
        const Shot& s0 = firstShot(*p);
        const std::size_t oneFrame = s0.frames[0].canvases[0].grid().uniqueBytes();
        const Id shot = s0.id;
        for (int i = 1; i < 100; ++i) {
            const Shot& s = firstShot(*p);
            p->undoStack()->push(new InsertFrameCommand(p.get(), shot, i, InsertFrameCommand::CopyOf, s.frames[std::size_t(i - 1)].id));
            const Shot& t = firstShot(*p);
            sim::CanvasState c = t.frames[std::size_t(i)].canvases[0];
            const int tiles = c.grid().tileCount();
            for (int k = 0; k < tiles / 20; ++k) {
                float* w = c.grid().mutablePlane((i * 7 + k) % tiles, int(sim::Channel::Water));
                w[0] += 1.0f;
            }
            p->undoStack()->push(new PaintCommand(p.get(), shot, t.frames[std::size_t(i)].id, t.layers[0].id,
                                                  t.frames[std::size_t(i)].canvases[0], c, QStringLiteral("push")));
        }
        // Memory: planes held by the document, each counted once.
        std::set<const sim::Plane*> planes;
        for (const auto& f : firstShot(*p).frames)
            for (int t = 0; t < f.canvases[0].grid().tileCount(); ++t)
                for (int ch = 0; ch < f.canvases[0].channelCount(); ++ch)
                    if (auto pp = f.canvases[0].grid().planePtr(t, ch))
                        planes.insert(pp.get());
        const std::size_t total = planes.size() * sim::kPlaneBytes;
        qInfo("one frame %zu bytes, 100 frames %zu bytes", oneFrame, total);
        QVERIFY(total < 10 * oneFrame);
    }

    void layerModelEditsAreCommands()
    {
        auto p = test::makeProject(64, 64, 2, 3);
        LayerModel m;
        m.setProject(p.get(), firstShot(*p).id);
        QCOMPARE(m.rowCount(), 3);
        // Row 0 is the top layer.
        QCOMPARE(m.data(m.index(0), LayerModel::IdRole).toULongLong(), firstShot(*p).layers[2].id);
        QVERIFY(m.setData(m.index(0), QStringLiteral("Sky"), Qt::EditRole));
        QVERIFY(m.setData(m.index(1), 0.5, LayerModel::OpacityRole));
        QVERIFY(m.setData(m.index(1), 0.4, LayerModel::OpacityRole)); // merges with the previous
        QVERIFY(m.setData(m.index(2), Qt::Unchecked, Qt::CheckStateRole));
        QVERIFY(!m.setData(m.index(2), 7.0, LayerModel::OpacityRole));
        QCOMPARE(p->undoStack()->count(), 3);
        QCOMPARE(firstShot(*p).layers[2].name, QStringLiteral("Sky"));
        QCOMPARE(firstShot(*p).layers[1].opacity, 0.4f);
        QVERIFY(!firstShot(*p).layers[0].visible);
        QVERIFY(m.moveRows({}, 0, 1, {}, 3)); // top layer to the bottom
        QCOMPARE(firstShot(*p).layers[0].name, QStringLiteral("Sky"));
        QCOMPARE(m.data(m.index(2)).toString(), QStringLiteral("Sky"));
        while (p->undoStack()->canUndo())
            p->undoStack()->undo();
        QCOMPARE(firstShot(*p).layers[2].name, QStringLiteral("Layer 3"));
        QCOMPARE(firstShot(*p).layers[1].opacity, 1.0f);
        QVERIFY(firstShot(*p).layers[0].visible);
    }

    void timelineModelEditsAreCommands()
    {
        auto p = test::makeProject(64, 64, 4, 2);
        TimelineModel m;
        m.setProject(p.get(), firstShot(*p).id);
        QCOMPARE(m.rowCount(), 2);
        QCOMPARE(m.columnCount(), 4);
        QVERIFY(m.setData(m.index(0, 1), 3, TimelineModel::HoldRole));
        QCOMPARE(m.data(m.index(0, 2), TimelineModel::FrameNumberRole).toInt(), 5);
        QVERIFY(m.setData(m.index(0, 2), QStringLiteral("landing"), TimelineModel::KeyLabelRole));
        QVERIFY(m.data(m.index(1, 2), TimelineModel::IsKeyRole).toBool());
        const Id moved = m.frameIdAt(0);
        QVERIFY(m.moveColumns({}, 0, 1, {}, 4));
        QCOMPARE(m.frameIdAt(3), moved);
        QCOMPARE(p->undoStack()->count(), 3);
        QSignalSpy reset(&m, &QAbstractItemModel::modelReset);
        p->undoStack()->push(new InsertFrameCommand(p.get(), firstShot(*p).id, 4, InsertFrameCommand::CopyOf, m.frameIdAt(3)));
        QCOMPARE(m.columnCount(), 5);
        QVERIFY(m.data(m.index(0, 4), TimelineModel::SharedWithPreviousRole).toBool());
        while (p->undoStack()->canUndo())
            p->undoStack()->undo();
        QCOMPARE(m.columnCount(), 4);
        QCOMPARE(m.frameIdAt(0), moved);
        QCOMPARE(m.data(m.index(0, 3), TimelineModel::FrameNumberRole).toInt(), 4);
        QVERIFY(!m.data(m.index(0, 2), TimelineModel::IsKeyRole).toBool());
    }

    void paletteJsonIsChecked_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("error");
        QTest::newRow("not json") << QByteArray("[{") << QStringLiteral("not valid JSON at offset 2: unterminated object");
        QTest::newRow("object") << QByteArray("{}") << QStringLiteral("a palette is a JSON array of pigments");
        QTest::newRow("no name") << QByteArray("[{}]") << QStringLiteral("pigment 1 has no name");
        QTest::newRow("short K") << QByteArray(R"([{"name":"X","K":[1,2],"S":[1,1,1]}])")
                                 << QStringLiteral("pigment 'X': K must be an array of 3 numbers (r, g, b)");
        QTest::newRow("negative S") << QByteArray(R"([{"name":"X","K":[1,2,3],"S":[1,-1,1],"density":0.1,"staining":1,"granulation":0}])")
                                    << QStringLiteral("pigment 'X': S must be a number from 0 to 1e6");
        QTest::newRow("staining 0.001")
            << QByteArray(
                   R"([{"name":"X","K":[1,2,3],"S":[1,1,1],"density":0.1,"staining":0.001,"granulation":0}])")
            << QStringLiteral("pigment 'X': staining must be in [0.01, 100], got 0.001");
        QTest::newRow("staining 200")
            << QByteArray(
                   R"([{"name":"X","K":[1,2,3],"S":[1,1,1],"density":0.1,"staining":200,"granulation":0}])")
            << QStringLiteral("pigment 'X': staining must be in [0.01, 100], got 200");
        QTest::newRow("density 2")
            << QByteArray(
                   R"([{"name":"X","K":[1,2,3],"S":[1,1,1],"density":2,"staining":1,"granulation":0}])")
            << QStringLiteral("pigment 'X': density must be in [0, 1], got 2");
        QTest::newRow("granulation 1.5")
            << QByteArray(
                   R"([{"name":"X","K":[1,2,3],"S":[1,1,1],"density":0.1,"staining":1,"granulation":1.5}])")
            << QStringLiteral("pigment 'X': granulation must be in [0, 1], got 1.5");
    }
    void paletteJsonIsChecked()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, error);
        std::vector<sim::Pigment> out;
        QString got;
        QVERIFY(!Palette::fromJson(json, out, got));
        QCOMPARE(got, error);
    }

    void defaultPaletteIsCurtis()
    {
        const auto p = Palette::defaultPalette();
        QCOMPARE(p.size(), std::size_t(12));
        QCOMPARE(QString::fromStdString(p[0].name), QStringLiteral("Quinacridone Rose"));
        QCOMPARE(p[10].K[2], 0.06f);
        std::vector<sim::Pigment> back;
        QString err;
        QVERIFY(Palette::fromJson(Palette::toJson(p), back, err));
        QVERIFY(back == p);
    }
};

QTEST_MAIN(TestDocument)
#include "tst_document.moc"

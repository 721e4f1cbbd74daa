// UndoBudget: the oldest steps go when the paint they keep exceeds the budget, what is
// left still undoes exactly, and the clean mark survives the rebuild or is made unreachable.
#include <ui/StrokeCommand.h>
#include <ui/UndoBudget.h>

#include <core/Project.h>
#include <core/commands/LayerCommands.h>

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace ug;

class TestUndoBudget : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<core::Project> m_project;
    core::Id m_shot = 0, m_frame = 0, m_layer = 0;

    const sim::CanvasState& canvas() const { return *m_project->canvas(m_shot, m_frame, m_layer); }
    // One step that writes one channel of tile `tile`: costs 2 planes at most.
    void paintTile(int tile, float value)
    {
        sim::CanvasState before = canvas();
        sim::CanvasState after = before;
        float* p = after.grid().mutablePlane(tile, 0);
        for (int i = 0; i < sim::kTileCells; ++i)
            p[i] = value;
        m_project->undoStack()->push(new ui::StrokeCommand(m_project.get(), m_shot, m_frame, m_layer, before, after,
                                                           QStringLiteral("paint %1").arg(tile)));
    }

private Q_SLOTS:
    void init()
    {
        core::ProjectSettings s;
        s.geometry = sim::CanvasGeometry{512, 512, 100.0, 100.0};
        s.pigmentSlotsPerLayer = 2;
        m_project = core::Project::create(s, 1, 1, 1, 1);
        const core::Shot& shot = m_project->scenes().front().shots.front();
        m_shot = shot.id;
        m_frame = shot.frames.front().id;
        m_layer = shot.layers.front().id;
    }

    void dropsOldestAndStaysExact()
    {
        ui::UndoBudget budget;
        budget.setStack(m_project->undoStack());
        QSignalSpy trimmed(&budget, &ui::UndoBudget::trimmed);
        for (int i = 0; i < 6; ++i)
            paintTile(i, 1.0f + float(i));
        QCOMPARE(budget.droppedSteps(), 0); // no budget yet
        const std::size_t perStep = static_cast<const ui::StrokeCommand*>(m_project->undoStack()->command(5))->cachedCostBytes();
        QVERIFY(perStep > 0);
        QCOMPARE(budget.usedBytes(), 6 * perStep);

        const sim::CanvasState last = canvas();

        budget.setBudgetBytes(3 * perStep);
        paintTile(6, 9.0f); // the push that goes over the budget
        QCOMPARE(trimmed.count(), 1);
        QCOMPARE(m_project->undoStack()->count(), 3);
        QCOMPARE(budget.droppedSteps(), 4);
        QVERIFY(budget.usedBytes() <= 3 * perStep);
        QVERIFY(m_project->undoStack()->canUndo());
        QCOMPARE(m_project->undoStack()->text(0), QStringLiteral("paint 4"));

        // The document was not touched by the rebuild, and the kept steps undo exactly.
        const sim::CanvasState now = canvas();
        m_project->undoStack()->undo();
        QVERIFY(canvas() == last);
        m_project->undoStack()->undo();
        m_project->undoStack()->undo();
        QVERIFY(!m_project->undoStack()->canUndo());
        // Steps 4, 5, 6 undone: tiles 0..3 painted, 4..6 empty again.
        QCOMPARE(canvas().grid().at(0, 3 * sim::kTileSize, 0), 4.0f);
        QVERIFY(canvas().grid().isEmpty(4, 0) && canvas().grid().isEmpty(6, 0));
        m_project->undoStack()->redo();
        m_project->undoStack()->redo();
        m_project->undoStack()->redo();
        QVERIFY(canvas() == now);
    }

    void cleanMarkFollowsOrGoes()
    {
        ui::UndoBudget budget;
        budget.setStack(m_project->undoStack());
        for (int i = 0; i < 4; ++i)
            paintTile(i, 1.0f);
        const std::size_t perStep = static_cast<const ui::StrokeCommand*>(m_project->undoStack()->command(0))->cachedCostBytes();
        m_project->undoStack()->setClean(); // saved after 4 steps
        budget.setBudgetBytes(2 * perStep);
        paintTile(4, 2.0f);
        QCOMPARE(m_project->undoStack()->count(), 2);
        // Saved state (after step 4) is kept: one undo gets back to it.
        QVERIFY(!m_project->undoStack()->isClean());
        m_project->undoStack()->undo();
        QVERIFY(m_project->undoStack()->isClean());
        m_project->undoStack()->redo();

        // Now the saved state goes: nothing in the history is clean any more.
        paintTile(5, 3.0f);
        paintTile(6, 3.0f);
        QCOMPARE(m_project->undoStack()->count(), 2);
        QCOMPARE(m_project->undoStack()->cleanIndex(), -1);
        QVERIFY(m_project->isModified());
    }

    void otherCommandsAreABarrier()
    {
        ui::UndoBudget budget;
        budget.setStack(m_project->undoStack());
        paintTile(0, 1.0f);
        core::Layer l = *m_project->layer(m_shot, m_layer);
        l.opacity = 0.5f;
        m_project->undoStack()->push(new core::SetLayerCommand(m_project.get(), m_shot, l, QStringLiteral("opacity")));
        paintTile(1, 1.0f);
        const std::size_t perStep = static_cast<const ui::StrokeCommand*>(m_project->undoStack()->command(0))->cachedCostBytes();
        budget.setBudgetBytes(perStep + perStep / 2);
        paintTile(2, 1.0f);
        // Only the newest step fits; the layer edit and what is older go.
        QCOMPARE(m_project->undoStack()->count(), 1);
        QCOMPARE(m_project->layer(m_shot, m_layer)->opacity, 0.5f);
    }

    // A newest step that is no plain stroke cannot be rebuilt: the history stays (over budget
    // until the next stroke) instead of being wiped, the newest step with it.
    void newestOtherCommandKeepsTheHistory()
    {
        ui::UndoBudget budget;
        budget.setStack(m_project->undoStack());
        paintTile(0, 1.0f);
        paintTile(1, 1.0f);
        const std::size_t perStep =
            static_cast<const ui::StrokeCommand*>(m_project->undoStack()->command(0))->cachedCostBytes();
        core::Layer l = *m_project->layer(m_shot, m_layer);
        l.opacity = 0.5f;
        m_project->undoStack()->push(
            new core::SetLayerCommand(m_project.get(), m_shot, l, QStringLiteral("opacity")));
        budget.setBudgetBytes(perStep / 2); // lowered below the history's cost, a key edit on top
        QCOMPARE(m_project->undoStack()->count(), 3);
        QVERIFY(m_project->undoStack()->canUndo());
        m_project->undoStack()->undo();
        QCOMPARE(m_project->layer(m_shot, m_layer)->opacity, 1.0f);
        m_project->undoStack()->redo();
        paintTile(2, 1.0f); // a stroke on top: now the trim runs, keeping the newest step
        QCOMPARE(m_project->undoStack()->count(), 1);
        QCOMPARE(m_project->layer(m_shot, m_layer)->opacity, 0.5f);
    }
};

QTEST_GUILESS_MAIN(TestUndoBudget)
#include "tst_undobudget.moc"

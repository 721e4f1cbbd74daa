#pragma once
// Keeps the undo history within a memory budget: when the paint the history keeps alive
// (the sum of PaintCommand::costBytes()) exceeds it, the oldest steps are dropped.
//
// QUndoStack cannot drop commands from the bottom, and setUndoLimit() only works on an
// empty stack, so the history is rebuilt: right after a push (no redo tail then), the
// stack is cleared and the newest steps that fit are pushed again as clones that skip
// their first redo (the document already shows them); the clean mark is carried over or,
// when the saved state was dropped, made unreachable (resetClean). Only StrokeCommands can
// be cloned, so the rebuilt history starts after the newest other command: a layer edit
// older than the kept strokes goes with the dropped ones. The budget never drops the
// newest step, so one huge stroke stays undoable.
#include <QObject>
#include <QPointer>

#include <cstddef>

class QUndoStack;

namespace ug::ui {

class UndoBudget : public QObject
{
    Q_OBJECT
public:
    explicit UndoBudget(QObject* parent = nullptr);

    void setStack(QUndoStack* stack);
    // 0: unlimited.
    void setBudgetBytes(std::size_t bytes);
    std::size_t budgetBytes() const { return m_budget; }
    // Sum of the paint commands' costs on the stack now.
    std::size_t usedBytes() const;
    int droppedSteps() const { return m_dropped; }

    // Applies the budget now (called after each push; exposed for tests).
    void enforce();

Q_SIGNALS:
    void trimmed(int droppedSteps);

private:
    void onIndexChanged(int index);

    QPointer<QUndoStack> m_stack;
    std::size_t m_budget = 0;
    int m_lastCount = 0;
    int m_dropped = 0;
    bool m_rebuilding = false;
};

} // namespace ug::ui

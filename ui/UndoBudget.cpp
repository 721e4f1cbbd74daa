#include "UndoBudget.h"

#include "StrokeCommand.h"

#include <core/commands/LayerCommands.h>

#include <QUndoStack>

#include <vector>

namespace ug::ui {

namespace {
std::size_t costOf(const QUndoCommand* c)
{
    if (auto* s = dynamic_cast<const StrokeCommand*>(c))
        return s->cachedCostBytes();
    if (auto* p = dynamic_cast<const core::PaintCommand*>(c))
        return p->costBytes();
    return 0;
}
} // namespace

UndoBudget::UndoBudget(QObject* parent) : QObject(parent) {}

void UndoBudget::setStack(QUndoStack* stack)
{
    if (m_stack)
        disconnect(m_stack, nullptr, this, nullptr);
    m_stack = stack;
    m_lastCount = stack ? stack->count() : 0;
    if (stack)
        connect(stack, &QUndoStack::indexChanged, this, &UndoBudget::onIndexChanged);
}

void UndoBudget::setBudgetBytes(std::size_t bytes)
{
    m_budget = bytes;
}

std::size_t UndoBudget::usedBytes() const
{
    std::size_t sum = 0;
    if (m_stack)
        for (int i = 0; i < m_stack->count(); ++i)
            sum += costOf(m_stack->command(i));
    return sum;
}

void UndoBudget::onIndexChanged(int index)
{
    if (m_rebuilding || !m_stack)
        return;
    const int count = m_stack->count();
    const bool pushed = count >= m_lastCount && index == count && count > 0;
    m_lastCount = count;
    if (pushed)
        enforce();
}

void UndoBudget::enforce()
{
    if (!m_stack || m_budget == 0 || m_rebuilding)
        return;
    const int count = m_stack->count();
    if (m_stack->index() != count || usedBytes() <= m_budget)
        return;

    // Newest steps that fit (always the newest one), stopping at the first that cannot be cloned.
    int keepFrom = count;
    std::size_t sum = 0;
    for (int i = count - 1; i >= 0; --i) {
        const QUndoCommand* c = m_stack->command(i);
        const auto* s = dynamic_cast<const StrokeCommand*>(c);
        if (!s || c->childCount() > 0)
            break;
        if (i < count - 1 && sum + s->cachedCostBytes() > m_budget)
            break;
        sum += s->cachedCostBytes();
        keepFrom = i;
    }
    if (keepFrom == 0)
        return; // everything is a clonable stroke and fits: nothing to drop
    // The newest step is no plain stroke (a key toggle, a layer edit): the rebuild could keep
    // nothing, and clearing would lose the whole history, the newest step included. Over
    // budget until the next stroke lands on top; that stroke's enforce() trims then.
    if (keepFrom == count)
        return;

    std::vector<StrokeCommand*> kept;
    for (int i = keepFrom; i < count; ++i)
        kept.push_back(static_cast<const StrokeCommand*>(m_stack->command(i))->clone(true));
    const int clean = m_stack->cleanIndex();

    m_rebuilding = true;
    m_stack->clear(); // deletes the commands without undoing them; the clean mark goes to 0
    bool cleanKept = clean == keepFrom;
    if (!cleanKept)
        m_stack->resetClean();
    for (std::size_t k = 0; k < kept.size(); ++k) {
        m_stack->push(kept[k]);
        if (clean == keepFrom + int(k) + 1) {
            m_stack->setClean();
            cleanKept = true;
        }
    }
    if (!cleanKept)
        m_stack->resetClean();
    m_rebuilding = false;
    m_lastCount = m_stack->count();
    m_dropped += keepFrom;
    Q_EMIT trimmed(keepFrom);
}

} // namespace ug::ui

#include "InputSource.h"

#include <QEvent>

namespace ug::input {

InputSource::InputSource(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<ug::input::Contact>();
}

InputSource::~InputSource()
{
    detach();
}

bool InputSource::start()
{
    setRunning(true);
    return true;
}

void InputSource::stop()
{
    setRunning(false);
}

bool InputSource::handleEvent(QEvent* event)
{
    Q_UNUSED(event)
    return false;
}

void InputSource::attach(QObject* target)
{
    detach();
    m_target = target;
    if (target)
        target->installEventFilter(this);
}

void InputSource::detach()
{
    if (m_target)
        m_target->removeEventFilter(this);
    m_target = nullptr;
}

void InputSource::setFootprintCellMm(double cellMm)
{
    if (cellMm > 0.0)
        m_footprintCellMm = cellMm;
}

bool InputSource::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == m_target && handleEvent(event))
        return true;
    return QObject::eventFilter(watched, event);
}

void InputSource::setRunning(bool running)
{
    if (m_running == running)
        return;
    m_running = running;
    Q_EMIT runningChanged(running);
}

void InputSource::setErrorString(const QString& message)
{
    m_error = message;
    if (!message.isEmpty())
        Q_EMIT errorOccurred(message);
}

} // namespace ug::input

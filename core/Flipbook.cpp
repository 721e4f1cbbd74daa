#include "Flipbook.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ug::core {

Flipbook::Flipbook(double fps, int first, int last, Mode mode) : m_fps(fps), m_first(first), m_last(last), m_mode(mode)
{
    if (!(fps > 0.0 && fps <= 1000.0))
        throw std::invalid_argument("flipbook frame rate " + std::to_string(fps) + " is outside 0..1000");
    if (first < 1 || last < first)
        throw std::invalid_argument("flipbook range " + std::to_string(first) + "-" + std::to_string(last) + " is empty");
}

std::int64_t Flipbook::deadlineUs(std::int64_t k) const
{
    return std::int64_t(std::llround(double(k) * 1e6 / m_fps));
}

std::int64_t Flipbook::slotAt(std::int64_t elapsedUs) const
{
    if (elapsedUs <= 0)
        return 0;
    // The slot k whose interval [deadline(k), deadline(k+1)) holds the time.
    std::int64_t k = std::int64_t(std::floor(double(elapsedUs) * m_fps / 1e6));
    while (deadlineUs(k + 1) <= elapsedUs)
        ++k;
    while (k > 0 && deadlineUs(k) > elapsedUs)
        --k;
    return k;
}

int Flipbook::frameAt(std::int64_t elapsedUs) const
{
    const std::int64_t n = m_last - m_first + 1;
    const std::int64_t k = slotAt(elapsedUs);
    switch (m_mode) {
    case Mode::Once: return k < n ? m_first + int(k) : -1;
    case Mode::Loop: return m_first + int(k % n);
    case Mode::PingPong: {
        if (n == 1)
            return m_first;
        const std::int64_t period = 2 * (n - 1);
        const std::int64_t p = k % period;
        return m_first + int(p < n ? p : period - p);
    }
    }
    return m_first;
}

void Flipbook::start(std::int64_t nowUs)
{
    m_startUs = nowUs;
    m_nextSlot = 0;
    m_shown = 0;
    m_late = 0;
    m_finished = false;
}

void Flipbook::delay(std::int64_t us)
{
    if (us > 0)
        m_startUs += us;
}

int Flipbook::present(std::int64_t nowUs)
{
    const std::int64_t elapsed = nowUs - m_startUs;
    const int frame = frameAt(elapsed);
    if (frame < 0) {
        m_finished = true;
        return -1;
    }
    const std::int64_t slot = slotAt(elapsed);
    if (slot < m_nextSlot)
        return frame; // this slot's frame is already on screen
    // Slots that ended before this one without being shown were dropped.
    m_late += slot - m_nextSlot;
    m_nextSlot = slot + 1;
    ++m_shown;
    return frame;
}

} // namespace ug::core

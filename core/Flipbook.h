#pragma once
// Flipbook playback timing: which timeline frame is due at a given time, at the shot's
// frame rate, once, looped or ping-pong, and how many frames were shown late. The clock is
// injected, so tests drive it with a fake one and the GUI with a steady clock.
#include <cstdint>
#include <functional>

namespace ug::core {

class Flipbook
{
public:
    enum class Mode { Once, Loop, PingPong };

    // first..last: frame numbers (inclusive) to play. Throws std::invalid_argument.
    Flipbook(double fps, int first, int last, Mode mode);

    double fps() const { return m_fps; }
    int first() const { return m_first; }
    int last() const { return m_last; }
    Mode mode() const { return m_mode; }
    // The frame due `elapsedUs` after playback started; -1 when a Once playback is over.
    int frameAt(std::int64_t elapsedUs) const;
    // The display deadline of the k-th shown frame (k from 0), in microseconds.
    std::int64_t deadlineUs(std::int64_t k) const;

    // Playback with a clock: call present() each time the view shows a frame; it answers
    // which frame to show now and counts frames whose slot passed without being shown.
    void start(std::int64_t nowUs);
    int present(std::int64_t nowUs);
    // The frame present() would show at nowUs, without showing it.
    int dueAt(std::int64_t nowUs) const { return frameAt(nowUs - m_startUs); }
    // When the slot that holds nowUs began.
    std::int64_t slotStartUs(std::int64_t nowUs) const
    {
        return m_startUs + deadlineUs(slotAt(nowUs - m_startUs));
    }
    // Playback stood still for `us` (waiting for a frame): every later deadline moves by as
    // much, so the frame due when it stopped is due again now, for its whole slot.
    void delay(std::int64_t us);
    std::int64_t shownFrames() const { return m_shown; }
    std::int64_t lateFrames() const { return m_late; }
    bool isFinished() const { return m_finished; }

private:
    std::int64_t slotAt(std::int64_t elapsedUs) const;

    double m_fps;
    int m_first;
    int m_last;
    Mode m_mode;
    std::int64_t m_startUs = 0;
    std::int64_t m_nextSlot = 0;
    std::int64_t m_shown = 0;
    std::int64_t m_late = 0;
    bool m_finished = false;
};

} // namespace ug::core

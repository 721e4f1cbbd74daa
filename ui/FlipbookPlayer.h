#pragma once
// Plays the shot (or a range of it) at its frame rate, once, looped or ping-pong, timed by
// core::Flipbook against a clock that tests replace with a fake one. Frame numbers count
// holds: a drawing held for three exposures is due for three slots. It only says which
// frame is due (frameDue); the window shows that frame from the flipbook cache. A frame that
// is not ready to be shown (not cached yet) is waited for: playback stands still on the frame
// before (waiting), then goes on with the awaited frame given its whole slot, so every frame
// is seen for as long as its exposures last, however fast the cache fills.
#include <core/Flipbook.h>

#include <QObject>

#include <functional>
#include <memory>
#include <vector>

class QTimer;

namespace ug::ui {

class FlipbookPlayer : public QObject
{
    Q_OBJECT
public:
    using Clock = std::function<qint64()>; // microseconds, steady
    explicit FlipbookPlayer(QObject* parent = nullptr);
    ~FlipbookPlayer() override;

    void setClock(Clock clock);     // empty: a steady clock
    void setTimerEnabled(bool on);  // off: only tick() drives it (tests with a fake clock)
    // Whether a shot index can be shown now; unset, every frame can.
    void setReady(std::function<bool(int frameIndex)> ready) { m_ready = std::move(ready); }
    // holds: the exposures of each frame of the shot; firstFrame..lastFrame: shot indices.
    bool play(double fps, const std::vector<int>& holds, int firstFrame, int lastFrame, core::Flipbook::Mode mode);
    void stop();
    bool isPlaying() const { return m_book != nullptr; }
    int currentFrame() const { return m_current; }
    const core::Flipbook* flipbook() const { return m_book.get(); }
    // The frame playback stands still for (-1: none), and how often it stood still this play.
    int awaitedFrame() const { return m_awaited; }
    int waits() const { return m_waits; }
    // Asks the flipbook which frame is due now and announces a new one.
    void tick();

Q_SIGNALS:
    void frameDue(int frameIndex);
    void stopped();
    // Playback stands still until frameIndex is ready (waiting), or goes on (-1).
    void waiting(int frameIndex);

private:
    Clock m_clock;
    QTimer* m_timer;
    bool m_timerEnabled = true;
    std::unique_ptr<core::Flipbook> m_book;
    std::vector<int> m_numberToFrame; // exposure of the pass (from 1) - 1 -> shot index
    qint64 m_lastShown = -1;
    int m_current = -1;
    std::function<bool(int)> m_ready;
    int m_awaited = -1;     // the frame playback waits for
    qint64 m_waitSince = 0; // since when (clock time)
    int m_waits = 0;
};

} // namespace ug::ui

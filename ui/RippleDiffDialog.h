#pragma once
// What a ripple re-run changed: for each later frame, its picture before and after and the
// absolute difference (amplified, so small drifts show), side by side. The pictures are made
// by compare(), which touches no widget and runs on the re-run's worker thread; the dialog only
// shows them.
#include <core/Resimulator.h>

#include <QDialog>
#include <QImage>

#include <functional>
#include <memory>
#include <vector>

namespace ug::core {
class ColorConfig;
}

namespace ug::ui {

class RippleDiffDialog : public QDialog
{
    Q_OBJECT
public:
    // The first kMaxRows changed frames are shown: they say enough, and each costs two
    // composites.
    static constexpr int kMaxRows = 16;
    struct Comparison
    {
        struct Row
        {
            int frame = 0; // 0-based index in the shot
            QImage before, after, difference;
        };
        std::vector<Row> rows; // the first kMaxRows changed frames, in order
        int changed = 0;       // later frames whose canvases the re-run changed, all of them
        int compared = 0;      // later frames compared
    };
    // Compares every re-run frame with the stored one and renders the first kMaxRows that
    // changed, downscaled to about 200 pixels wide. Safe on any thread. `keepGoing(rowsDone)` is
    // asked before each row's composites; false stops there and compare() returns false.
    static bool compare(const core::ProjectSettings& settings, const core::Shot& before,
                        const core::Resimulator::Ripple& ripple, const core::ColorConfig* config,
                        const QString& display, const QString& view, Comparison* out,
                        const std::function<bool(int)>& keepGoing = {});

    explicit RippleDiffDialog(const Comparison& comparison, QWidget* parent = nullptr);

    // |a - b| per channel, times `gain`, on black (both the same size, 8-bit RGB).
    static QImage difference(const QImage& a, const QImage& b, int gain = 4);
    int changedFrames() const { return m_changed; }
    int shownFrames() const { return m_shown; }

private:
    int m_changed = 0;
    int m_shown = 0;
};

} // namespace ug::ui

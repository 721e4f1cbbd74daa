#pragma once
// What a ripple re-run changed: for each later frame, its picture before and after and the
// absolute difference (amplified, so small drifts show), side by side. The dialog comes up at
// once; the pictures are composited on a worker (compare(), which touches no widget) and
// filled in row by row as they are ready, under a progress bar whose Stop ends the work.
#include <core/Resimulator.h>

#include <QDialog>
#include <QImage>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QGridLayout;
class QLabel;
class QProgressBar;
class QPushButton;

namespace ug::core {
class ColorConfig;
}

namespace ug::ui {

class BackgroundRenderer;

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
    // changed, downscaled to about 200 pixels wide. Safe on any thread. The frames are counted
    // first (`changed` and `compared` are final from then on), then the rows are made.
    // `keepGoing(rowsDone)` is asked before each row's composites; false stops there and
    // compare() returns false. `progress(out)` is called once the frames are counted and after
    // each row.
    static bool compare(const core::ProjectSettings& settings, const core::Shot& before,
                        const core::Resimulator::Ripple& ripple, const core::ColorConfig* config,
                        const QString& display, const QString& view, Comparison* out,
                        const std::function<bool(int)>& keepGoing = {},
                        const std::function<void(const Comparison&)>& progress = {});

    // What compare() is given; the shot and the ripple share their planes (copy-on-write).
    struct Job
    {
        core::ProjectSettings settings;
        core::Shot before;
        core::Resimulator::Ripple ripple;
        std::shared_ptr<const core::ColorConfig> config;
        QString display, view;
    };
    // Starts compositing `job` on a worker at once. `beforeRow(row)` (tests) is called on the
    // worker before each row's composites.
    explicit RippleDiffDialog(Job job, QWidget* parent = nullptr, std::function<void(int)> beforeRow = {});
    ~RippleDiffDialog() override; // stops the worker and waits for the row it is on

    // |a - b| per channel, times `gain`, on black (both the same size, 8-bit RGB).
    static QImage difference(const QImage& a, const QImage& b, int gain = 4);
    int changedFrames() const { return m_changed; }
    int shownFrames() const { return m_shown; }
    // True until every row is in, or the comparison was stopped.
    bool isComparing() const { return m_comparing; }
    bool wasStopped() const { return m_stopped; }
    // Stops the compositing after the row under way (Stop, and closing the dialog).
    void stop();

Q_SIGNALS:
    void rowShown(int frame);
    void comparisonFinished();

protected:
    void done(int result) override;

private:
    void onProgress(const Comparison& soFar);
    void onFinished(bool complete);
    void addRow(const Comparison::Row& row);
    void updateSummary();

    int m_changed = 0;
    int m_compared = 0;
    int m_shown = 0;
    bool m_counted = false;
    bool m_comparing = true;
    bool m_stopped = false;
    QLabel* m_summary = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_stop = nullptr;
    QWidget* m_grid = nullptr;
    QGridLayout* m_rows = nullptr;
    QLabel* m_noneLabel = nullptr;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::unique_ptr<BackgroundRenderer> m_worker; // last: goes first, before what it posts to
};

} // namespace ug::ui

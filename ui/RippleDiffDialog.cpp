#include "RippleDiffDialog.h"

#include "BackgroundRenderer.h"
#include "FrameRenderer.h"

#include <QDialogButtonBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPixmap>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>

namespace ug::ui {

QImage RippleDiffDialog::difference(const QImage& a, const QImage& b, int gain)
{
    if (a.size() != b.size())
        return {};
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    QImage out(a.size(), QImage::Format_RGB32);
    for (int r = 0; r < a.height(); ++r) {
        const auto* pa = reinterpret_cast<const QRgb*>(x.constScanLine(r));
        const auto* pb = reinterpret_cast<const QRgb*>(y.constScanLine(r));
        auto* po = reinterpret_cast<QRgb*>(out.scanLine(r));
        for (int c = 0; c < a.width(); ++c) {
            auto d = [&](int va, int vb) { return std::min(255, std::abs(va - vb) * gain); };
            po[c] = qRgb(d(qRed(pa[c]), qRed(pb[c])), d(qGreen(pa[c]), qGreen(pb[c])), d(qBlue(pa[c]), qBlue(pb[c])));
        }
    }
    return out;
}

namespace {

bool compareWith(FrameRenderer& renderer, const core::ProjectSettings& settings, const core::Shot& before,
                 const core::Resimulator::Ripple& ripple, const core::ColorConfig* config,
                 const QString& display, const QString& view, RippleDiffDialog::Comparison* out,
                 const std::function<bool(int)>& keepGoing,
                 const std::function<void(const RippleDiffDialog::Comparison&)>& progress)
{
    *out = {};
    // Counted first (a canvas comparison, no composite): the dialog says how many at once.
    std::vector<std::size_t> changed; // indices into ripple.frames
    for (std::size_t i = 0; i < ripple.frames.size(); ++i) {
        const int frame = ripple.editedFrame + 1 + int(i);
        if (frame < 0 || frame >= int(before.frames.size()))
            break;
        ++out->compared;
        if (!(before.frames[std::size_t(frame)].canvases == ripple.frames[i]))
            changed.push_back(i);
    }
    out->changed = int(changed.size());
    if (progress)
        progress(*out);
    const int downscale = std::max(1, settings.geometry.width / 200);
    core::Shot afterShot = before; // copy-on-write: the planes are shared
    afterShot.layers = ripple.layers;
    for (std::size_t i : changed) {
        if (int(out->rows.size()) >= RippleDiffDialog::kMaxRows)
            break;
        if (keepGoing && !keepGoing(int(out->rows.size())))
            return false;
        RippleDiffDialog::Comparison::Row row;
        row.frame = ripple.editedFrame + 1 + int(i);
        row.before = FrameRenderer::toDisplay(renderer.composite(settings, before, row.frame), config,
                                              display, view, downscale);
        row.after = FrameRenderer::toDisplay(renderer.composite(settings, afterShot, ripple.frames[i]),
                                             config, display, view, downscale);
        row.difference = RippleDiffDialog::difference(row.before, row.after);
        out->rows.push_back(std::move(row));
        if (progress)
            progress(*out);
    }
    return true;
}

} // namespace

bool RippleDiffDialog::compare(const core::ProjectSettings& settings, const core::Shot& before,
                               const core::Resimulator::Ripple& ripple, const core::ColorConfig* config,
                               const QString& display, const QString& view, Comparison* out,
                               const std::function<bool(int)>& keepGoing,
                               const std::function<void(const Comparison&)>& progress)
{
    FrameRenderer renderer(1);
    return compareWith(renderer, settings, before, ripple, config, display, view, out, keepGoing, progress);
}

RippleDiffDialog::RippleDiffDialog(Job job, QWidget* parent, std::function<void(int)> beforeRow)
    : QDialog(parent), m_cancel(std::make_shared<std::atomic<bool>>(false))
{
    setObjectName(QStringLiteral("rippleDiffDialog"));
    setWindowTitle(tr("What the re-run changed"));
    auto* layout = new QVBoxLayout(this);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("rippleDiffSummary"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    auto* progressRow = new QHBoxLayout;
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("rippleDiffProgress"));
    m_progress->setRange(0, 0); // busy until the frames are counted
    m_progress->setFormat(tr("%v of %m frames"));
    progressRow->addWidget(m_progress, 1);
    m_stop = new QPushButton(tr("&Stop"), this);
    m_stop->setObjectName(QStringLiteral("rippleDiffStop"));
    m_stop->setToolTip(tr("Stop compositing; the frames shown so far stay"));
    connect(m_stop, &QPushButton::clicked, this, &RippleDiffDialog::stop);
    progressRow->addWidget(m_stop);
    layout->addLayout(progressRow);
    auto* scroll = new QScrollArea(this);
    m_grid = new QWidget(scroll);
    m_rows = new QGridLayout(m_grid);
    m_rows->addWidget(new QLabel(tr("<b>Frame</b>"), m_grid), 0, 0);
    m_rows->addWidget(new QLabel(tr("<b>Before</b>"), m_grid), 0, 1);
    m_rows->addWidget(new QLabel(tr("<b>After</b>"), m_grid), 0, 2);
    m_rows->addWidget(new QLabel(tr("<b>Difference (×4)</b>"), m_grid), 0, 3);
    m_rows->setRowStretch(kMaxRows + 2, 1); // the rows stay at the top, however few
    m_rows->setColumnStretch(4, 1);
    scroll->setWidget(m_grid);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(720, 520);
    updateSummary();

    // One job on a low-priority worker; what it makes comes back as queued calls, which go
    // with the dialog (the worker is joined before anything else of it goes).
    m_worker = std::make_unique<BackgroundRenderer>(1);
    auto shared = std::make_shared<const Job>(std::move(job));
    m_worker->post(
        [this, shared, cancel = m_cancel, beforeRow = std::move(beforeRow)](FrameRenderer& renderer) {
            Comparison out;
            std::size_t sent = 0;
            bool counted = false;
            const bool complete = compareWith(
                renderer, shared->settings, shared->before, shared->ripple, shared->config.get(),
                shared->display, shared->view, &out,
                [&](int rows) {
                    if (beforeRow)
                        beforeRow(rows);
                    return !cancel->load();
                },
                [&](const Comparison& soFar) {
                    Comparison delta;
                    delta.changed = soFar.changed;
                    delta.compared = soFar.compared;
                    if (counted && sent < soFar.rows.size())
                        delta.rows.assign(soFar.rows.begin() + std::ptrdiff_t(sent), soFar.rows.end());
                    counted = true;
                    sent = soFar.rows.size();
                    QMetaObject::invokeMethod(
                        this, [this, delta = std::move(delta)] { onProgress(delta); }, Qt::QueuedConnection);
                });
            QMetaObject::invokeMethod(
                this, [this, complete] { onFinished(complete); }, Qt::QueuedConnection);
        });
}

RippleDiffDialog::~RippleDiffDialog()
{
    m_cancel->store(true);
    m_worker.reset();
}

void RippleDiffDialog::stop()
{
    if (!m_comparing)
        return;
    m_cancel->store(true);
    m_stop->setEnabled(false);
    m_summary->setText(tr("Stopping after the frame under way\u2026"));
}

void RippleDiffDialog::done(int result)
{
    stop();
    QDialog::done(result);
}

void RippleDiffDialog::onProgress(const Comparison& soFar)
{
    m_changed = soFar.changed;
    m_compared = soFar.compared;
    if (!m_counted) {
        m_counted = true;
        m_progress->setRange(0, std::min(m_changed, int(kMaxRows)));
        m_progress->setValue(0);
    }
    for (const Comparison::Row& r : soFar.rows)
        addRow(r);
    if (!m_cancel->load())
        updateSummary();
}

void RippleDiffDialog::addRow(const Comparison::Row& r)
{
    auto pic = [this](const QImage& img) {
        auto* l = new QLabel(m_grid);
        l->setPixmap(QPixmap::fromImage(img));
        return l;
    };
    const int row = ++m_shown;
    m_rows->addWidget(new QLabel(QString::number(r.frame + 1), m_grid), row, 0);
    m_rows->addWidget(pic(r.before), row, 1);
    m_rows->addWidget(pic(r.after), row, 2);
    m_rows->addWidget(pic(r.difference), row, 3);
    m_progress->setValue(m_shown);
    Q_EMIT rowShown(r.frame);
}

void RippleDiffDialog::onFinished(bool complete)
{
    m_comparing = false;
    m_stopped = !complete;
    m_stop->setEnabled(false);
    m_progress->hide();
    m_stop->hide();
    if (m_shown == 0) {
        m_noneLabel = new QLabel(complete ? tr("No frame changed.") : tr("No frame was composited."), m_grid);
        m_rows->addWidget(m_noneLabel, 1, 0, 1, 4);
    }
    updateSummary();
    Q_EMIT comparisonFinished();
}

void RippleDiffDialog::updateSummary()
{
    QString summary;
    if (!m_counted)
        summary = tr("Comparing the re-run frames with the ones they replace\u2026");
    else if (m_changed == 0)
        summary = tr("The re-run changed none of the %n later frame(s).", nullptr, m_compared);
    else if (m_comparing)
        summary =
            tr("The re-run changed %1 of the %n later frame(s); compositing them\u2026", nullptr, m_compared)
                .arg(m_changed);
    else if (m_stopped)
        summary = tr("The re-run changed %1 of the %n later frame(s); stopped after %2.", nullptr, m_compared)
                      .arg(m_changed)
                      .arg(m_shown);
    else if (m_shown < m_changed)
        summary =
            tr("The re-run changed %1 of the %n later frame(s); the first %2 are shown.", nullptr, m_compared)
                .arg(m_changed)
                .arg(m_shown);
    else
        summary = tr("The re-run changed %1 of the %n later frame(s).", nullptr, m_compared).arg(m_changed);
    m_summary->setText(summary);
}

} // namespace ug::ui

#include "RippleDiffDialog.h"

#include "FrameRenderer.h"

#include <QDialogButtonBox>
#include <QGridLayout>
#include <QLabel>
#include <QPixmap>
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

bool RippleDiffDialog::compare(const core::ProjectSettings& settings, const core::Shot& before,
                               const core::Resimulator::Ripple& ripple, const core::ColorConfig* config,
                               const QString& display, const QString& view, Comparison* out,
                               const std::function<bool(int)>& keepGoing)
{
    *out = {};
    FrameRenderer renderer(1);
    const int downscale = std::max(1, settings.geometry.width / 200);
    core::Shot afterShot = before; // copy-on-write: the planes are shared
    afterShot.layers = ripple.layers;
    for (std::size_t i = 0; i < ripple.frames.size(); ++i) {
        const int frame = ripple.editedFrame + 1 + int(i);
        if (frame < 0 || frame >= int(before.frames.size()))
            break;
        ++out->compared;
        if (before.frames[std::size_t(frame)].canvases == ripple.frames[i])
            continue;
        ++out->changed;
        if (int(out->rows.size()) >= kMaxRows)
            continue;
        if (keepGoing && !keepGoing(int(out->rows.size())))
            return false;
        Comparison::Row row;
        row.frame = frame;
        row.before = FrameRenderer::toDisplay(renderer.composite(settings, before, frame), config, display,
                                              view, downscale);
        row.after = FrameRenderer::toDisplay(renderer.composite(settings, afterShot, ripple.frames[i]),
                                             config, display, view, downscale);
        row.difference = difference(row.before, row.after);
        out->rows.push_back(std::move(row));
    }
    return true;
}

RippleDiffDialog::RippleDiffDialog(const Comparison& comparison, QWidget* parent)
    : QDialog(parent), m_changed(comparison.changed), m_shown(int(comparison.rows.size()))
{
    setObjectName(QStringLiteral("rippleDiffDialog"));
    setWindowTitle(tr("What the re-run changed"));
    auto* layout = new QVBoxLayout(this);
    QString summary;
    if (m_changed == 0)
        summary = tr("The re-run changed none of the %n later frame(s).", nullptr, comparison.compared);
    else if (m_shown < m_changed)
        summary = tr("The re-run changed %1 of the %n later frame(s); the first %2 are shown.", nullptr,
                     comparison.compared)
                      .arg(m_changed)
                      .arg(m_shown);
    else
        summary = tr("The re-run changed %1 of the %n later frame(s).", nullptr, comparison.compared)
                      .arg(m_changed);
    auto* summaryLabel = new QLabel(summary, this);
    summaryLabel->setObjectName(QStringLiteral("rippleDiffSummary"));
    layout->addWidget(summaryLabel);
    auto* scroll = new QScrollArea(this);
    auto* grid = new QWidget(scroll);
    auto* g = new QGridLayout(grid);
    g->addWidget(new QLabel(tr("<b>Frame</b>"), grid), 0, 0);
    g->addWidget(new QLabel(tr("<b>Before</b>"), grid), 0, 1);
    g->addWidget(new QLabel(tr("<b>After</b>"), grid), 0, 2);
    g->addWidget(new QLabel(tr("<b>Difference (×4)</b>"), grid), 0, 3);
    auto pic = [grid](const QImage& img) {
        auto* l = new QLabel(grid);
        l->setPixmap(QPixmap::fromImage(img));
        return l;
    };
    int row = 1;
    for (const Comparison::Row& r : comparison.rows) {
        g->addWidget(new QLabel(QString::number(r.frame + 1), grid), row, 0);
        g->addWidget(pic(r.before), row, 1);
        g->addWidget(pic(r.after), row, 2);
        g->addWidget(pic(r.difference), row, 3);
        ++row;
    }
    if (row == 1)
        g->addWidget(new QLabel(tr("No frame changed."), grid), row++, 0, 1, 4);
    g->setRowStretch(row, 1); // the rows stay at the top, however few
    g->setColumnStretch(4, 1);
    scroll->setWidget(grid);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(720, 520);
}

} // namespace ug::ui

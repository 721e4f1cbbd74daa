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

RippleDiffDialog::RippleDiffDialog(const core::ProjectSettings& settings, const core::Shot& before,
                                   const core::Resimulator::Ripple& ripple,
                                   std::shared_ptr<const core::ColorConfig> config, const QString& display,
                                   const QString& view, QWidget* parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("rippleDiffDialog"));
    setWindowTitle(tr("What the re-run changed"));
    auto* layout = new QVBoxLayout(this);
    auto* scroll = new QScrollArea(this);
    auto* grid = new QWidget(scroll);
    auto* g = new QGridLayout(grid);
    g->addWidget(new QLabel(tr("<b>Frame</b>"), grid), 0, 0);
    g->addWidget(new QLabel(tr("<b>Before</b>"), grid), 0, 1);
    g->addWidget(new QLabel(tr("<b>After</b>"), grid), 0, 2);
    g->addWidget(new QLabel(tr("<b>Difference (×4)</b>"), grid), 0, 3);
    FrameRenderer renderer(1);
    const int downscale = std::max(1, settings.geometry.width / 200);
    const int maxRows = 16; // the first ones say enough; each costs two composites
    int row = 1;
    for (std::size_t i = 0; i < ripple.frames.size() && row <= maxRows; ++i) {
        const int frame = ripple.editedFrame + 1 + int(i);
        const core::Frame& f = before.frames[std::size_t(frame)];
        if (f.canvases == ripple.frames[i])
            continue;
        ++m_changed;
        core::Shot afterShot = before;
        afterShot.layers = ripple.layers;
        const QImage a = FrameRenderer::toDisplay(renderer.composite(settings, before, frame), config.get(), display,
                                                  view, downscale);
        const QImage b = FrameRenderer::toDisplay(renderer.composite(settings, afterShot, ripple.frames[i]),
                                                  config.get(), display, view, downscale);
        auto pic = [grid](const QImage& img) {
            auto* l = new QLabel(grid);
            l->setPixmap(QPixmap::fromImage(img));
            return l;
        };
        g->addWidget(new QLabel(QString::number(frame + 1), grid), row, 0);
        g->addWidget(pic(a), row, 1);
        g->addWidget(pic(b), row, 2);
        g->addWidget(pic(difference(a, b)), row, 3);
        ++row;
    }
    if (row == 1)
        g->addWidget(new QLabel(tr("No frame changed."), grid), 1, 0, 1, 4);
    scroll->setWidget(grid);
    scroll->setWidgetResizable(true);
    layout->addWidget(scroll);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(720, 520);
}

} // namespace ug::ui

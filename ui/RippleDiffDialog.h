#pragma once
// What a ripple re-run changed: for each later frame, its picture before and after and the
// absolute difference (amplified, so small drifts show), side by side.
#include <core/Resimulator.h>

#include <QDialog>
#include <QImage>

#include <memory>

namespace ug::core {
class ColorConfig;
}

namespace ug::ui {

class RippleDiffDialog : public QDialog
{
    Q_OBJECT
public:
    RippleDiffDialog(const core::ProjectSettings& settings, const core::Shot& before,
                     const core::Resimulator::Ripple& ripple, std::shared_ptr<const core::ColorConfig> config,
                     const QString& display, const QString& view, QWidget* parent = nullptr);

    // |a - b| per channel, times `gain`, on black (both the same size, 8-bit RGB).
    static QImage difference(const QImage& a, const QImage& b, int gain = 4);
    int changedFrames() const { return m_changed; }

private:
    int m_changed = 0;
};

} // namespace ug::ui

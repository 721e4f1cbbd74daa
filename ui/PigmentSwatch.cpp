#include "PigmentSwatch.h"

#include <sim/KubelkaMunk.h>

#include <QPainter>
#include <QPixmap>

#include <algorithm>
#include <cmath>

namespace ug::ui {

double PigmentSwatch::linearFromSrgb(double v)
{
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double PigmentSwatch::srgbFromLinear(double v)
{
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

QColor PigmentSwatch::colorOver(const sim::Pigment& p, double thickness, double background)
{
    const sim::Rgb K{p.K[0], p.K[1], p.K[2]};
    const sim::Rgb S{p.S[0], p.S[1], p.S[2]};
    const sim::KmLayer layer = sim::KubelkaMunk::layer(K, S, thickness);
    const sim::Rgb r = sim::KubelkaMunk::over(layer, {background, background, background});
    return QColor::fromRgbF(float(srgbFromLinear(r[0])), float(srgbFromLinear(r[1])), float(srgbFromLinear(r[2])));
}

QIcon PigmentSwatch::icon(const sim::Pigment& pigment, int size)
{
    QPixmap pm(size * 2, size);
    pm.fill(Qt::white);
    QPainter p(&pm);
    p.fillRect(0, 0, size, size, colorOver(pigment, 0.25, 1.0));
    p.fillRect(size, 0, size, size, colorOver(pigment, 1.0, 1.0));
    p.setPen(QColor(120, 120, 120));
    p.drawRect(0, 0, 2 * size - 1, size - 1);
    p.end();
    return QIcon(pm);
}

} // namespace ug::ui

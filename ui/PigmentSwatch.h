#pragma once
// What a pigment looks like to the eye, for lists and buttons: a unit-thickness layer of
// it over white, through Kubelka-Munk, encoded for an sRGB screen.
#include <sim/Pigment.h>

#include <QColor>
#include <QIcon>

namespace ug::ui {

class PigmentSwatch
{
public:
    static QColor colorOver(const sim::Pigment& pigment, double thickness, double background);
    // Thin wash and full strength side by side.
    static QIcon icon(const sim::Pigment& pigment, int size = 24);
    // Screen colour -> linear reflectance, and back.
    static double linearFromSrgb(double v);
    static double srgbFromLinear(double v);
};

} // namespace ug::ui

#pragma once
// Kubelka-Munk optics of paint layers (Curtis et al. 1997, section 5).
//
// A layer of thickness x with absorption K and scattering S (per unit thickness) reflects R
// and transmits T of diffuse light; layers glaze by the two-flux series. Everything here is
// in double and written without overflow for any thickness (the hyperbolic functions are
// rewritten with e^{-2bSx}), so it is the reference the compositor's float path and a GL
// shader are checked against.
#include "Pigment.h"

#include <array>
#include <string>

namespace ug::sim {

using Rgb = std::array<double, 3>;

struct KmLayer
{
    Rgb R{0.0, 0.0, 0.0};
    Rgb T{1.0, 1.0, 1.0}; // an empty layer transmits everything
};

class KubelkaMunk
{
public:
    // One channel. K, S >= 0, x >= 0. S == 0 is the pure absorber limit (R 0, T e^{-Kx}),
    // K == 0 the pure scatterer limit (R Sx/(1+Sx)).
    static void layer(double K, double S, double x, double& R, double& T);
    static KmLayer layer(const Rgb& K, const Rgb& S, double x);
    // `top` glazed over `bottom`: R = R1 + T1^2 R2 / (1 - R1 R2), T = T1 T2 / (1 - R1 R2).
    static KmLayer glaze(const KmLayer& top, const KmLayer& bottom);
    // Reflectance of `top` over an opaque background of reflectance `background`.
    static Rgb over(const KmLayer& top, const Rgb& background);

    // Several pigments in one layer: K and S weighted by each pigment's share of the total
    // thickness x = sum(thickness[i]). Returns the mixed K, S and x.
    struct Mix
    {
        Rgb K{0.0, 0.0, 0.0};
        Rgb S{0.0, 0.0, 0.0};
        double thickness = 0.0;
    };
    static Mix mix(const Pigment* const* pigments, const double* thickness, int count);
    static KmLayer layerOfMix(const Mix& m) { return layer(m.K, m.S, m.thickness); }

    // Swatch inversion (Curtis): a unit-thickness swatch that reflects Rw over ideal white
    // (R = 1) and Rb over ideal black (R = 0) has K and S per unit thickness as returned.
    // Needs 0 < Rb < Rw < 1 per channel; otherwise returns false and says why in *error.
    static bool invertSwatch(const Rgb& Rw, const Rgb& Rb, Rgb& K, Rgb& S, std::string* error = nullptr);
    // A user pigment from a measured swatch (thickness of the swatch in the canvas' pigment
    // units; K and S are divided by it). Throws std::invalid_argument for an impossible swatch.
    static Pigment pigmentFromSwatch(const std::string& name, const Rgb& Rw, const Rgb& Rb, double thickness = 1.0,
                                     float density = 0.05f, float staining = 1.0f, float granulation = 0.5f);
};

} // namespace ug::sim

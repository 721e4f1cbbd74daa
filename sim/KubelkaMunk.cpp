#include "KubelkaMunk.h"

#include <cmath>
#include <stdexcept>

namespace ug::sim {

void KubelkaMunk::layer(double K, double S, double x, double& R, double& T)
{
    if (!(x > 0.0) || !(K + S > 0.0)) {
        R = 0.0;
        T = 1.0;
        return;
    }
    if (S <= 0.0) {
        R = 0.0;
        T = std::exp(-K * x);
        return;
    }
    if (K <= 0.0) {
        R = S * x / (1.0 + S * x);
        T = 1.0 / (1.0 + S * x);
        return;
    }
    const double q = K / S;
    // Beyond 1e150 q * (2 + q) would overflow: a pure absorber to double precision.
    if (q > 1e150) {
        R = 0.0;
        T = std::exp(-(K + S) * x);
        return;
    }
    const double a = 1.0 + q;
    const double b = std::sqrt(q * (2.0 + q)); // sqrt(a^2 - 1) without cancellation
    const double y = b * S * x;
    // sinh(y) = (1 - e^{-2y}) / (2 e^{-y}), cosh(y) = (1 + e^{-2y}) / (2 e^{-y}):
    // multiply R = sinh / (a sinh + b cosh) and T = b / (...) through by 2 e^{-y}.
    const double e = std::exp(-y);
    const double oneMinus = -std::expm1(-2.0 * y);
    const double denom = a * oneMinus + b * (1.0 + e * e);
    R = oneMinus / denom;
    T = 2.0 * b * e / denom;
}

KmLayer KubelkaMunk::layer(const Rgb& K, const Rgb& S, double x)
{
    KmLayer out;
    for (int c = 0; c < 3; ++c)
        layer(K[c], S[c], x, out.R[c], out.T[c]);
    return out;
}

KmLayer KubelkaMunk::glaze(const KmLayer& top, const KmLayer& bottom)
{
    KmLayer out;
    for (int c = 0; c < 3; ++c) {
        const double d = 1.0 - top.R[c] * bottom.R[c];
        out.R[c] = top.R[c] + top.T[c] * top.T[c] * bottom.R[c] / d;
        out.T[c] = top.T[c] * bottom.T[c] / d;
    }
    return out;
}

Rgb KubelkaMunk::over(const KmLayer& top, const Rgb& background)
{
    Rgb out;
    for (int c = 0; c < 3; ++c)
        out[c] = top.R[c] + top.T[c] * top.T[c] * background[c] / (1.0 - top.R[c] * background[c]);
    return out;
}

KubelkaMunk::Mix KubelkaMunk::mix(const Pigment* const* pigments, const double* thickness, int count)
{
    Mix m;
    for (int i = 0; i < count; ++i) {
        const double x = thickness[i];
        if (!(x > 0.0))
            continue;
        m.thickness += x;
        for (int c = 0; c < 3; ++c) {
            m.K[c] += x * pigments[i]->K[c];
            m.S[c] += x * pigments[i]->S[c];
        }
    }
    if (m.thickness > 0.0)
        for (int c = 0; c < 3; ++c) {
            m.K[c] /= m.thickness;
            m.S[c] /= m.thickness;
        }
    return m;
}

bool KubelkaMunk::invertSwatch(const Rgb& Rw, const Rgb& Rb, Rgb& K, Rgb& S, std::string* error)
{
    static const char* names[] = {"red", "green", "blue"};
    for (int c = 0; c < 3; ++c) {
        const double w = Rw[c], bl = Rb[c];
        if (!(std::isfinite(w) && std::isfinite(bl) && bl > 0.0 && bl < w && w < 1.0)) {
            if (error)
                *error = std::string("swatch ") + names[c] + " channel needs 0 < Rb < Rw < 1, got Rw " +
                         std::to_string(w) + " Rb " + std::to_string(bl);
            return false;
        }
        const double a = 0.5 * (w + (bl - w + 1.0) / bl);
        const double b = std::sqrt(a * a - 1.0);
        const double z = (b * b - (a - w) * (a - 1.0)) / (b * (1.0 - w));
        // coth^-1(z) = atanh(1/z), defined for |z| > 1.
        if (!(std::abs(z) > 1.0) || !(b > 0.0)) {
            if (error)
                *error = std::string("swatch ") + names[c] + " channel is not a Kubelka-Munk layer (Rw " +
                         std::to_string(w) + ", Rb " + std::to_string(bl) + ")";
            return false;
        }
        S[c] = std::atanh(1.0 / z) / b;
        K[c] = S[c] * (a - 1.0);
        if (!(S[c] >= 0.0 && K[c] >= 0.0)) {
            if (error)
                *error = std::string("swatch ") + names[c] + " channel gives negative K or S";
            return false;
        }
    }
    return true;
}

Pigment KubelkaMunk::pigmentFromSwatch(const std::string& name, const Rgb& Rw, const Rgb& Rb, double thickness,
                                       float density, float staining, float granulation)
{
    if (!(std::isfinite(thickness) && thickness > 0.0))
        throw std::invalid_argument("swatch thickness must be positive, got " + std::to_string(thickness));
    Rgb K, S;
    std::string err;
    if (!invertSwatch(Rw, Rb, K, S, &err))
        throw std::invalid_argument(err);
    Pigment p;
    p.name = name;
    static const char* names[] = {"red", "green", "blue"};
    for (int c = 0; c < 3; ++c) {
        const double k = K[c] / thickness, s = S[c] / thickness;
        // In float, and not a scatterer or absorber that vanishes in the conversion.
        const auto fits = [](double v, double from) {
            return v >= 0.0 && v <= double(Pigment::kMaxKS) && !(from > 0.0 && !(float(v) > 0.0f));
        };
        if (!fits(k, K[c]) || !fits(s, S[c]))
            throw std::invalid_argument(std::string("swatch ") + names[c] + " channel: thickness " +
                                        std::to_string(thickness) + " gives K " + std::to_string(k) +
                                        " and S " + std::to_string(s) +
                                        " per unit thickness, outside [0, 1e6] or too small for a float");
        p.K[c] = float(k);
        p.S[c] = float(s);
    }
    p.density = density;
    p.staining = staining;
    p.granulation = granulation;
    return p;
}

} // namespace ug::sim

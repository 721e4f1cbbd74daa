#pragma once
// GL twin of sim::Compositor: Kubelka-Munk glazing of the layers bottom-up and impasto
// lighting, per cell, in the CPU's float order. kmLayer mirrors the compositor's kmLayerF;
// expm1 (absent from GLSL) is a double Taylor series for small arguments. exp, sqrt and pow
// are the GPU's, so colours agree within a stated tolerance, not bit for bit.
//
// Image planes (tile-major, `cells` apart): R0..2, T0..2, Rs0..2, shade, spec.
// Layer accumulators: X, K0..2, S0..2.
namespace ug::sim::gl::glsl {

inline constexpr const char* kCompositeInit = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float Hp[]; };
layout(std430, binding = 4) writeonly buffer B4 { float img[]; };
uniform int uCells;
uniform int uGlass;
uniform float uWhite;
void main()
{
    cellOfInvocation();
    precise float r = uGlass != 0 ? 0.0 : uWhite * (0.9 + 0.1 * Hp[gIdx]);
    for (int c = 0; c < 3; ++c) {
        img[c * uCells + gIdx] = r;
        img[(3 + c) * uCells + gIdx] = 1.0;
        img[(6 + c) * uCells + gIdx] = 0.0;
    }
    img[9 * uCells + gIdx] = 1.0;
    img[10 * uCells + gIdx] = 0.0;
}
)GLSL";

inline constexpr const char* kCompositeAccumulate = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float G[]; };
layout(std430, binding = 4) readonly buffer B4 { float D[]; };
layout(std430, binding = 5) buffer B5 { float acc[]; };
uniform int uCells;
uniform vec3 uK;
uniform vec3 uS;
void main()
{
    cellOfInvocation();
    precise float xk = G[gIdx] + D[gIdx];
    if (!(xk > 0.0))
        return;
    precise float X = acc[gIdx] + xk;
    acc[gIdx] = X;
    for (int c = 0; c < 3; ++c) {
        precise float k = acc[(1 + c) * uCells + gIdx] + xk * uK[c];
        precise float s = acc[(4 + c) * uCells + gIdx] + xk * uS[c];
        acc[(1 + c) * uCells + gIdx] = k;
        acc[(4 + c) * uCells + gIdx] = s;
    }
}
)GLSL";

inline constexpr const char* kCompositeLayer = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float acc[]; };
layout(std430, binding = 4) buffer B4 { float img[]; };
layout(std430, binding = 5) readonly buffer B5 { float PV[]; };
layout(std430, binding = 6) readonly buffer B6 { float DV[]; };
layout(std430, binding = 7) readonly buffer B7 { float Wet[]; };
layout(std430, binding = 8) readonly buffer B8 { uint lit[]; }; // per tile
uniform int uCells;
uniform float uOpacity;
uniform float uFillK;
uniform float uFillS;
uniform int uLighting;
uniform float uDxMm;
uniform float uBump;
uniform float uAmb;
uniform float uFlatShade;
uniform float uSpecular;
uniform float uShininess;
uniform float uMinPaint;
uniform dvec3 uL;
uniform dvec3 uHv;
float expm1f(float x)
{
    if (abs(x) < 0.5) {
        double xd = double(x);
        precise double term = xd;
        precise double sum = xd;
        for (int n = 2; n <= 16; ++n) {
            term = term * xd / double(n);
            sum = sum + term;
        }
        return float(sum);
    }
    precise float r = exp(x) - 1.0;
    return r;
}
void kmLayer(float K, float S, float x, out float R, out float T)
{
    if (!(x > 0.0) || !(K + S > 0.0)) {
        R = 0.0;
        T = 1.0;
        return;
    }
    if (S <= 0.0) {
        R = 0.0;
        T = exp(-K * x);
        return;
    }
    if (K <= 0.0) {
        precise float sx = S * x;
        R = sx / (1.0 + sx);
        T = 1.0 / (1.0 + sx);
        return;
    }
    precise float q = K / S;
    // K/S beyond 1e18 would overflow q * (2 + q): the layer is then a pure absorber to float
    // precision (R below 1e-36, T = e^{-(K + S) x}).
    if (q > 1.0e18) {
        R = 0.0;
        T = exp(-(K + S) * x);
        return;
    }
    precise float a = 1.0 + q;
    precise float b = sqrt(q * (2.0 + q));
    precise float y = b * S * x;
    precise float e = exp(-y);
    precise float oneMinus = -expm1f(-2.0 * y);
    precise float denom = a * oneMinus + b * (1.0 + e * e);
    R = oneMinus / denom;
    T = 2.0 * b * e / denom;
}
float heightAt(ivec2 g)
{
    ivec2 c = clamp(g, ivec2(0), ivec2(uWidth - 1, uHeight - 1));
    precise float h = PV[idxOf(c)] + DV[idxOf(c)];
    return h;
}
void main()
{
    cellOfInvocation();
    float X = acc[gIdx];
    if (X > uMinPaint) { // sim::kMinCompositedPaint

        for (int c = 0; c < 3; ++c) {
            precise float Kc = acc[(1 + c) * uCells + gIdx] / X + uFillK;
            precise float Sc = acc[(4 + c) * uCells + gIdx] / X + uFillS;
            precise float r, t;
            kmLayer(Kc, Sc, X, r, t);
            r = r * uOpacity;
            t = 1.0 - uOpacity * (1.0 - t);
            int iR = c * uCells + gIdx, iT = (3 + c) * uCells + gIdx, iS = (6 + c) * uCells + gIdx;
            float Rb = img[iR];
            precise float nR = r + t * t * Rb / (1.0 - r * Rb);
            float Rsb = img[iS];
            precise float ds = 1.0 - r * Rsb;
            precise float nT = t * img[iT] / ds;
            precise float nS = r + t * t * Rsb / ds;
            img[iR] = nR;
            img[iT] = nT;
            img[iS] = nS;
        }
    }
    if (uLighting == 0 || lit[gTile] == 0u || gCell.x >= uWidth || gCell.y >= uHeight)
        return;
    ivec2 g = gCell;
    float hc = heightAt(g);
    precise float hx = (heightAt(g + DX) - heightAt(g - DX)) / (2.0 * uDxMm);
    precise float hy = (heightAt(g + DY) - heightAt(g - DY)) / (2.0 * uDxMm);
    precise float cover = clamp(hc / 0.02, 0.0, 1.0) * uOpacity;
    if (cover > 0.0) {
        precise vec3 n = vec3(-uBump * hx, -uBump * hy, 1.0);
        precise float nn = sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
        n = n / nn;
        precise double dl = double(n.x) * uL.x + double(n.y) * uL.y + double(n.z) * uL.z;
        precise double dh = double(n.x) * uHv.x + double(n.y) * uHv.y + double(n.z) * uHv.z;
        float ndl = max(0.0, float(dl));
        float ndh = max(0.0, float(dh));
        precise float s = (uAmb + (1.0 - uAmb) * ndl) / uFlatShade;
        float wet = Wet[gIdx];
        precise float sh = img[9 * uCells + gIdx] * (1.0 + cover * (s - 1.0));
        precise float sp = img[10 * uCells + gIdx] + cover * uSpecular * (0.3 + 0.7 * wet) * pow(ndh, uShininess);
        img[9 * uCells + gIdx] = sh;
        img[10 * uCells + gIdx] = sp;
    }
}
)GLSL";

inline constexpr const char* kCompositeFinal = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float img[]; };
layout(std430, binding = 4) writeonly buffer B4 { float outPx[]; }; // row-major, interleaved
uniform int uCells;
uniform int uAlpha;
uniform int uGlass;
uniform float uBacklight;
uniform float uFrontLight;
void main()
{
    cellOfInvocation();
    if (gCell.x >= uWidth || gCell.y >= uHeight)
        return;
    float shade = img[9 * uCells + gIdx], spec = img[10 * uCells + gIdx];
    int ch = uAlpha != 0 ? 4 : 3;
    int o = (gCell.y * uWidth + gCell.x) * ch;
    if (uAlpha != 0) {
        precise float a = 1.0 - (img[3 * uCells + gIdx] + img[4 * uCells + gIdx] + img[5 * uCells + gIdx]) / 3.0;
        for (int c = 0; c < 3; ++c) {
            precise float v = img[(6 + c) * uCells + gIdx] * shade + spec;
            outPx[o + c] = v;
        }
        outPx[o + 3] = clamp(a, 0.0, 1.0);
        return;
    }
    for (int c = 0; c < 3; ++c) {
        precise float base = uGlass != 0 ? uBacklight * img[(3 + c) * uCells + gIdx] + uFrontLight * img[c * uCells + gIdx]
                                         : img[c * uCells + gIdx];
        precise float v = base * shade + spec;
        outPx[o + c] = v;
    }
}
)GLSL";

} // namespace ug::sim::gl::glsl

#pragma once
// GL twin of ops/WaterVelocity (Curtis UpdateVelocities + FlowOutward), as four passes over
// global fields instead of one windowed tile function (the CPU's windows read the same
// global values, so both compute the same floats):
//   kWetMask   M = open and wet, over stepped tiles and their ring (Mscr),
//   kBlurH     horizontal Gaussian of M (Hb), same tiles,
//   kBlurV     vertical Gaussian -> M' (WetMask out) and the potential phi (Pressure out),
//   kVelocity  face velocities from phi, viscosity, drag and tilt.
namespace ug::sim::gl::glsl {

inline constexpr const char* kWetMask = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float W[]; };
layout(std430, binding = 4) readonly buffer B4 { float S[]; };
layout(std430, binding = 5) readonly buffer B5 { float Hp[]; };
layout(std430, binding = 6) writeonly buffer B6 { float Mout[]; };
uniform float uThr;
uniform float uJoin;
uniform float uCapMin;
uniform float uCapMax;
uniform float uCapScale;
void main()
{
    cellOfInvocation();
    precise float cap = uCapScale * (uCapMin + Hp[gIdx] * (uCapMax - uCapMin));
    precise float jc = uJoin * cap;
    bool wet = W[gIdx] > uThr || (cap > 0.0 && S[gIdx] > jc);
    Mout[gIdx] = (openAt(gCell) > 0.5 && wet) ? 1.0 : 0.0;
}
)GLSL";

inline constexpr const char* kBlurH = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float Mw[]; };
layout(std430, binding = 4) writeonly buffer B4 { float Hb[]; };
uniform int uR;
uniform float uBlurW[20];
float Mr(ivec2 g) { return flagAt(g, kRing) ? Mw[idxOf(g)] : 0.0; }
void main()
{
    cellOfInvocation();
    precise float acc = uBlurW[0] * Mr(gCell);
    for (int k = 1; k <= uR; ++k) {
        precise float pr = Mr(gCell - k * DX) + Mr(gCell + k * DX);
        acc = acc + uBlurW[k] * pr;
    }
    Hb[gIdx] = acc;
}
)GLSL";

inline constexpr const char* kBlurV = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float Hb[]; };
layout(std430, binding = 4) readonly buffer B4 { float Mw[]; };
layout(std430, binding = 5) readonly buffer B5 { float W[]; };
layout(std430, binding = 6) readonly buffer B6 { float Hp[]; };
layout(std430, binding = 7) writeonly buffer B7 { float Pout[]; };
layout(std430, binding = 8) writeonly buffer B8 { float MBout[]; };
uniform int uR;
uniform float uBlurW[20];
uniform float uGravity;
uniform float uSlope;
uniform float uEdge;
float Hr(ivec2 g) { return flagAt(g, kRing) ? Hb[idxOf(g)] : 0.0; }
void main()
{
    cellOfInvocation();
    precise float bl = uBlurW[0] * Hr(gCell);
    for (int k = 1; k <= uR; ++k) {
        precise float pr = Hr(gCell - k * DY) + Hr(gCell + k * DY);
        bl = bl + uBlurW[k] * pr;
    }
    float m = Mw[gIdx];
    precise float phi = 0.0;
    if (m > 0.0) {
        precise float t = W[gIdx] + uSlope * Hp[gIdx];
        precise float a = uGravity * t;
        precise float b = uEdge * (1.0 - bl);
        phi = a - b;
    }
    Pout[gIdx] = phi;
    MBout[gIdx] = m > 0.0 ? max(bl, 1e-3) : 0.0;
}
)GLSL";

inline constexpr const char* kVelocity = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float U[]; };
layout(std430, binding = 4) readonly buffer B4 { float V[]; };
layout(std430, binding = 5) readonly buffer B5 { float Phi[]; };
layout(std430, binding = 6) readonly buffer B6 { float Mw[]; };
layout(std430, binding = 7) writeonly buffer B7 { float Uout[]; };
layout(std430, binding = 8) writeonly buffer B8 { float Vout[]; };
uniform float uViscA;
uniform float uVisc;
uniform float uInvDx;
uniform float uTiltX;
uniform float uTiltY;
uniform float uDt;
uniform float uDamp;
uniform float uMaxSpeed;
float Mr(ivec2 g) { return flagAt(g, kRing) ? Mw[idxOf(g)] : 0.0; }
void main()
{
    cellOfInvocation();
    ivec2 c = gCell;
    float m = Mw[gIdx];
    float phi = Phi[gIdx];
    precise float ou = 0.0;
    if (m > 0.0 && Mr(c - DX) > 0.0) {
        precise float ns = ((RD(U, c - DX) + RD(U, c + DX)) + RD(U, c - DY)) + RD(U, c + DY);
        precise float uv = (U[gIdx] + uViscA * ns) * uVisc;
        precise float force = -(phi - Phi[idxOf(c - DX)]) * uInvDx + uTiltX;
        precise float r = (uv + uDt * force) * uDamp;
        ou = clamp(r, -uMaxSpeed, uMaxSpeed);
    }
    precise float ov = 0.0;
    if (m > 0.0 && Mr(c - DY) > 0.0) {
        precise float ns = ((RD(V, c - DX) + RD(V, c + DX)) + RD(V, c - DY)) + RD(V, c + DY);
        precise float vv = (V[gIdx] + uViscA * ns) * uVisc;
        precise float force = -(phi - Phi[idxOf(c - DY)]) * uInvDx + uTiltY;
        precise float r = (vv + uDt * force) * uDamp;
        ov = clamp(r, -uMaxSpeed, uMaxSpeed);
    }
    Uout[gIdx] = ou;
    Vout[gIdx] = ov;
}
)GLSL";

} // namespace ug::sim::gl::glsl

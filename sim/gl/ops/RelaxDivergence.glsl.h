#pragma once
// GL twin of ops/RelaxDivergence: one Jacobi iteration, delta = xi div(u) per wet cell, each
// face between wet cells moves by delta(right/lower) - delta(left/upper).
namespace ug::sim::gl::glsl {

inline constexpr const char* kRelax = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float U[]; };
layout(std430, binding = 4) readonly buffer B4 { float V[]; };
layout(std430, binding = 5) readonly buffer B5 { float M[]; };
layout(std430, binding = 6) writeonly buffer B6 { float Uout[]; };
layout(std430, binding = 7) writeonly buffer B7 { float Vout[]; };
uniform float uXi;
uniform float uMaxSpeed;
float delta(ivec2 c)
{
    if (!(RD(M, c) > 0.0))
        return 0.0;
    precise float t = ((RD(U, c + DX) - RD(U, c)) + RD(V, c + DY)) - RD(V, c);
    precise float r = uXi * t;
    return r;
}
void main()
{
    cellOfInvocation();
    ivec2 c = gCell;
    float m = M[gIdx];
    precise float d0 = delta(c);
    precise float ou = 0.0;
    if (m > 0.0 && RD(M, c - DX) > 0.0) {
        precise float r = (U[gIdx] + d0) - delta(c - DX);
        ou = clamp(r, -uMaxSpeed, uMaxSpeed);
    }
    precise float ov = 0.0;
    if (m > 0.0 && RD(M, c - DY) > 0.0) {
        precise float r = (V[gIdx] + d0) - delta(c - DY);
        ov = clamp(r, -uMaxSpeed, uMaxSpeed);
    }
    Uout[gIdx] = ou;
    Vout[gIdx] = ov;
}
)GLSL";

} // namespace ug::sim::gl::glsl

#pragma once
// GL twin of ops/FluxTransport: donor-cell transport by face fractions with the outflow
// limiter. kFaces computes the limited fractions of the left and top face of every stepped
// cell from the (global) water velocities; kTransport moves one channel by them. With
// PUSH_FACES the fractions are the tile-local ones of a push (computed per tile, like the
// CPU, since the push field depends on the tile's own frame).
namespace ug::sim::gl::glsl {

inline constexpr const char* kFaces = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float U[]; };
layout(std430, binding = 4) readonly buffer B4 { float V[]; };
layout(std430, binding = 5) writeonly buffer B5 { float FUout[]; };
layout(std430, binding = 6) writeonly buffer B6 { float FVout[]; };
uniform float uDtDx;
float limiter(ivec2 c)
{
    precise float o = (((max(0.0, -RD(U, c)) + max(0.0, RD(U, c + DX))) + max(0.0, -RD(V, c))) +
                       max(0.0, RD(V, c + DY))) * uDtDx;
    if (o > 1.0) {
        precise float r = 1.0 / o;
        return r;
    }
    return 1.0;
}
void main()
{
    cellOfInvocation();
    ivec2 c = gCell;
    float oc = openAt(c);
    precise float cu = (oc > 0.0 && openAt(c - DX) > 0.0) ? U[gIdx] * uDtDx : 0.0;
    precise float fu = cu > 0.0 ? cu * limiter(c - DX) : cu * limiter(c);
    precise float cv = (oc > 0.0 && openAt(c - DY) > 0.0) ? V[gIdx] * uDtDx : 0.0;
    precise float fv = cv > 0.0 ? cv * limiter(c - DY) : cv * limiter(c);
    FUout[gIdx] = fu;
    FVout[gIdx] = fv;
}
)GLSL";

inline constexpr const char* kTransport = R"GLSL(
layout(std430, binding = 3) readonly buffer B3 { float Q[]; };
layout(std430, binding = 4) writeonly buffer B4 { float Out[]; };
layout(std430, binding = 5) readonly buffer B5 { float FU[]; };
layout(std430, binding = 6) readonly buffer B6 { float FV[]; };
layout(std430, binding = 7) readonly buffer B7 { float Wet[]; };
layout(std430, binding = 8) readonly buffer B8 { float NewVol[]; };
uniform int uMob;       // 0: none, 1: deposits (depMob * wetness, or depMob for dry media), 2: volMob
uniform float uDepMob;
uniform float uVolMob;
uniform int uDry;
uniform int uQTimesWet; // impasto clock: transport volume * wetness ...
uniform int uDivNew;    // ... and divide by the new volume
float mob(ivec2 g)
{
    if (uMob == 0)
        return 1.0;
    if (uMob == 2)
        return uVolMob;
    if (uDry != 0) {
        precise float r = uDepMob * 1.0;
        return r;
    }
    precise float r = uDepMob * RD(Wet, g);
    return r;
}
float q(ivec2 g)
{
    if (uQTimesWet != 0) {
        precise float r = RD(Q, g) * RD(Wet, g);
        return r;
    }
    return RD(Q, g);
}
float fluxOf(float c, float qa, float ma, float qb, float mb)
{
    precise float r;
    if (c > 0.0)
        r = c * (ma * qa);
    else
        r = c * (mb * qb);
    return r;
}
void main()
{
    cellOfInvocation();
    ivec2 c = gCell;
#ifdef PUSH_FACES
    int li = listIndex();
    float fL = FU[(li * 64 + gLocal.y) * 65 + gLocal.x];
    float fR = FU[(li * 64 + gLocal.y) * 65 + gLocal.x + 1];
    float fT = FV[(li * 65 + gLocal.y) * 64 + gLocal.x];
    float fB = FV[(li * 65 + gLocal.y + 1) * 64 + gLocal.x];
#else
    float fL = FU[gIdx];
    float fT = FV[gIdx];
    float fR = flagAt(c + DX, kStepped) ? FU[idxOf(c + DX)] : 0.0;
    float fB = flagAt(c + DY, kStepped) ? FV[idxOf(c + DY)] : 0.0;
#endif
    float r = q(c);
    float mc = mob(c);
    precise float fl = fluxOf(fL, q(c - DX), mob(c - DX), r, mc);
    precise float fr = fluxOf(fR, r, mc, q(c + DX), mob(c + DX));
    precise float fa = fluxOf(fT, q(c - DY), mob(c - DY), r, mc);
    precise float fb = fluxOf(fB, r, mc, q(c + DY), mob(c + DY));
    precise float o = (((r + fl) - fr) + fa) - fb;
    precise float res = max(0.0, o);
    if (uDivNew != 0) {
        float nv = NewVol[gIdx];
        if (nv > 0.0) {
            precise float t = res / nv;
            res = clamp(t, 0.0, 1.0);
        } else {
            res = 0.0;
        }
    }
    Out[gIdx] = res;
}
)GLSL";

} // namespace ug::sim::gl::glsl
